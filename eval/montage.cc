#include "eval/montage.h"

#include <fmt/format.h>

#include <opencv2/imgproc.hpp>

#include "core/io/image.h"
#include "core/util/check.h"

namespace ppc {

std::vector<int> MontageIterates(const RefineStats& stats) {
  const int n = static_cast<int>(stats.iterates.size());
  PPC_CHECK_GT(n, 0);
  return {0, std::min(10, (n - 1) / 2), n - 1};
}

cv::Mat ComposeMontage(const std::vector<PatchPair>& pairs, const std::vector<std::string>& labels) {
  PPC_CHECK(!pairs.empty());
  PPC_CHECK_EQ(pairs.size(), labels.size());
  const int s = pairs[0].observed.rows, gap = 4, text_h = 28;
  const int cols = static_cast<int>(pairs.size());
  cv::Mat out(2 * s + 3 * gap + text_h, cols * s + (cols + 1) * gap, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int c = 0; c < cols; ++c) {
    const int x = gap + c * (s + gap);
    pairs[c].observed.copyTo(out(cv::Rect(x, gap, s, s)));
    pairs[c].rendered.copyTo(out(cv::Rect(x, 2 * gap + s, s, s)));
    cv::putText(out, labels[c], cv::Point(x + 2, 2 * s + 2 * gap + text_h - 8), cv::FONT_HERSHEY_SIMPLEX,
                std::max(0.35, s / 512.0), cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  return out;
}

void WriteRefineMontage(Renderer& renderer,
                        int mesh_id,
                        double diameter_mm,
                        const cv::Mat& rgb,
                        const Intrinsics& k,
                        const RefineStats& stats,
                        const PatchGeometry& patch,
                        const std::string& path) {
  const std::vector<int> which = MontageIterates(stats);
  std::vector<Rigid3d> poses;
  std::vector<std::string> labels;
  for (const int i : which) {
    poses.push_back(stats.iterates[i]);
    const double e = i < static_cast<int>(stats.errors.size()) ? stats.errors[i] : stats.final_error;
    labels.push_back(fmt::format("{} {}: {:.1f} px", i == 0 ? "start" : (i == which.back() ? "end" : "it"), i, e));
  }
  WriteImage(ComposeMontage(MakePatches(renderer, mesh_id, diameter_mm, rgb, k, poses, patch), labels), path);
}

}  // namespace ppc

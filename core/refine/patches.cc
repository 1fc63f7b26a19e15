#include "core/refine/patches.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/geometry/patch_geometry.h"  // IsColourMatchMode
#include "core/geometry/zoom_in.h"
#include "core/util/check.h"

namespace ppc {

std::vector<PatchPair> MakePatches(Renderer& renderer,
                                   int mesh_id,
                                   double diameter_mm,
                                   const cv::Mat& rgb,
                                   const Intrinsics& k,
                                   const std::vector<Rigid3d>& poses,
                                   const PatchGeometry& patch) {
  patch.Check();
  PPC_CHECK_EQ(rgb.type(), CV_8UC3);
  std::vector<PatchPair> pairs(poses.size());
  std::vector<RenderRequest> requests(poses.size());
  for (size_t i = 0; i < poses.size(); ++i) {
    const ZoomWindow window = ComputeZoomWindow(k, poses[i], diameter_mm, patch.zoom_scale);
    pairs[i].observed = WarpToPatch(rgb, window, patch.input_size);
    RenderRequest& r = requests[i];
    r.items = {RenderItem{mesh_id, poses[i], 1}};
    const int side = patch.render_size * patch.render_supersample;
    r.k = PatchIntrinsics(k, window, side);
    r.width = r.height = side;
    // The object spans ~1/1.2 of the window: clip planes around its centre depth.
    r.near_mm = static_cast<float>(std::max(1.0, poses[i].translation.z() - diameter_mm));
    r.far_mm = static_cast<float>(poses[i].translation.z() + diameter_mm);
    r.shading = Shading::kLambertian;
  }
  std::vector<RenderOutput> outputs = renderer.RenderBatch(requests);
  for (size_t i = 0; i < poses.size(); ++i) {
    cv::Mat rendered = outputs[i].rgb;
    if (patch.render_supersample > 1) {
      // Box filter over k x k blocks: pixel centres stay aligned (u_hi + 0.5 = k (u + 0.5)).
      cv::resize(rendered, rendered, cv::Size(patch.render_size, patch.render_size), 0, 0, cv::INTER_AREA);
    }
    if (patch.render_size == patch.input_size) {
      pairs[i].rendered = rendered;
    } else {
      cv::resize(rendered, pairs[i].rendered, cv::Size(patch.input_size, patch.input_size), 0, 0, cv::INTER_LINEAR);
    }
  }
  return pairs;
}

cv::Mat MatchFrameColours(const cv::Mat& rgb, const PatchPair& pair, const std::string& mode) {
  PPC_CHECK_MSG(IsColourMatchMode(mode), "colour match '" << mode << "': off, gain or affine");
  if (mode == "off") return rgb;
  // The silhouette: rendered pixels brighter than black (the background), observed inside the frame.
  double sum_o[3] = {0, 0, 0}, sum_r[3] = {0, 0, 0}, sq_o[3] = {0, 0, 0}, sq_r[3] = {0, 0, 0};
  long long n = 0;
  for (int y = 0; y < pair.rendered.rows; ++y) {
    const cv::Vec3b* r = pair.rendered.ptr<cv::Vec3b>(y);
    const cv::Vec3b* o = pair.observed.ptr<cv::Vec3b>(y);
    for (int x = 0; x < pair.rendered.cols; ++x) {
      if (std::max({r[x][0], r[x][1], r[x][2]}) <= 8 || (o[x][0] == 0 && o[x][1] == 0 && o[x][2] == 0)) continue;
      for (int c = 0; c < 3; ++c) {
        sum_o[c] += o[x][c], sq_o[c] += double(o[x][c]) * o[x][c];
        sum_r[c] += r[x][c], sq_r[c] += double(r[x][c]) * r[x][c];
      }
      ++n;
    }
  }
  if (n < 64) return rgb;
  double gain[3], offset[3];
  for (int c = 0; c < 3; ++c) {
    const double mo = sum_o[c] / n, mr = sum_r[c] / n;
    if (mode == "gain") {
      gain[c] = std::clamp(mr / std::max(mo, 1.0), 0.5, 2.0);
      offset[c] = 0.0;
    } else {
      const double so = std::sqrt(std::max(0.0, sq_o[c] / n - mo * mo));
      const double sr = std::sqrt(std::max(0.0, sq_r[c] / n - mr * mr));
      gain[c] = std::clamp(sr / std::max(so, 1.0), 0.5, 2.0);
      offset[c] = mr - gain[c] * mo;
    }
  }
  cv::Mat out;
  rgb.convertTo(out, CV_32FC3);
  out = out.mul(cv::Scalar(gain[0], gain[1], gain[2])) + cv::Scalar(offset[0], offset[1], offset[2]);
  out.convertTo(out, CV_8UC3);  // saturating
  return out;
}

}  // namespace ppc

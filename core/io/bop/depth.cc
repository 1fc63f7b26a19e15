#include "core/io/bop/depth.h"

#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "core/io/bop/dataset.h"
#include "core/util/check.h"
#include "core/util/errors.h"

namespace ppc {

std::string DepthPath(const std::string& scene_dir, int im_id) {
  return scene_dir + "/depth/" + SixDigits(im_id) + ".png";
}

cv::Mat ReadDepthMm(const std::string& path, double depth_scale) {
  PPC_CHECK_GT(depth_scale, 0.0);
  PPC_CHECK(std::isfinite(depth_scale));
  if (!std::filesystem::is_regular_file(path)) {
    throw IoError("no depth image " + path + "; does the split have a depth/ folder (BOP depth/{im_id:06d}.png)?");
  }
  const cv::Mat raw = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (raw.empty()) throw IoError(path + ": cannot decode the depth image (expected a 16-bit PNG)");
  if (raw.type() != CV_16UC1) {
    throw IoError(path + ": expected a single-channel 16-bit depth image (BOP depth/*.png), got " +
                  std::to_string(raw.channels()) + " channel(s) of " + std::to_string(raw.elemSize1() * 8) + "-bit");
  }
  return DepthFromBop(raw, depth_scale);
}

cv::Mat DepthToBop(const cv::Mat& depth_mm, double depth_scale, const std::string& what) {
  PPC_CHECK_EQ(depth_mm.type(), CV_32FC1);
  PPC_CHECK_GT(depth_scale, 0.0);
  double max_mm = 0.0;
  cv::minMaxLoc(depth_mm, nullptr, &max_mm);
  if (std::round(max_mm / depth_scale) > 65535.0) {
    throw std::runtime_error(what + ": depth " + std::to_string(max_mm) +
                             " mm does not fit a 16-bit depth image "
                             "with depth_scale " +
                             std::to_string(depth_scale) + " (at most " + std::to_string(65535.0 * depth_scale) +
                             " mm); raise output.depth_scale");
  }
  cv::Mat out(depth_mm.size(), CV_16UC1);
  for (int v = 0; v < depth_mm.rows; ++v) {
    const float* in = depth_mm.ptr<float>(v);
    uint16_t* o = out.ptr<uint16_t>(v);
    for (int u = 0; u < depth_mm.cols; ++u) {
      o[u] = static_cast<uint16_t>(std::lround(in[u] > 0.f ? in[u] / depth_scale : 0.0));  // save_depth's round
    }
  }
  return out;
}

cv::Mat DepthFromBop(const cv::Mat& depth_png, double depth_scale) {
  PPC_CHECK_EQ(depth_png.type(), CV_16UC1);
  cv::Mat out(depth_png.size(), CV_32FC1);
  const float scale = static_cast<float>(depth_scale);
  for (int v = 0; v < depth_png.rows; ++v) {
    const uint16_t* in = depth_png.ptr<uint16_t>(v);
    float* o = out.ptr<float>(v);
    for (int u = 0; u < depth_png.cols; ++u) o[u] = static_cast<float>(in[u]) * scale;
  }
  return out;
}

}  // namespace ppc

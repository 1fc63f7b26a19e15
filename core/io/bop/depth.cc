#include "core/io/bop/depth.h"

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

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
  cv::Mat depth_mm;
  raw.convertTo(depth_mm, CV_32FC1, depth_scale);
  return depth_mm;
}

}  // namespace ppc

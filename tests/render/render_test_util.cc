#include "tests/render/render_test_util.h"

#include <opencv2/core.hpp>

namespace ppc::testing {

cv::Mat RaycastSphereMask(
    const Intrinsics& k, int width, int height, const Eigen::Vector3d& centre_in_cam, double radius_mm) {
  cv::Mat mask(height, width, CV_8UC1, cv::Scalar(0));
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const Eigen::Vector3d ray = k.Backproject(Eigen::Vector2d(u, v), 1.0).normalized();
      const double along = ray.dot(centre_in_cam);
      const double dist2 = centre_in_cam.squaredNorm() - along * along;
      if (along > 0 && dist2 < radius_mm * radius_mm) mask.at<uint8_t>(v, u) = 255;
    }
  return mask;
}

double MaskIoU(const cv::Mat& a, const cv::Mat& b) {
  const cv::Mat ua = a != 0, ub = b != 0;
  const double inter = cv::countNonZero(ua & ub), uni = cv::countNonZero(ua | ub);
  return uni > 0 ? inter / uni : 1.0;
}

int CountDifferentPixels(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  if (diff.channels() > 1) {
    cv::Mat max_channel = diff.reshape(1, static_cast<int>(diff.total()));
    cv::reduce(max_channel, max_channel, 1, cv::REDUCE_MAX);
    return cv::countNonZero(max_channel);
  }
  return cv::countNonZero(diff);
}

}  // namespace ppc::testing

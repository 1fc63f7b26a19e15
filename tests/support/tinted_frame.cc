#include "tests/support/tinted_frame.h"

namespace ppc::testing {

ObjectFrame RenderOnGrey(
    Renderer& renderer, int mesh_id, const Rigid3d& pose, const Intrinsics& k, int width, int height) {
  RenderRequest request;
  request.items = {RenderItem{mesh_id, pose, 1}};
  request.k = k;
  request.width = width;
  request.height = height;
  request.near_mm = static_cast<float>(0.5 * pose.translation.z());
  request.far_mm = static_cast<float>(1.5 * pose.translation.z());
  request.want_depth = true;
  const RenderOutput out = renderer.Render(request);
  ObjectFrame frame;
  frame.silhouette = out.depth > 0;
  frame.rgb = out.rgb.clone();
  frame.rgb.setTo(cv::Scalar(90, 90, 90), ~frame.silhouette);
  return frame;
}

cv::Mat Tint(const cv::Mat& rgb, const cv::Scalar& gain, const cv::Scalar& black) {
  cv::Mat f, out;
  rgb.convertTo(f, CV_32FC3);
  f = f.mul(gain) + black;
  f.convertTo(out, CV_8UC3);
  return out;
}

}  // namespace ppc::testing

#include "core/refine/edge_check.h"

#include <algorithm>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "core/geometry/zoom_in.h"
#include "core/util/check.h"

namespace ppc {

std::vector<double> ContourEdgeDistances(Renderer& renderer,
                                         int mesh_id,
                                         const cv::Mat& rgb,
                                         const Intrinsics& k,
                                         double diameter_mm,
                                         const Rigid3d& window_pose,
                                         const std::vector<Rigid3d>& poses,
                                         const EdgeCheckOptions& o) {
  PPC_CHECK_EQ(rgb.type(), CV_8UC3);
  const ZoomWindow window = ComputeZoomWindow(k, window_pose, diameter_mm, o.zoom_scale);
  const int n = o.patch_size;
  cv::Mat grey, edges, distance;
  cv::cvtColor(WarpToPatch(rgb, window, n), grey, cv::COLOR_RGB2GRAY);
  cv::Canny(grey, edges, o.canny_low, o.canny_high);
  cv::distanceTransform(edges == 0, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  std::vector<RenderRequest> requests(poses.size());
  for (size_t i = 0; i < poses.size(); ++i) {
    RenderRequest& r = requests[i];
    r.items = {{mesh_id, poses[i], 1}};
    r.k = PatchIntrinsics(k, window, n);
    r.width = r.height = n;
    r.want_rgb = false;
    r.want_instance = true;
  }
  std::vector<double> out;
  for (const RenderOutput& rendered : renderer.RenderBatch(requests)) {
    const cv::Mat mask = rendered.instance > 0;
    cv::Mat inner;
    cv::erode(mask, inner, cv::Mat::ones(3, 3, CV_8U), cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, 0);
    const cv::Mat contour = mask & ~inner;
    double sum = 0;
    int count = 0;
    for (int y = 0; y < n; ++y) {
      const uchar* c = contour.ptr<uchar>(y);
      const float* d = distance.ptr<float>(y);
      for (int x = 0; x < n; ++x) {
        if (!c[x]) continue;
        sum += std::min<double>(d[x], o.max_distance_px);
        ++count;
      }
    }
    out.push_back(count > 0 ? sum / count : std::numeric_limits<double>::infinity());
  }
  return out;
}

}  // namespace ppc

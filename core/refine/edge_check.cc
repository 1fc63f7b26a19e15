#include "core/refine/edge_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "core/geometry/zoom_in.h"
#include "core/util/check.h"

namespace ppc {
namespace {

// The bin of the undirected direction of (gx, gy): [0, 180) deg in `bins` equal parts. An edge's
// gradient and the silhouette's normal point across the same border, whichever side is brighter.
int DirectionBin(float gx, float gy, int bins) {
  double a = std::atan2(gy, gx);  // (-pi, pi]
  if (a < 0) a += M_PI;
  return std::min(bins - 1, static_cast<int>(a / M_PI * bins));
}

}  // namespace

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
  cv::Mat grey, edges;
  cv::cvtColor(WarpToPatch(rgb, window, n), grey, cv::COLOR_RGB2GRAY);
  cv::Canny(grey, edges, o.canny_low, o.canny_high);
  const int bins = o.orientation_bins;
  // distances[b]: to the nearest edge of direction bin b (one map of every edge when unoriented)
  std::vector<cv::Mat> distances(std::max(bins, 1));
  if (bins == 0) {
    cv::distanceTransform(edges == 0, distances[0], cv::DIST_L2, cv::DIST_MASK_PRECISE);
  } else {
    cv::Mat gx, gy;
    cv::Sobel(grey, gx, CV_32F, 1, 0, 3);
    cv::Sobel(grey, gy, CV_32F, 0, 1, 3);
    std::vector<cv::Mat> binned(bins);
    for (cv::Mat& b : binned) b = cv::Mat(n, n, CV_8U, cv::Scalar(255));  // 0 where an edge of the bin is
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        if (edges.at<uchar>(y, x))
          binned[DirectionBin(gx.at<float>(y, x), gy.at<float>(y, x), bins)].at<uchar>(y, x) = 0;
    for (int b = 0; b < bins; ++b) cv::distanceTransform(binned[b], distances[b], cv::DIST_L2, cv::DIST_MASK_PRECISE);
  }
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
    cv::Mat mx, my;  // the silhouette's normal direction at its contour
    if (bins > 0) {
      cv::Mat soft;
      cv::GaussianBlur(mask, soft, cv::Size(5, 5), 1.0);
      cv::Sobel(soft, mx, CV_32F, 1, 0, 3);
      cv::Sobel(soft, my, CV_32F, 0, 1, 3);
    }
    double sum = 0;
    int count = 0;
    for (int y = 0; y < n; ++y) {
      const uchar* c = contour.ptr<uchar>(y);
      for (int x = 0; x < n; ++x) {
        if (!c[x]) continue;
        double d = distances[0].at<float>(y, x);
        if (bins > 0) {
          const float nx = mx.at<float>(y, x), ny = my.at<float>(y, x);
          d = std::numeric_limits<double>::infinity();
          if (nx == 0 && ny == 0) {  // no direction (a one-pixel sliver): the nearest edge of any bin
            for (const cv::Mat& m : distances) d = std::min<double>(d, m.at<float>(y, x));
          } else {
            const int b = DirectionBin(nx, ny, bins);
            for (int db = -1; db <= 1; ++db) d = std::min<double>(d, distances[(b + db + bins) % bins].at<float>(y, x));
          }
        }
        sum += std::min<double>(d, o.max_distance_px);
        ++count;
      }
    }
    out.push_back(count > 0 ? sum / count : std::numeric_limits<double>::infinity());
  }
  return out;
}

}  // namespace ppc

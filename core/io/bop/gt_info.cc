#include "core/io/bop/gt_info.h"

#include <cmath>
#include <stdexcept>

#include "core/util/check.h"

namespace ppc {

std::array<int, 4> BopBox(const cv::Mat& mask) {
  PPC_CHECK_EQ(mask.type(), CV_8UC1);
  int x0 = mask.cols, y0 = mask.rows, x1 = -1, y1 = -1;
  for (int v = 0; v < mask.rows; ++v) {
    const uchar* row = mask.ptr<uchar>(v);
    for (int u = 0; u < mask.cols; ++u) {
      if (!row[u]) continue;
      x0 = std::min(x0, u);
      x1 = std::max(x1, u);
      y0 = std::min(y0, v);
      y1 = std::max(y1, v);
    }
  }
  if (x1 < 0) return {-1, -1, -1, -1};
  return {x0, y0, x1 - x0, y1 - y0};
}

namespace {

// Distance from the camera centre of the point at depth z seen by pixel (u, v).
double Dist(double z, int u, int v, const Intrinsics& k) {
  const double x = (u - k.cx) / k.fx, y = (v - k.cy) / k.fy;
  return std::sqrt(x * x * z * z + y * y * z * z + z * z);
}

}  // namespace

bool TouchesBorder(const cv::Mat& mask) {
  PPC_CHECK_EQ(mask.type(), CV_8UC1);
  const int w = mask.cols, h = mask.rows;
  return cv::countNonZero(mask.row(0)) > 0 || cv::countNonZero(mask.row(h - 1)) > 0 ||
         cv::countNonZero(mask.col(0)) > 0 || cv::countNonZero(mask.col(w - 1)) > 0;
}

GtAnnotation AnnotateInstance(const cv::Mat& model_depth_mm,
                              const cv::Mat& scene_depth_mm,
                              const Intrinsics& k,
                              const FullSilhouette* full,
                              double delta_mm) {
  PPC_CHECK_EQ(model_depth_mm.type(), CV_32FC1);
  PPC_CHECK_EQ(scene_depth_mm.type(), CV_32FC1);
  PPC_CHECK(model_depth_mm.size() == scene_depth_mm.size());
  GtAnnotation a;
  a.mask = cv::Mat::zeros(model_depth_mm.size(), CV_8UC1);
  a.mask_visib = cv::Mat::zeros(model_depth_mm.size(), CV_8UC1);
  const float delta = static_cast<float>(delta_mm);
  for (int v = 0; v < model_depth_mm.rows; ++v) {
    const float* model = model_depth_mm.ptr<float>(v);
    const float* scene = scene_depth_mm.ptr<float>(v);
    for (int u = 0; u < model_depth_mm.cols; ++u) {
      if (!(model[u] > 0.f)) continue;
      a.mask.at<uchar>(v, u) = 255;
      a.info.px_count_valid += scene[u] > 0.f;
      // visibility.py casts both distance images to float32 before the difference.
      const float diff = static_cast<float>(Dist(model[u], u, v, k)) - static_cast<float>(Dist(scene[u], u, v, k));
      if (scene[u] == 0.f || diff <= delta) a.mask_visib.at<uchar>(v, u) = 255;
    }
  }
  GtInfo& info = a.info;
  const cv::Mat& silhouette = full ? full->mask : a.mask;
  PPC_CHECK_EQ(silhouette.type(), CV_8UC1);
  info.px_count_all = cv::countNonZero(silhouette);
  info.px_count_visib = cv::countNonZero(a.mask_visib);
  info.visib_fract = info.px_count_all > 0 ? static_cast<double>(info.px_count_visib) / info.px_count_all : 0.0;
  if (info.px_count_visib > 0) {
    info.bbox_obj = BopBox(silhouette);
    if (full) {
      info.bbox_obj[0] -= full->offset_x;
      info.bbox_obj[1] -= full->offset_y;
    }
    info.bbox_visib = BopBox(a.mask_visib);
  }
  return a;
}

}  // namespace ppc

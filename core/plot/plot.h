// The one plotting engine of ppc, drawn with OpenCV (no plotting library needed on a cluster node):
// a panel with axes, "nice" ticks, grid, labels and a legend, holding line and point series, marked
// points and reference segments. Error-function sweeps (ppc_eval sweep), training curves and the
// validation scatter (ppc_train) are all drawn with it; several panels side by side are cv::hconcat
// of panels of equal height.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace ppc {

enum class PlotStyle {
  kLine,        // a polyline through the finite points
  kLinePoints,  // a polyline with a dot at each point
  kPoints,      // dots only (a scatter)
};

struct PlotSeries {
  std::string label;      // legend entry ("" = none)
  std::vector<double> x;  // data coordinates; non-finite points are skipped
  std::vector<double> y;  // same size as x
  cv::Scalar color_rgb;   // RGB
  PlotStyle style = PlotStyle::kLine;
};

struct PlotMarker {  // a marked point with its label (e.g. the estimated minimum of a sweep)
  double x = 0.0, y = 0.0;
  std::string label;
  cv::Scalar color_rgb;
};

struct PlotSegment {  // a thin reference line in data coordinates (a diagonal, a threshold)
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  cv::Scalar color_rgb;
};

// An axis range: fixed when lo < hi; otherwise x spans the data, y spans 0 (or the data's minimum
// when negative) to 8 % above the data's maximum. What lies outside a fixed range is drawn at its
// edge (a scatter clipped at 60 px shows the far ones on the border).
struct PlotRange {
  double lo = 0.0, hi = 0.0;
  bool Fixed() const { return lo < hi; }
};

struct PlotSpec {
  std::string title, x_label, y_label;
  PlotRange x, y;
  int width = 800, height = 500;
};

struct PlotContent {
  std::vector<PlotSeries> series;
  std::vector<PlotMarker> markers;
  std::vector<PlotSegment> segments;
};

// A spec.width x spec.height CV_8UC3 RGB image of `content`. Preconditions: every series has
// x.size() == y.size(); some finite point or a fixed range on each axis.
cv::Mat DrawPlot(const PlotSpec& spec, const PlotContent& content);

// Evenly spaced "nice" tick values (1, 2, 5 x 10^k steps) covering [lo, hi], about `count` of them.
std::vector<double> NiceTicks(double lo, double hi, int count);

// The panels side by side (equal heights) written as a PNG, atomically.
void WritePlotPng(const std::vector<cv::Mat>& panels, const std::string& path);

}  // namespace ppc

// Line plots drawn with OpenCV (no plotting library needed on a cluster node): axes with ticks and
// labels, several curves with a legend, and marked points.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace ppc {

struct PlotCurve {
  std::string label;
  std::vector<double> y;  // one value per x
  cv::Scalar color_rgb;   // RGB
};

struct PlotMarker {
  double x = 0.0, y = 0.0;
  std::string label;
  cv::Scalar color_rgb;
};

// A width x height CV_8UC3 RGB plot of `curves` over `x` (increasing).
cv::Mat PlotCurves(const std::vector<double>& x,
                   const std::vector<PlotCurve>& curves,
                   const std::vector<PlotMarker>& markers,
                   const std::string& title,
                   const std::string& x_label,
                   const std::string& y_label,
                   int width = 800,
                   int height = 500);

// Evenly spaced "nice" tick values (1, 2, 5 x 10^k steps) covering [lo, hi], about `count` of them.
std::vector<double> NiceTicks(double lo, double hi, int count);

}  // namespace ppc

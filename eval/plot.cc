#include "eval/plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/util/check.h"

namespace ppc {

std::vector<double> NiceTicks(double lo, double hi, int count) {
  PPC_CHECK_LT(lo, hi);
  const double raw = (hi - lo) / std::max(1, count);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step)
    ticks.push_back(std::abs(t) < 1e-12 ? 0.0 : t);
  return ticks;
}

namespace {

struct Frame {
  int left = 80, right, top = 60, bottom;
  double x0, x1, y0, y1;
  cv::Point At(double x, double y) const {
    return {static_cast<int>(std::lround(left + (x - x0) / (x1 - x0) * (right - left))),
            static_cast<int>(std::lround(bottom - (y - y0) / (y1 - y0) * (bottom - top)))};
  }
};

void DrawAxes(cv::Mat& img, const Frame& f, const std::string& x_label, const std::string& y_label) {
  const cv::Scalar black(0, 0, 0), grey(220, 220, 220);
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  for (const double t : NiceTicks(f.x0, f.x1, 8)) {
    const cv::Point p = f.At(t, f.y0);
    cv::line(img, {p.x, f.top}, {p.x, f.bottom}, grey, 1);
    cv::line(img, p, {p.x, p.y + 5}, black, 1);
    cv::putText(img, fmt::format("{:g}", t), {p.x - 12, p.y + 20}, font, 0.45, black, 1, cv::LINE_AA);
  }
  for (const double t : NiceTicks(f.y0, f.y1, 6)) {
    const cv::Point p = f.At(f.x0, t);
    cv::line(img, {f.left, p.y}, {f.right, p.y}, grey, 1);
    cv::line(img, p, {p.x - 5, p.y}, black, 1);
    cv::putText(img, fmt::format("{:g}", t), {p.x - 48, p.y + 5}, font, 0.45, black, 1, cv::LINE_AA);
  }
  cv::rectangle(img, {f.left, f.top}, {f.right, f.bottom}, black, 1);
  cv::putText(img, x_label, {(f.left + f.right) / 2 - 60, f.bottom + 42}, font, 0.5, black, 1, cv::LINE_AA);
  cv::putText(img, y_label, {8, f.top - 10}, font, 0.5, black, 1, cv::LINE_AA);
}

}  // namespace

cv::Mat PlotCurves(const std::vector<double>& x,
                   const std::vector<PlotCurve>& curves,
                   const std::vector<PlotMarker>& markers,
                   const std::string& title,
                   const std::string& x_label,
                   const std::string& y_label,
                   int width,
                   int height) {
  PPC_CHECK_GE(x.size(), 2u);
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  Frame f;
  f.right = width - 30;
  f.bottom = height - 60;
  f.x0 = x.front();
  f.x1 = x.back();
  f.y0 = 0.0;
  f.y1 = 1e-9;
  for (const PlotCurve& c : curves) {
    PPC_CHECK_EQ(c.y.size(), x.size());
    for (const double v : c.y) {
      if (std::isfinite(v)) f.y1 = std::max(f.y1, v);
    }
  }
  f.y1 *= 1.08;
  DrawAxes(img, f, x_label, y_label);
  int legend_y = f.top + 18;
  for (const PlotCurve& c : curves) {
    std::vector<cv::Point> pts;
    for (size_t i = 0; i < x.size(); ++i) {
      if (std::isfinite(c.y[i])) pts.push_back(f.At(x[i], c.y[i]));
    }
    cv::polylines(img, pts, false, c.color_rgb, 2, cv::LINE_AA);
    cv::line(img, {f.right - 190, legend_y - 5}, {f.right - 160, legend_y - 5}, c.color_rgb, 2);
    cv::putText(img, c.label, {f.right - 152, legend_y}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
    legend_y += 20;
  }
  for (const PlotMarker& m : markers) {
    const cv::Point p = f.At(m.x, m.y);
    cv::drawMarker(img, p, m.color_rgb, cv::MARKER_TRIANGLE_DOWN, 14, 2);
    cv::putText(img, m.label, {p.x + 8, p.y - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.45, m.color_rgb, 1, cv::LINE_AA);
  }
  cv::putText(img, title, {f.left, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {0, 0, 0}, 1, cv::LINE_AA);
  return img;
}

}  // namespace ppc

#include "core/plot/plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "core/io/image.h"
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
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step) {
    ticks.push_back(std::abs(t) < 1e-12 ? 0.0 : t);
  }
  return ticks;
}

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kBlack(0, 0, 0), kGrid(220, 220, 220);

// The panel's plot area in pixels and its data ranges.
struct Frame {
  int left = 80, right = 0, top = 60, bottom = 0;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  cv::Point At(double x, double y) const {
    x = std::clamp(x, x0, x1);
    y = std::clamp(y, y0, y1);
    return {static_cast<int>(std::lround(left + (x - x0) / (x1 - x0) * (right - left))),
            static_cast<int>(std::lround(bottom - (y - y0) / (y1 - y0) * (bottom - top)))};
  }
};

bool Finite(double x, double y) { return std::isfinite(x) && std::isfinite(y); }

Frame MakeFrame(const PlotSpec& spec, const PlotContent& content) {
  Frame f;
  f.right = spec.width - 30;
  f.bottom = spec.height - 60;
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for (const PlotSeries& s : content.series) {
    PPC_CHECK_EQ(s.x.size(), s.y.size());
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!Finite(s.x[i], s.y[i])) continue;
      xmin = std::min(xmin, s.x[i]), xmax = std::max(xmax, s.x[i]);
      ymin = std::min(ymin, s.y[i]), ymax = std::max(ymax, s.y[i]);
    }
  }
  if (spec.x.Fixed()) {
    f.x0 = spec.x.lo, f.x1 = spec.x.hi;
  } else {
    PPC_CHECK_MSG(std::isfinite(xmin), "a plot without finite points needs fixed ranges");
    f.x0 = xmin, f.x1 = xmax > xmin ? xmax : xmin + 1.0;
  }
  if (spec.y.Fixed()) {
    f.y0 = spec.y.lo, f.y1 = spec.y.hi;
  } else {
    PPC_CHECK_MSG(std::isfinite(ymin), "a plot without finite points needs fixed ranges");
    f.y0 = std::min(0.0, ymin);
    f.y1 = std::max(ymax, f.y0 + 1e-9);
    f.y1 = f.y0 + 1.08 * (f.y1 - f.y0);
  }
  return f;
}

void DrawAxes(cv::Mat& img, const Frame& f, const PlotSpec& spec) {
  for (const double t : NiceTicks(f.x0, f.x1, 8)) {
    const cv::Point p = f.At(t, f.y0);
    cv::line(img, {p.x, f.top}, {p.x, f.bottom}, kGrid, 1);
    cv::line(img, p, {p.x, p.y + 5}, kBlack, 1);
    cv::putText(img, fmt::format("{:g}", t), {p.x - 12, p.y + 20}, kFont, 0.45, kBlack, 1, cv::LINE_AA);
  }
  for (const double t : NiceTicks(f.y0, f.y1, 6)) {
    const cv::Point p = f.At(f.x0, t);
    cv::line(img, {f.left, p.y}, {f.right, p.y}, kGrid, 1);
    cv::line(img, p, {p.x - 5, p.y}, kBlack, 1);
    cv::putText(img, fmt::format("{:g}", t), {p.x - 48, p.y + 5}, kFont, 0.45, kBlack, 1, cv::LINE_AA);
  }
  cv::rectangle(img, {f.left, f.top}, {f.right, f.bottom}, kBlack, 1);
  const int x_label_width = cv::getTextSize(spec.x_label, kFont, 0.5, 1, nullptr).width;
  cv::putText(img, spec.x_label, {(f.left + f.right - x_label_width) / 2, f.bottom + 42}, kFont, 0.5, kBlack, 1,
              cv::LINE_AA);
  cv::putText(img, spec.y_label, {8, f.top - 10}, kFont, 0.5, kBlack, 1, cv::LINE_AA);
  cv::putText(img, spec.title, {8, 24}, kFont, 0.5, kBlack, 1, cv::LINE_AA);
}

void DrawSeries(cv::Mat& img, const Frame& f, const PlotSeries& s) {
  std::vector<cv::Point> pts;
  for (size_t i = 0; i < s.x.size(); ++i) {
    if (Finite(s.x[i], s.y[i])) pts.push_back(f.At(s.x[i], s.y[i]));
  }
  if (s.style != PlotStyle::kPoints && pts.size() >= 2) cv::polylines(img, pts, false, s.color_rgb, 2, cv::LINE_AA);
  if (s.style != PlotStyle::kLine) {
    for (const cv::Point& p : pts) cv::circle(img, p, 2, s.color_rgb, cv::FILLED, cv::LINE_AA);
  }
}

void DrawLegend(cv::Mat& img, const Frame& f, const std::vector<PlotSeries>& series) {
  int width = 0;
  for (const PlotSeries& s : series) width = std::max(width, cv::getTextSize(s.label, kFont, 0.45, 1, nullptr).width);
  const int x = f.right - width - 50;
  int y = f.top + 18;
  for (const PlotSeries& s : series) {
    if (s.label.empty()) continue;
    if (s.style == PlotStyle::kPoints) {
      cv::circle(img, {x + 15, y - 5}, 4, s.color_rgb, cv::FILLED, cv::LINE_AA);
    } else {
      cv::line(img, {x, y - 5}, {x + 30, y - 5}, s.color_rgb, 2);
    }
    cv::putText(img, s.label, {x + 38, y}, kFont, 0.45, kBlack, 1, cv::LINE_AA);
    y += 20;
  }
}

}  // namespace

cv::Mat DrawPlot(const PlotSpec& spec, const PlotContent& content) {
  PPC_CHECK_GE(spec.width, 200);
  PPC_CHECK_GE(spec.height, 200);
  cv::Mat img(spec.height, spec.width, CV_8UC3, cv::Scalar(255, 255, 255));
  const Frame f = MakeFrame(spec, content);
  DrawAxes(img, f, spec);
  for (const PlotSegment& s : content.segments) {
    cv::line(img, f.At(s.x0, s.y0), f.At(s.x1, s.y1), s.color_rgb, 1, cv::LINE_AA);
  }
  for (const PlotSeries& s : content.series) DrawSeries(img, f, s);
  DrawLegend(img, f, content.series);
  for (const PlotMarker& m : content.markers) {
    const cv::Point p = f.At(m.x, m.y);
    cv::drawMarker(img, p, m.color_rgb, cv::MARKER_TRIANGLE_DOWN, 14, 2);
    cv::putText(img, m.label, {p.x + 8, p.y - 10}, kFont, 0.45, m.color_rgb, 1, cv::LINE_AA);
  }
  return img;
}

void WritePlotPng(const std::vector<cv::Mat>& panels, const std::string& path) {
  PPC_CHECK(!panels.empty());
  cv::Mat img;
  cv::hconcat(panels, img);
  WriteImage(img, path);
}

}  // namespace ppc

#include "core/plot/plot.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "core/io/image.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

// The layout of DrawPlot: plot area from x = 80 to width - 30 and y = 60 to height - 60.
cv::Point AreaPixel(const PlotSpec& spec, double fx, double fy) {
  const int left = 80, right = spec.width - 30, top = 60, bottom = spec.height - 60;
  return {static_cast<int>(std::lround(left + fx * (right - left))),
          static_cast<int>(std::lround(bottom - fy * (bottom - top)))};
}

// Whether a pixel within `radius` of `p` has colour `rgb` (to 30 per channel: anti-aliased edges).
bool Near(const cv::Mat& img, cv::Point p, const cv::Scalar& rgb, int radius = 1) {
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const cv::Vec3b c = img.at<cv::Vec3b>(p.y + dy, p.x + dx);
      if (std::abs(c[0] - rgb[0]) <= 30 && std::abs(c[1] - rgb[1]) <= 30 && std::abs(c[2] - rgb[2]) <= 30) return true;
    }
  }
  return false;
}

TEST_CASE("Plot.NiceTicks", "[plot]") {
  CHECK(NiceTicks(-30, 30, 8) == std::vector<double>{-30, -20, -10, 0, 10, 20, 30});
  CHECK(NiceTicks(0, 43, 6) == std::vector<double>{0, 10, 20, 30, 40});
  const std::vector<double> fine = NiceTicks(-0.2, 1.0, 6), want = {-0.2, 0, 0.2, 0.4, 0.6, 0.8, 1.0};
  REQUIRE(fine.size() == want.size());
  for (size_t i = 0; i < want.size(); ++i) CHECK(fine[i] == Approx(want[i]).margin(1e-12));
}

TEST_CASE("Plot.PointsLandWhereTheRangesPutThem", "[plot]") {
  // Fixed ranges [0, 10] x [0, 20]: the point (5, 10) is the area's centre, (2.5, 15) a quarter in
  // and three quarters up; a point beyond the range is drawn on its edge.
  PlotSpec spec;
  spec.width = 500, spec.height = 400;
  spec.x = {0, 10}, spec.y = {0, 20};
  const cv::Scalar red(250, 10, 10), green(10, 200, 10);
  PlotContent content;
  content.series = {{"a", {5, 2.5}, {10, 15}, red, PlotStyle::kPoints}, {"", {30}, {10}, green, PlotStyle::kPoints}};
  const cv::Mat img = DrawPlot(spec, content);
  REQUIRE(img.cols == 500);
  REQUIRE(img.rows == 400);
  REQUIRE(img.type() == CV_8UC3);
  CHECK(Near(img, AreaPixel(spec, 0.5, 0.5), red));
  CHECK(Near(img, AreaPixel(spec, 0.25, 0.75), red));
  CHECK(Near(img, AreaPixel(spec, 1.0, 0.5), green));
  CHECK_FALSE(Near(img, AreaPixel(spec, 0.75, 0.25), red, 3));
}

TEST_CASE("Plot.AutomaticRangesAndLines", "[plot]") {
  // x spans the data (0 .. 4), y from 0 to 8 % above the maximum (y = 2 at x = 4): a line from
  // (0, 0) to (4, 2) passes the area at x fraction 0.5, y fraction 1 / 2.16.
  PlotSpec spec;
  const cv::Scalar blue(20, 40, 230);
  PlotContent content;
  content.series = {{"line", {0, 2, 4}, {0, 1, 2}, blue, PlotStyle::kLine}};
  content.segments = {{0, 2, 4, 2, cv::Scalar(5, 5, 5)}};
  const cv::Mat img = DrawPlot(spec, content);
  CHECK(Near(img, AreaPixel(spec, 0.5, 1.0 / 2.16), blue));
  CHECK(Near(img, AreaPixel(spec, 0.3125, 1.6 / 2.16), cv::Scalar(255, 255, 255), 0));  // off grid and line
  CHECK_FALSE(Near(img, AreaPixel(spec, 0.3125, 1.6 / 2.16), blue, 4));
  CHECK(Near(img, AreaPixel(spec, 0.5, 2.0 / 2.16), cv::Scalar(5, 5, 5)));
  // Without finite points and without fixed ranges there is nothing to scale by.
  PlotContent empty;
  empty.series = {{"nan", {0}, {std::nan("")}, blue, PlotStyle::kLine}};
  CHECK_THROWS_WITH(DrawPlot(spec, empty), Catch::Contains("fixed ranges"));
}

TEST_CASE("Plot.PanelsSideBySideAreWrittenAsOnePng", "[plot]") {
  testing::TempDir dir;
  PlotSpec spec;
  spec.width = 300, spec.height = 250;
  spec.x = {0, 1}, spec.y = {0, 1};
  const cv::Mat a = DrawPlot(spec, {}), b = DrawPlot(spec, {});
  WritePlotPng({a, b}, dir.File("p.png"));
  const cv::Mat back = ReadImageRgb(dir.File("p.png"));
  CHECK(back.cols == 600);
  CHECK(back.rows == 250);
  CHECK(cv::norm(back.colRange(300, 600), b, cv::NORM_INF) == 0);
}

}  // namespace
}  // namespace ppc

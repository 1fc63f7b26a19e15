#include "core/io/bop/gt_info.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace ppc {
namespace {

using Catch::Matchers::Contains;

cv::Mat Plane(cv::Size size, cv::Rect rect, float z) {
  cv::Mat d = cv::Mat::zeros(size, CV_32FC1);
  d(rect).setTo(z);
  return d;
}

TEST_CASE("BopBox.Nominal", "[io]") {
  cv::Mat mask = cv::Mat::zeros(20, 30, CV_8UC1);
  CHECK(BopBox(mask) == std::array<int, 4>{-1, -1, -1, -1});
  mask.at<uchar>(4, 3) = 255;
  CHECK(BopBox(mask) == std::array<int, 4>{3, 4, 0, 0});  // calc_2d_bbox: w = max - min
  mask.at<uchar>(7, 10) = 255;
  CHECK(BopBox(mask) == std::array<int, 4>{3, 4, 7, 3});
  const cv::Rect cv_rect = cv::boundingRect(mask);
  CHECK(cv_rect.width == 8);  // OpenCV's (and ppc's schema-1) width is one more
}

// A 500 mm plane seen by a camera with the principal point at (0, 0), so distances grow along u:
// at u = 120 with fx = 100 the distance is 1.56 times the depth.
TEST_CASE("AnnotateInstance.ToleranceOnDistances", "[io]") {
  const Intrinsics k{100, 100, 0, 0};
  const cv::Size size(160, 20);
  const cv::Mat model = Plane(size, cv::Rect(0, 0, 150, 20), 500.f);
  cv::Mat scene = model.clone();
  scene(cv::Rect(0, 0, 10, 20)).setTo(490.f);    // 10 mm in front near the axis: visible (<= 15 mm)
  scene(cv::Rect(20, 0, 10, 20)).setTo(480.f);   // 20 mm in front: hidden
  scene(cv::Rect(40, 0, 10, 20)).setTo(0.f);     // no depth: visible in BOP's "bop19" mode
  scene(cv::Rect(120, 0, 10, 20)).setTo(490.f);  // 10 mm in z but > 15 mm in distance: hidden
  scene(cv::Rect(150, 0, 10, 20)).setTo(300.f);  // off the model: ignored
  const GtAnnotation a = AnnotateInstance(model, scene, k);
  CHECK(a.info.px_count_all == 150 * 20);
  CHECK(a.info.px_count_valid == 140 * 20);
  CHECK(a.info.px_count_visib == 130 * 20);
  CHECK(a.info.visib_fract == Approx(130.0 / 150.0));
  CHECK(a.mask_visib.at<uchar>(5, 5) == 255);
  CHECK(a.mask_visib.at<uchar>(5, 25) == 0);
  CHECK(a.mask_visib.at<uchar>(5, 45) == 255);
  CHECK(a.mask_visib.at<uchar>(5, 125) == 0);
  CHECK(a.info.bbox_obj == std::array<int, 4>{0, 0, 149, 19});
  CHECK(a.info.bbox_visib == std::array<int, 4>{0, 0, 149, 19});
  // A strict z-test (the schema-1 rule) would hide the 10 mm band too.
  CHECK(cv::countNonZero((scene >= model) & (model > 0)) < a.info.px_count_visib);
}

TEST_CASE("AnnotateInstance.HiddenHasNoBoxes", "[io]") {
  const cv::Mat model = Plane(cv::Size(40, 30), cv::Rect(5, 5, 10, 10), 800.f);
  const cv::Mat scene = Plane(cv::Size(40, 30), cv::Rect(0, 0, 40, 30), 500.f);
  const GtAnnotation a = AnnotateInstance(model, scene, Intrinsics{500, 500, 20, 15});
  CHECK(a.info.px_count_all == 100);
  CHECK(a.info.px_count_visib == 0);
  CHECK(a.info.visib_fract == 0.0);
  CHECK(a.info.bbox_obj == std::array<int, 4>{-1, -1, -1, -1});  // as calc_gt_info
  CHECK(a.info.bbox_visib == std::array<int, 4>{-1, -1, -1, -1});
}

// An object cut by the left border: counts and bbox_obj from the whole silhouette (calc_gt_info's
// 3x canvas), bbox_obj not clipped, visib_fract over the whole silhouette.
TEST_CASE("AnnotateInstance.Truncated", "[io]") {
  const cv::Size size(40, 30);
  const cv::Mat model = Plane(size, cv::Rect(0, 10, 10, 10), 600.f);  // the in-image part
  const cv::Mat scene = model.clone();
  CHECK(TouchesBorder(model > 0));
  CHECK_FALSE(TouchesBorder(Plane(size, cv::Rect(1, 1, 38, 28), 1.f) > 0));
  FullSilhouette full;
  full.mask = cv::Mat::zeros(90, 120, CV_8UC1);
  full.mask(cv::Rect(40 - 6, 30 + 10, 16, 10)).setTo(255);  // 6 columns left of the image
  full.offset_x = 40;
  full.offset_y = 30;
  const GtAnnotation a = AnnotateInstance(model, scene, Intrinsics{500, 500, 20, 15}, &full);
  CHECK(a.info.px_count_all == 160);
  CHECK(a.info.px_count_visib == 100);
  CHECK(a.info.visib_fract == Approx(100.0 / 160.0));
  CHECK(a.info.bbox_obj == std::array<int, 4>{-6, 10, 15, 9});
  CHECK(a.info.bbox_visib == std::array<int, 4>{0, 10, 9, 9});
  CHECK(cv::countNonZero(a.mask) == 100);  // mask/ stays the in-image part
}

TEST_CASE("BopDepth.RoundTrip", "[io]") {
  cv::Mat depth = cv::Mat::zeros(10, 10, CV_32FC1);
  depth.at<float>(2, 3) = 612.3456f;
  depth.at<float>(4, 5) = 6553.5f;
  const cv::Mat png = DepthToBop(depth, 0.1, "test");
  REQUIRE(png.type() == CV_16UC1);
  CHECK(png.at<uint16_t>(2, 3) == 6123);
  CHECK(png.at<uint16_t>(4, 5) == 65535);
  CHECK(png.at<uint16_t>(0, 0) == 0);
  const cv::Mat back = DepthFromBop(png, 0.1);
  CHECK(std::abs(back.at<float>(2, 3) - 612.3456f) <= 0.05f);
  CHECK(back.at<float>(0, 0) == 0.f);
  depth.at<float>(0, 0) = 6553.6f;
  CHECK_THROWS_WITH(DepthToBop(depth, 0.1, "frame 7"), Contains("frame 7") && Contains("output.depth_scale"));
}

}  // namespace
}  // namespace ppc

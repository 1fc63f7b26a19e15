#include "core/synth/sensor.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>

#include "core/util/errors.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

// A smooth colour ramp with a few edges, 96 x 64.
cv::Mat TestImage() {
  cv::Mat img(64, 96, CV_8UC3);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x)
      img.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(40 + 2 * x), static_cast<uchar>(30 + 3 * y),
                                          static_cast<uchar>((x / 16 + y / 16) % 2 ? 200 : 60));
  return img;
}

bool SameBytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
}

TEST_CASE("Sensor.OffByDefaultDrawsNothing", "[synth]") {
  const SensorOptions off;
  CHECK_FALSE(off.enabled());
  cv::Mat img = TestImage();
  const cv::Mat before = img.clone();
  Rng rng(7), untouched(7);
  ApplySensor(off, rng, &img);
  CHECK(SameBytes(img, before));
  CHECK(rng() == untouched());  // the other random choices of a config stay as they were
}

TEST_CASE("Sensor.SameSeedSameBytes", "[synth]") {
  SensorOptions o;
  o.blur_share = 0.5;
  o.white_balance_sigma = 0.1;
  o.read_noise_max = 4;
  o.shot_noise_max = 1;
  o.gamma_min = 0.8, o.gamma_max = 1.25;
  o.contrast_max = 0.3;
  o.jpeg_share = 0.5;
  o.Check();
  for (uint64_t seed : {1, 2, 3}) {
    cv::Mat a = TestImage(), b = TestImage();
    Rng ra(seed), rb(seed);
    ApplySensor(o, ra, &a);
    ApplySensor(o, rb, &b);
    CHECK(SameBytes(a, b));
    CHECK_FALSE(SameBytes(a, TestImage()));
  }
}

TEST_CASE("Sensor.WhiteBalanceGainsHaveMeanOne", "[synth]") {
  SensorOptions o;
  o.white_balance_sigma = 0.2;
  cv::Mat grey(8, 8, CV_8UC3, cv::Scalar(100, 100, 100));
  Rng rng(11);
  ApplySensor(o, rng, &grey);
  const cv::Vec3b p = grey.at<cv::Vec3b>(3, 3);
  CHECK(std::abs((p[0] + p[1] + p[2]) / 3.0 - 100.0) <= 1.0);  // the gains are normalised
  CHECK((p[0] != p[1] || p[1] != p[2]));                       // and not all equal
  // Every pixel gets the same gains.
  int others = 0;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) others += grey.at<cv::Vec3b>(y, x) != p;
  CHECK(others == 0);
}

TEST_CASE("Sensor.ToneCurveIsMonotonicAndKeepsBlackAndWhite", "[synth]") {
  SensorOptions o;
  o.gamma_min = 0.5, o.gamma_max = 2.0;
  o.contrast_max = 1.0;
  cv::Mat ramp(1, 256, CV_8UC3);
  for (int x = 0; x < 256; ++x) ramp.at<cv::Vec3b>(0, x) = cv::Vec3b(x, x, x);
  for (uint64_t seed = 0; seed < 20; ++seed) {
    cv::Mat out = ramp.clone();
    Rng rng(seed);
    ApplySensor(o, rng, &out);
    CHECK(out.at<cv::Vec3b>(0, 0)[0] == 0);
    CHECK(out.at<cv::Vec3b>(0, 255)[0] == 255);
    for (int x = 1; x < 256; ++x) REQUIRE(out.at<cv::Vec3b>(0, x)[0] >= out.at<cv::Vec3b>(0, x - 1)[0]);
  }
  // gamma 2 alone, no contrast: 128 -> 255 * (128 / 255)^2 = 64.
  o.gamma_min = o.gamma_max = 2.0;
  o.contrast_max = 0;
  cv::Mat mid(1, 1, CV_8UC3, cv::Scalar(128, 128, 128));
  Rng rng(1);
  ApplySensor(o, rng, &mid);
  CHECK(std::abs(mid.at<cv::Vec3b>(0, 0)[0] - 255.0 * std::pow(128 / 255.0, 2)) <= 1.0);
}

TEST_CASE("Sensor.NoiseHasTheDrawnSpread", "[synth]") {
  // Read noise alone at a fixed sigma: the measured standard deviation on a flat grey matches it.
  SensorOptions o;
  o.read_noise_max = 8;
  cv::Mat flat(200, 200, CV_8UC3, cv::Scalar(128, 128, 128));
  Rng rng(5), replay(5);
  ApplySensor(o, rng, &flat);
  const double sigma = Uniform(replay, 0.0, 8.0);  // the first draw: the frame's read noise
  cv::Scalar mean, stddev;
  cv::meanStdDev(flat.reshape(1), mean, stddev);
  CHECK(std::abs(mean[0] - 128) < 0.2);
  CHECK(std::abs(stddev[0] - std::sqrt(sigma * sigma + 1.0 / 12)) < 0.05 * sigma + 0.05);  // + rounding
  // Shot noise grows with the signal: a bright patch is noisier than a dark one.
  SensorOptions shot;
  shot.shot_noise_max = 4;
  cv::Mat two(100, 200, CV_8UC3, cv::Scalar(20, 20, 20));
  two(cv::Rect(100, 0, 100, 100)).setTo(cv::Scalar(200, 200, 200));
  Rng r2(9);
  ApplySensor(shot, r2, &two);
  cv::Scalar m1, s1, m2, s2;
  cv::meanStdDev(two(cv::Rect(0, 0, 100, 100)).clone().reshape(1), m1, s1);
  cv::meanStdDev(two(cv::Rect(100, 0, 100, 100)).clone().reshape(1), m2, s2);
  CHECK(s2[0] > 2.5 * s1[0]);  // sqrt(200 / 20) = 3.2 in theory
}

TEST_CASE("Sensor.MotionKernelIsALineOfItsLength", "[synth]") {
  const cv::Mat k = MotionKernel(9, 0);  // horizontal
  CHECK(k.rows == 11);
  CHECK(k.cols == 11);
  CHECK(std::abs(cv::sum(k)[0] - 1.0) < 1e-5);
  CHECK(cv::sum(k.row(5))[0] == Approx(1.0).margin(1e-5));  // all weight on the centre row
  int support = 0;
  for (int x = 0; x < 11; ++x) support += k.at<float>(5, x) > 1e-4f;
  CHECK(support == 9);
  // A bright dot blurred vertically becomes a vertical streak.
  const cv::Mat v = MotionKernel(7, M_PI / 2);
  CHECK(cv::sum(v.col(v.cols / 2))[0] == Approx(1.0).margin(1e-5));
}

TEST_CASE("Sensor.JpegRoundTripStaysClose", "[synth]") {
  SensorOptions o;
  o.jpeg_share = 1.0;
  o.jpeg_quality_min = o.jpeg_quality_max = 40;
  cv::Mat img = TestImage();
  Rng rng(3);
  ApplySensor(o, rng, &img);
  CHECK_FALSE(SameBytes(img, TestImage()));
  CHECK(cv::PSNR(img, TestImage()) > 25.0);
}

TEST_CASE("Sensor.RangesAreChecked", "[synth]") {
  SensorOptions o;
  o.blur_share = 1.5;
  CHECK_THROWS_WITH(o.Check(), Catch::Contains("sensor.blur_share"));
  o = SensorOptions();
  o.gamma_min = 2, o.gamma_max = 1;
  CHECK_THROWS_WITH(o.Check(), Catch::Contains("sensor.gamma_min"));
  o = SensorOptions();
  o.jpeg_quality_max = 101;
  CHECK_THROWS_WITH(o.Check(), Catch::Contains("sensor.jpeg_quality"));
}

}  // namespace
}  // namespace ppc

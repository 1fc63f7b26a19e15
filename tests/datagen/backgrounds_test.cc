#include "core/io/backgrounds.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>

#include "core/io/image.h"
#include "core/util/errors.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

cv::Mat Solid(int w, int h, int value) { return cv::Mat(h, w, CV_8UC3, cv::Scalar(value, value / 2, 255 - value)); }

TEST_CASE("Backgrounds.Procedural", "[datagen]") {
  Rng a = testing::SeededRng("Backgrounds.Procedural"), b = a;
  const cv::Mat x = BackgroundSource().Sample(a, 320, 240);
  const cv::Mat y = BackgroundSource().Sample(b, 320, 240);
  REQUIRE(x.type() == CV_8UC3);
  REQUIRE(x.size() == cv::Size(320, 240));
  CHECK(cv::norm(x, y, cv::NORM_INF) == 0);  // deterministic
  // Clutter, not flat: many distinct colours and strong edges.
  cv::Mat gray, edges;
  cv::cvtColor(x, gray, cv::COLOR_RGB2GRAY);
  cv::Canny(gray, edges, 30, 90);
  CHECK(cv::countNonZero(edges) > 0.01 * 320 * 240);
  cv::Scalar mean, stddev;
  cv::meanStdDev(x, mean, stddev);
  CHECK(stddev[0] + stddev[1] + stddev[2] > 60);
  const cv::Mat z = BackgroundSource().Sample(a, 320, 240);
  CHECK(cv::norm(x, z, cv::NORM_L1) > 0);
}

TEST_CASE("Backgrounds.VocRootTiledAndImageSet", "[datagen]") {
  testing::TempDir dir;
  const std::string voc = dir.File("VOCdevkit/VOC2012");
  std::filesystem::create_directories(voc + "/JPEGImages");
  std::filesystem::create_directories(voc + "/ImageSets/Main");
  WriteImage(Solid(100, 80, 10), voc + "/JPEGImages/2008_000001.png.jpg");
  WriteImage(Solid(100, 80, 200), voc + "/JPEGImages/a.jpg");
  WriteImage(Solid(100, 80, 100), voc + "/JPEGImages/b.jpg");
  std::ofstream(voc + "/ImageSets/Main/train.txt") << "b\n";
  BackgroundSource all(dir.File("VOCdevkit"));
  CHECK(all.paths().size() == 3);
  BackgroundSource train(voc, "train");
  REQUIRE(train.paths().size() == 1);
  Rng rng = testing::SeededRng("Backgrounds.Voc");
  const cv::Mat bg = train.Sample(rng, 640, 480);  // photo 100x80 tiled to cover 640x480
  REQUIRE(bg.size() == cv::Size(640, 480));
  cv::Scalar mean, stddev;
  cv::meanStdDev(bg, mean, stddev);
  CHECK(std::abs(mean[0] - 100) < 4);
  CHECK(stddev[0] < 4);
  CHECK_THROWS_WITH(BackgroundSource(voc, "val"), Catch::Contains("val"));
  CHECK_THROWS_AS(BackgroundSource(dir.File("nothing")), IoError);
}

TEST_CASE("Backgrounds.PlainFolderAndCrop", "[datagen]") {
  testing::TempDir dir;
  cv::Mat photo(50, 60, CV_8UC3);
  for (int y = 0; y < 50; ++y)
    for (int x = 0; x < 60; ++x) photo.at<cv::Vec3b>(y, x) = cv::Vec3b(x * 4, y * 5, 7);
  WriteImage(photo, dir.File("p.png"));
  std::ofstream(dir.File("readme.txt")) << "not an image";
  BackgroundSource source(dir.path());
  REQUIRE(source.paths().size() == 1);
  Rng rng = testing::SeededRng("Backgrounds.Crop");
  const cv::Mat crop = source.Sample(rng, 40, 30);
  REQUIRE(crop.size() == cv::Size(40, 30));
  // A crop of the photo itself: neighbouring pixels step as in the photo.
  const cv::Vec3b p = crop.at<cv::Vec3b>(0, 0), q = crop.at<cv::Vec3b>(0, 1);
  CHECK(int(q[0]) - int(p[0]) == 4);
  testing::TempDir empty;
  CHECK_THROWS_WITH(BackgroundSource(empty.path()), Catch::Contains("no .jpg"));
}

}  // namespace
}  // namespace ppc

#include "core/io/bop/depth.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "core/util/errors.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

using Catch::Matchers::Contains;

TEST_CASE("ReadDepthMm.Nominal", "[io]") {
  testing::TempDir dir;
  cv::Mat raw(4, 5, CV_16UC1);
  for (int v = 0; v < raw.rows; ++v) {
    for (int u = 0; u < raw.cols; ++u) raw.at<uint16_t>(v, u) = static_cast<uint16_t>(v * 10000 + u * 7);
  }
  raw.at<uint16_t>(1, 2) = 0;  // no depth
  const std::string path = DepthPath(dir.path() + "/000001", 3);
  CHECK(path == dir.path() + "/000001/depth/000003.png");
  std::filesystem::create_directories(dir.path() + "/000001/depth");
  REQUIRE(cv::imwrite(path, raw));
  const cv::Mat mm = ReadDepthMm(path, 0.1);
  REQUIRE(mm.type() == CV_32FC1);
  CHECK(mm.at<float>(3, 4) == Approx(0.1 * 30028));
  CHECK(mm.at<float>(1, 2) == 0.0f);
  CHECK(ReadDepthMm(path, 1.0).at<float>(2, 1) == 20007.0f);
}

TEST_CASE("ReadDepthMm.BadFiles", "[io]") {
  testing::TempDir dir;
  REQUIRE_THROWS_WITH(ReadDepthMm(dir.File("depth/000000.png"), 1.0),
                      Contains(dir.File("depth/000000.png")) && Contains("depth/ folder"));
  REQUIRE(cv::imwrite(dir.File("eight.png"), cv::Mat(3, 3, CV_8UC1, cv::Scalar(9))));
  REQUIRE_THROWS_WITH(ReadDepthMm(dir.File("eight.png"), 1.0),
                      Contains("eight.png") && Contains("single-channel 16-bit") && Contains("8-bit"));
  REQUIRE(cv::imwrite(dir.File("rgb.png"), cv::Mat(3, 3, CV_16UC3, cv::Scalar(9, 9, 9))));
  REQUIRE_THROWS_WITH(ReadDepthMm(dir.File("rgb.png"), 1.0), Contains("rgb.png") && Contains("3 channel(s)"));
  std::ofstream(dir.File("junk.png")) << "not a png";
  REQUIRE_THROWS_WITH(ReadDepthMm(dir.File("junk.png"), 1.0), Contains("junk.png") && Contains("cannot decode"));
}

}  // namespace
}  // namespace ppc

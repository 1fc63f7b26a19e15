#include "core/synth/frame_generator.h"

#include <catch2/catch.hpp>

#include "core/io/backgrounds.h"
#include "core/io/bop/dataset.h"
#include "core/synth/datagen_options.h"
#include "core/util/config.h"
#include "core/util/errors.h"
#include "tests/datagen/datagen_test_support.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

// A 128 x 96 camera; objects ~60 px across at these depths.
std::string Config(int min_visible_px) {
  return "camera: {width: 128, height: 96, fx: 160, fy: 160, cx: 63.5, cy: 47.5}\n"
         "placement: {depth_min_mm: 300, depth_max_mm: 400, max_tries: 3}\n"
         "occlusion: {share: 0, count: 0, min_visible_px: " +
         std::to_string(min_visible_px) + "}\n";
}

TEST_CASE("FrameGenerator.GeneratesAndNamesAnImpossiblePlacement", "[synth]") {
  testing::TempDir dir;
  testing::WriteConvexModelSet(dir.path());
  const BopDataset dataset(dir.path());
  const BackgroundSource backgrounds;
  {
    const DatagenOptions options =
        LoadOptions<DatagenOptions>(testing::WriteConfig(dir.File("ok.yaml"), Config(200)), {});
    FrameGenerator generator(options, dataset, {1}, backgrounds, false);
    const Frame frame = generator.Generate({1}, 7);
    REQUIRE(frame.objects.size() == 1);
    CHECK(frame.objects.front().obj_id == 1);
    CHECK(cv::countNonZero(frame.objects.front().mask_visib) >= 200);
  }
  // More visible pixels than the image has: no seed can place it. The failure is a PlacementError
  // (online frames retry those with another seed; every other error ends the run) and says why.
  const DatagenOptions options =
      LoadOptions<DatagenOptions>(testing::WriteConfig(dir.File("impossible.yaml"), Config(128 * 96 + 1)), {});
  FrameGenerator generator(options, dataset, {1}, backgrounds, false);
  try {
    generator.Generate({1}, 7);
    FAIL("Generate placed an object with more visible pixels than the image has");
  } catch (const PlacementError& e) {
    const std::string what = e.what();
    CHECK(what.find("no placement of object(s) starting with 1") != std::string::npos);
    CHECK(what.find("12289 visible pixels after 3") != std::string::npos);
  }
}

}  // namespace
}  // namespace ppc

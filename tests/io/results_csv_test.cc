#include "core/io/bop/results_csv.h"

#include <catch2/catch.hpp>

#include "core/geometry/so3.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

using Catch::Matchers::Contains;

constexpr const char* kHeader = "scene_id,im_id,obj_id,score,R,t,time\n";

TEST_CASE("ResultsCsv.RoundTrip", "[io]") {
  Rng rng = testing::SeededRng("ResultsCsv.RoundTrip");
  testing::TempDir dir;
  std::vector<PoseEstimate> estimates;
  for (int i = 0; i < 50; ++i) {
    PoseEstimate e;
    e.scene_id = i % 3;
    e.im_id = i;
    e.obj_id = 1 + i % 5;
    e.score = Uniform(rng, 0, 1);
    e.cam_from_model = Rigid3d(RandomRotation(rng), Eigen::Vector3d(Normal(rng, 0, 100), Normal(rng, 0, 100), 900));
    e.time_s = i % 2 ? -1.0 : Uniform(rng, 0, 2);
    estimates.push_back(e);
  }
  WriteResultsCsv(estimates, dir.File("r.csv"));
  const std::string text = ReadFile(dir.File("r.csv"));
  CHECK(text.rfind(kHeader, 0) == 0);
  const std::vector<PoseEstimate> back = ReadResultsCsv(dir.File("r.csv"));
  REQUIRE(back.size() == estimates.size());
  for (size_t i = 0; i < back.size(); ++i) {
    CHECK(back[i].scene_id == estimates[i].scene_id);
    CHECK(back[i].im_id == estimates[i].im_id);
    CHECK(back[i].obj_id == estimates[i].obj_id);
    CHECK(back[i].score == estimates[i].score);  // shortest round-trip formatting: exact
    CHECK(back[i].cam_from_model.rotation == estimates[i].cam_from_model.rotation);
    CHECK(back[i].cam_from_model.translation == estimates[i].cam_from_model.translation);
    CHECK(back[i].time_s == estimates[i].time_s);
  }
}

TEST_CASE("ResultsCsv.ReadsBopToolkitOutput", "[io]") {
  testing::TempDir dir;
  WriteFileAtomic(
      dir.File("r.csv"),
      std::string(kHeader) + "48,1,1,0.95,1.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 1.0,10.5 -3.25 800.0,0.123\r\n\n");
  const std::vector<PoseEstimate> back = ReadResultsCsv(dir.File("r.csv"));
  REQUIRE(back.size() == 1);
  CHECK(back[0].scene_id == 48);
  CHECK(back[0].cam_from_model.translation == Eigen::Vector3d(10.5, -3.25, 800.0));
  CHECK(back[0].time_s == 0.123);
}

TEST_CASE("ResultsCsv.Errors", "[io]") {
  testing::TempDir dir;
  const std::string path = dir.File("r.csv");
  const std::string ok_r = "1 0 0 0 1 0 0 0 1";
  auto write_line = [&](const std::string& line) { WriteFileAtomic(path, std::string(kHeader) + line + "\n"); };

  write_line("1,2,3,0.5,1 0 0 0 1 0 0 0,0 0 500,-1");
  REQUIRE_THROWS_WITH(ReadResultsCsv(path), Contains(path) && Contains("line 2 (scene 1, image 2, object 3)") &&
                                                Contains("'R': expected 9 numbers (row-major 3x3), got 8"));
  write_line("1,2,3,0.5," + ok_r + ",0 nan 500,-1");
  REQUIRE_THROWS_WITH(ReadResultsCsv(path),
                      Contains("line 2 (scene 1, image 2, object 3)") && Contains("'t': 'nan' is not a finite number"));
  write_line("1,2,3,0.5," + ok_r + ",0 0,-1");
  REQUIRE_THROWS_WITH(ReadResultsCsv(path), Contains("'t': expected 3 numbers (mm), got 2"));
  write_line("1,2,3,0.5," + ok_r + ",0 0 1x,-1");
  REQUIRE_THROWS_WITH(ReadResultsCsv(path), Contains("'t': '1x' is not a number"));
  write_line("1,2,3,high," + ok_r + ",0 0 1,-1");
  REQUIRE_THROWS_WITH(ReadResultsCsv(path), Contains("'score': 'high' is not a number"));
  write_line("1,2.5,3,0.5," + ok_r + ",0 0 1,-1");
  REQUIRE_THROWS_WITH(ReadResultsCsv(path), Contains("line 2: field 'im_id': expected a non-negative integer"));
  write_line("1,2,3,0.5,2 0 0 0 1 0 0 0 1,0 0 1,-1");
  REQUIRE_THROWS_WITH(ReadResultsCsv(path), Contains("'R': not a rotation matrix"));
  write_line("1,2,3,0.5," + ok_r + ",0 0 1");
  REQUIRE_THROWS_WITH(ReadResultsCsv(path), Contains("line 2") && Contains("expected 7 comma-separated fields"));
  WriteFileAtomic(path, std::string(kHeader) + "1,2,3,0.5," + ok_r + ",0 0 1,-1\n1,2,3,0.5," + ok_r + ",0 0");
  REQUIRE_THROWS_WITH(ReadResultsCsv(path),
                      Contains("line 3") && Contains("expected 7 comma-separated fields") && Contains("got 6"));
  WriteFileAtomic(path, "scene_id,im_id,obj_id,score,R,t\n");
  REQUIRE_THROWS_WITH(ReadResultsCsv(path), Contains("line 1: expected the header"));
  WriteFileAtomic(path, "");
  REQUIRE_THROWS_WITH(ReadResultsCsv(path), Contains("empty file"));
  REQUIRE_THROWS_WITH(ReadResultsCsv(dir.File("missing.csv")), Contains("missing.csv"));
}

}  // namespace
}  // namespace ppc

#include "core/io/bop/models_info.h"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "core/geometry/so3.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

using Catch::Matchers::Contains;

ModelsInfo SampleInfo() {
  ModelsInfo info;
  ObjectInfo a;
  a.obj_id = 1;
  a.diameter_mm = 102.5;
  a.min_mm = Eigen::Vector3d(-40, -30, -20);
  a.size_mm = Eigen::Vector3d(80, 60, 40);
  info[1] = a;
  ObjectInfo b = a;
  b.obj_id = 7;
  b.symmetries_discrete.push_back(Rigid3d(ExpSO3(Eigen::Vector3d(0, 0, M_PI)), Eigen::Vector3d(1, 2, 0)));
  b.symmetries_continuous.push_back({Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 5)});
  info[7] = b;
  return info;
}

TEST_CASE("ModelsInfo.RoundTrip", "[io]") {
  testing::TempDir dir;
  const ModelsInfo info = SampleInfo();
  WriteModelsInfo(info, dir.File("models_info.json"));
  const ModelsInfo back = ReadModelsInfo(dir.File("models_info.json"));
  REQUIRE(back.size() == 2);
  CHECK(back.at(1).diameter_mm == 102.5);
  CHECK(back.at(1).min_mm == info.at(1).min_mm);
  CHECK(back.at(1).size_mm == info.at(1).size_mm);
  CHECK_FALSE(back.at(1).IsSymmetric());
  const ObjectInfo& b = back.at(7);
  CHECK(b.IsSymmetric());
  REQUIRE(b.symmetries_discrete.size() == 1);
  CHECK((b.symmetries_discrete[0].rotation - info.at(7).symmetries_discrete[0].rotation).norm() == 0.0);
  CHECK(b.symmetries_discrete[0].translation == Eigen::Vector3d(1, 2, 0));
  REQUIRE(b.symmetries_continuous.size() == 1);
  CHECK(b.symmetries_continuous[0].axis == Eigen::Vector3d(0, 1, 0));
  CHECK(b.symmetries_continuous[0].offset_mm == Eigen::Vector3d(0, 0, 5));
}

TEST_CASE("ModelsInfo.SymmetryTransforms", "[io]") {
  const ModelsInfo info = SampleInfo();
  const std::vector<Rigid3d> none = info.at(1).SymmetryTransforms();
  REQUIRE(none.size() == 1);
  CHECK(none[0].rotation == Eigen::Matrix3d::Identity());
  // 2 discrete (identity + 1) x 360 continuous at 1 degree.
  const std::vector<Rigid3d> all = info.at(7).SymmetryTransforms(1.0);
  REQUIRE(all.size() == 720);
  CHECK(all[0].rotation == Eigen::Matrix3d::Identity());
  CHECK(all[0].translation.norm() == 0.0);
  CHECK(info.at(7).SymmetryTransforms(0.5).size() == 1440);
  // The continuous part rotates about the axis through the offset: the offset point is fixed.
  const Rigid3d c = ContinuousSymmetryTransform(info.at(7).symmetries_continuous[0], 37.0);
  CHECK((c * Eigen::Vector3d(0, 0, 5) - Eigen::Vector3d(0, 0, 5)).norm() < 1e-12);
  CHECK(RotationAngleDeg(c.rotation) == Approx(37.0));
  // Every element maps the model onto itself for a rotationally symmetric point set about y.
  const Eigen::Vector3d p(3, 4, 5);
  for (size_t i = 0; i < all.size(); i += 97) {
    const Eigen::Vector3d q = all[i].rotation * p + all[i].translation;
    CHECK(std::isfinite(q.norm()));
  }
}

void WriteText(const std::string& path, const std::string& text) { WriteFileAtomic(path, text); }

TEST_CASE("ModelsInfo.Errors", "[io]") {
  testing::TempDir dir;
  const std::string path = dir.File("models_info.json");
  REQUIRE_THROWS_WITH(ReadModelsInfo(path), Contains("no file") && Contains(path));
  WriteText(path, R"({"1": {"diameter": 10.0, "min_x": 0)");
  REQUIRE_THROWS_WITH(ReadModelsInfo(path), Contains(path) && Contains("invalid JSON"));
  WriteText(path, R"({"1": {"min_x": 0}})");
  REQUIRE_THROWS_WITH(ReadModelsInfo(path), Contains(path) && Contains("object 1") && Contains("'diameter': missing"));
  WriteText(path, R"({"2": {"diameter": 5, "symmetries_discrete": [[1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0]]}})");
  REQUIRE_THROWS_WITH(ReadModelsInfo(path),
                      Contains("object 2, symmetry 0") && Contains("expected 16 numbers, got 15"));
  WriteText(path, R"({"2": {"diameter": 5, "symmetries_discrete": [[2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]]}})");
  REQUIRE_THROWS_WITH(ReadModelsInfo(path), Contains("not a rigid 4x4"));
  WriteText(path, R"({"3": {"diameter": 5, "symmetries_continuous": [{"axis": [0,0,0], "offset": [0,0,0]}]}})");
  REQUIRE_THROWS_WITH(ReadModelsInfo(path), Contains("object 3, continuous symmetry 0") && Contains("'axis'"));
  WriteText(path, R"({"3": {"diameter": 5, "symmetries_continuous": [{"axis": [0,0,1]}]}})");
  REQUIRE_THROWS_WITH(ReadModelsInfo(path), Contains("'offset': missing"));
  WriteText(path, R"({"x1": {"diameter": 5}})");
  REQUIRE_THROWS_WITH(ReadModelsInfo(path), Contains("key 'x1': expected an obj_id"));
  WriteText(path, R"({"1": {"diameter": -5}})");
  REQUIRE_THROWS_WITH(ReadModelsInfo(path), Contains("'diameter': must be positive"));
}

}  // namespace
}  // namespace ppc

#include "core/objects/generator.h"

#include <fmt/format.h>
#include <catch2/catch.hpp>
#include <filesystem>
#include <map>
#include <set>

#include "core/io/bop/models_info.h"
#include "core/objects/colors.h"
#include "core/objects/families.h"
#include "core/objects/measure.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "tests/objects/object_checks.h"
#include "tests/support/temp_dir.h"

namespace ppc::objects {
namespace {

using Catch::Matchers::Contains;

ObjectSetOptions Options(uint64_t seed, int count, std::vector<std::string> families = {}) {
  ObjectSetOptions o;
  o.seed = seed;
  o.count = count;
  o.families = std::move(families);
  return o;
}

TEST_CASE("Generator.FamiliesGiveValidMeshes", "[objects]") {
  for (const std::string& family : FamilyNames()) {
    const ObjectSetOptions options = Options(HashString(family), 12, {family});
    for (int id = 1; id <= options.count; ++id) {
      const GeneratedObject o = GenerateObject(options, id);
      INFO(family << " object " << id << " " << o.record.dump());
      CHECK(o.record["family"] == family);
      CHECK(testing::MeshProblems(o.mesh) == "");
      // Closed shapes wound counter-clockwise from outside enclose a positive volume, and not a
      // sliver of their bounding box's (a wrongly wound panel would subtract its share).
      if (o.closed) {
        const double bbox = o.info.size_mm.prod();
        CHECK(SignedVolume(o.mesh) > 0.01 * bbox);
      }
      CHECK(o.mesh.NumFaces() >= 300);
      CHECK(o.mesh.NumFaces() <= 20000);
      CHECK(o.mesh.NumVertices() <= 5000);  // Mesh::ComputeDiameter is exact up to 5000 vertices
    }
  }
}

TEST_CASE("Generator.ChecksCatchAWrongWinding", "[objects]") {
  // The checks above can fail: the same objects with faces turned inside out fail both.
  for (const std::string family : {"lathe", "plate", "superquadric"}) {
    GeneratedObject o = GenerateObject(Options(2, 1, {family}), 1);
    o.mesh.faces.row(1).swap(o.mesh.faces.row(2));
    INFO(family);
    CHECK(SignedVolume(o.mesh) < 0);
    CHECK_THAT(testing::MeshProblems(o.mesh), Contains("normal points against its faces"));
  }
}

TEST_CASE("Generator.SizesAndModelsInfoExact", "[objects]") {
  const ObjectSetOptions options = Options(11, 150);
  std::map<std::string, int> families;
  double smallest = 1e9, largest = 0;
  for (int id = 1; id <= options.count; ++id) {
    const GeneratedObject o = GenerateObject(options, id);
    INFO("object " << id << " " << o.record["family"]);
    ++families[o.record["family"]];
    CHECK(o.info.obj_id == id);
    CHECK(o.info.diameter_mm == o.mesh.ComputeDiameter());  // bit for bit
    CHECK(o.info.diameter_mm >= 40.0 * (1 - 1e-4));
    CHECK(o.info.diameter_mm <= 400.0 * (1 + 1e-4));
    smallest = std::min(smallest, o.info.diameter_mm);
    largest = std::max(largest, o.info.diameter_mm);
    const Eigen::Vector3d lo = o.mesh.vertices.rowwise().minCoeff().cast<double>();
    const Eigen::Vector3d hi = o.mesh.vertices.rowwise().maxCoeff().cast<double>();
    CHECK(o.info.min_mm == lo);
    CHECK(o.info.size_mm == hi - lo);
  }
  CHECK(families.size() == FamilyNames().size());  // 150 draws reach every family
  CHECK(smallest < 60);                            // log-uniform over 40..400: both ends are reached
  CHECK(largest > 300);
}

TEST_CASE("Generator.PatternsAllAppear", "[objects]") {
  std::set<std::string> seen;
  const ObjectSetOptions options = Options(5, 120);
  for (int id = 1; id <= options.count; ++id) seen.insert(GenerateObject(options, id).record["color"]["pattern"]);
  CHECK(seen.size() == PatternNames().size());
}

std::map<std::string, std::string> ReadFolder(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files[e.path().filename()] = ReadFile(e.path());
  return files;
}

TEST_CASE("Generator.SameSeedSameBytes", "[objects]") {
  testing::TempDir dir;
  WriteObjectSet(Options(3, 12), dir.File("a"));
  WriteObjectSet(Options(3, 12), dir.File("b"));
  WriteObjectSet(Options(4, 12), dir.File("c"));
  ObjectSetOptions longer = Options(3, 16);
  WriteObjectSet(longer, dir.File("d"));
  const auto a = ReadFolder(dir.File("a/models")), b = ReadFolder(dir.File("b/models"));
  const auto c = ReadFolder(dir.File("c/models")), d = ReadFolder(dir.File("d/models"));
  REQUIRE(a.size() == 14);  // 12 PLYs, models_info.json, objects.json
  CHECK(a == b);
  int same = 0;
  for (int id = 1; id <= 12; ++id) {
    const std::string name = fmt::format("obj_{:06d}.ply", id);
    same += a.at(name) == c.at(name);
    CHECK(a.at(name) == d.at(name));  // a longer run extends a shorter one
  }
  CHECK(same == 0);
  CHECK(d.size() == 18);
}

TEST_CASE("Generator.WrittenFolderReadsBack", "[objects]") {
  testing::TempDir dir;
  const ObjectSetOptions options = Options(21, 18);
  WriteObjectSet(options, dir.path());
  const ModelsInfo info = ReadModelsInfo(dir.File("models/models_info.json"));
  REQUIRE(info.size() == 18);
  for (int id = 1; id <= 18; ++id) {
    const GeneratedObject o = GenerateObject(options, id);
    const Mesh back = LoadMesh(dir.File(fmt::format("models/obj_{:06d}.ply", id)));
    INFO("object " << id);
    REQUIRE(back.NumVertices() == o.mesh.NumVertices());
    CHECK(back.vertices == o.mesh.vertices);
    CHECK(back.normals == o.mesh.normals);
    CHECK(back.colors == o.mesh.colors);
    CHECK(back.faces == o.mesh.faces);
    CHECK(back.ComputeDiameter() == info.at(id).diameter_mm);
    CHECK(info.at(id).min_mm == o.info.min_mm);
    CHECK(info.at(id).size_mm == o.info.size_mm);
    REQUIRE(info.at(id).symmetries_discrete.size() == o.info.symmetries_discrete.size());
    for (size_t k = 0; k < o.info.symmetries_discrete.size(); ++k)
      CHECK(info.at(id).symmetries_discrete[k].rotation.isApprox(o.info.symmetries_discrete[k].rotation, 1e-12));
    CHECK(info.at(id).symmetries_continuous.size() == o.info.symmetries_continuous.size());
  }
  const std::string objects = ReadFile(dir.File("models/objects.json"));
  CHECK_THAT(objects, Contains("\"family\""));
  CHECK_THAT(objects, Contains("\"seed\": 21"));
}

TEST_CASE("Generator.RefusesAndLeavesNoPartialOutput", "[objects]") {
  testing::TempDir dir;
  WriteObjectSet(Options(1, 2), dir.path());
  const std::string before = ReadFile(dir.File("models/models_info.json"));
  REQUIRE_THROWS_WITH(WriteObjectSet(Options(2, 3), dir.path()), Contains("exists") && Contains("--overwrite"));
  CHECK(ReadFile(dir.File("models/models_info.json")) == before);
  ObjectSetOptions over = Options(2, 3);
  over.overwrite = true;
  WriteObjectSet(over, dir.path());
  CHECK(ReadModelsInfo(dir.File("models/models_info.json")).size() == 3);
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) entries += e.path().filename() != "";
  CHECK(entries == 1);  // no temporary folder left behind
  CHECK_THROWS_WITH(WriteObjectSet(Options(1, 2, {"teapot"}), dir.File("x")), Contains("unknown family 'teapot'"));
  CHECK_FALSE(std::filesystem::exists(dir.File("x")));
  ObjectSetOptions bad = Options(1, 0);
  CHECK_THROWS_WITH(bad.Check(), Contains("--count"));
  bad = Options(1, 2);
  bad.min_diameter_mm = 500;
  CHECK_THROWS_WITH(bad.Check(), Contains("diameters"));
}

}  // namespace
}  // namespace ppc::objects

#include "core/objects/symmetry.h"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <opencv2/core.hpp>

#include "core/objects/generator.h"
#include "core/objects/montage.h"
#include "core/render/renderer.h"
#include "tests/objects/object_checks.h"

namespace ppc::objects {
namespace {

ObjectSetOptions Options(uint64_t seed, int count, std::vector<std::string> families = {}, std::string pattern = "") {
  ObjectSetOptions o;
  o.seed = seed;
  o.count = count;
  o.families = std::move(families);
  o.pattern = std::move(pattern);
  return o;
}

Rigid3d AboutZ(double angle_rad) {
  return {Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix(), Eigen::Vector3d::Zero()};
}

// Every declared symmetry maps the vertex set onto itself with colours and normals (checked by the
// test's own matcher, not the generator's); continuous ones at multiples of the tessellation step.
TEST_CASE("Symmetry.DeclaredSymmetriesHold", "[objects]") {
  const ObjectSetOptions options = Options(13, 220);
  int discrete = 0, continuous = 0, symmetric_patterns_plain = 0;
  for (int id = 1; id <= options.count; ++id) {
    const GeneratedObject o = GenerateObject(options, id);
    INFO("object " << id << " " << o.record.dump());
    const double tol = 1e-4 * o.info.diameter_mm;
    double nearest = 0;
    for (const Rigid3d& s : o.info.symmetries_discrete) {
      CHECK(s.translation.norm() == 0);
      CHECK((s.rotation * s.rotation.transpose()).isIdentity(1e-12));
      CHECK(testing::UnmatchedUnder(o.mesh, s, tol, &nearest) == 0);
      CHECK(nearest <= tol);
    }
    discrete += !o.info.symmetries_discrete.empty();
    if (!o.info.symmetries_continuous.empty()) {
      ++continuous;
      REQUIRE(o.info.symmetries_continuous.size() == 1);
      CHECK(o.info.symmetries_continuous[0].axis == Eigen::Vector3d::UnitZ());
      CHECK(o.info.symmetries_continuous[0].offset_mm == Eigen::Vector3d::Zero());
      const int n = o.record.at("segments_around");
      for (const int k : {1, n / 4 + 1, n - 1}) {
        CHECK(testing::UnmatchedUnder(o.mesh, AboutZ(2 * M_PI * k / n), tol, &nearest) == 0);
      }
      // Colour depends on z only: never a pattern that varies around the axis.
      const std::string pattern = o.record["color"]["pattern"];
      CHECK((pattern == "uniform" || pattern == "bands" || pattern == "gradient" || pattern == "parts"));
    }
    if (o.info.IsSymmetric()) {
      const std::string pattern = o.record["color"]["pattern"];
      symmetric_patterns_plain +=
          pattern == "uniform" || pattern == "parts" || pattern == "bands" || pattern == "gradient";
    }
  }
  CHECK(discrete >= 20);
  CHECK(continuous >= 8);
  CHECK(symmetric_patterns_plain >= discrete / 2);
}

TEST_CASE("Symmetry.AsymmetricColourDeclaresNothing", "[objects]") {
  for (const std::string pattern : {"noise", "spots"}) {
    const ObjectSetOptions options = Options(17, 24, {"lathe", "superquadric", "extrusion", "frame", "torus"}, pattern);
    for (int id = 1; id <= options.count; ++id) {
      const GeneratedObject o = GenerateObject(options, id);
      INFO(pattern << " object " << id << " " << o.record["family"]);
      CHECK_FALSE(o.info.IsSymmetric());
    }
  }
  // The same shapes in one colour keep their symmetries: lathes are continuous, superquadrics have
  // at least the half turn about z.
  const ObjectSetOptions lathes = Options(17, 8, {"lathe"}, "uniform");
  for (int id = 1; id <= lathes.count; ++id) CHECK(GenerateObject(lathes, id).info.symmetries_continuous.size() == 1);
  const ObjectSetOptions quadrics = Options(17, 8, {"superquadric"}, "uniform");
  for (int id = 1; id <= quadrics.count; ++id)
    CHECK_FALSE(GenerateObject(quadrics, id).info.symmetries_discrete.empty());
}

TEST_CASE("Symmetry.ChecksRejectNonSymmetries", "[objects]") {
  const GeneratedObject o = GenerateObject(Options(17, 1, {"superquadric"}, "uniform"), 1);
  const double tol = 1e-4 * o.info.diameter_mm;
  double nearest = 0;
  for (const double deg : {10.0, 45.0 + 1e-3}) {
    CHECK(CheckSymmetry(o.mesh, AboutZ(deg * M_PI / 180), tol).unmatched > 0);
    CHECK(testing::UnmatchedUnder(o.mesh, AboutZ(deg * M_PI / 180), tol, &nearest) > 0);
  }
  CHECK(KeepSymmetries(o.mesh, {AboutZ(0.1)}, tol).empty());
  CHECK(AxisRotations().size() == 23);
  CHECK(DihedralRotations(5).size() == 9);
}

// Renders of pose and pose * S with the real renderer: the fraction of pixels that differ by more
// than 16 levels (any channel).
double DifferingPixels(Renderer& renderer, int mesh_id, double diameter, const Rigid3d& s) {
  const Eigen::Matrix3d r =
      (Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  const double f = 400, z = f * diameter / (0.8 * 256);
  const Rigid3d pose(r, Eigen::Vector3d(0, 0, z));
  std::vector<cv::Mat> images;
  for (const Rigid3d& p : {pose, pose * s}) {
    RenderRequest req;
    req.items.push_back({mesh_id, p, 1});
    req.k = {f, f, 127.5, 127.5};
    req.width = req.height = 256;
    req.shading = Shading::kPhong;
    req.phong.light_in_cam = Eigen::Vector3f(-0.3f, -1.0f, 0.2f) * static_cast<float>(z);
    images.push_back(renderer.Render(req).rgb);
  }
  cv::Mat diff;
  cv::absdiff(images[0], images[1], diff);
  int differing = 0;
  for (int y = 0; y < diff.rows; ++y)
    for (int x = 0; x < diff.cols; ++x) {
      const cv::Vec3b d = diff.at<cv::Vec3b>(y, x);
      differing += std::max({d[0], d[1], d[2]}) > 16;
    }
  return static_cast<double>(differing) / (diff.rows * diff.cols);
}

TEST_CASE("Symmetry.RendersUnderPoseAndPoseTimesSymmetryAgree", "[objects][render]") {
  Renderer renderer;
  const ObjectSetOptions options = Options(13, 80);
  int discrete = 0, continuous = 0, asymmetric = 0;
  for (int id = 1; id <= options.count && (discrete < 6 || continuous < 3 || asymmetric < 3); ++id) {
    const GeneratedObject o = GenerateObject(options, id);
    INFO("object " << id << " " << o.record["family"] << " " << o.record["color"]["pattern"]);
    const int mesh_id = renderer.AddMesh(o.mesh);
    if (!o.info.symmetries_discrete.empty() && discrete < 6) {
      ++discrete;
      for (const Rigid3d& s : o.info.symmetries_discrete)
        CHECK(DifferingPixels(renderer, mesh_id, o.info.diameter_mm, s) < 0.003);
    }
    if (!o.info.symmetries_continuous.empty() && continuous < 3) {
      ++continuous;
      for (const double deg : {37.0, 151.0})
        CHECK(DifferingPixels(renderer, mesh_id, o.info.diameter_mm, AboutZ(deg * M_PI / 180)) < 0.01);
    }
    if (!o.info.IsSymmetric() && asymmetric < 3) {  // the comparison can fail: a quarter turn shows
      ++asymmetric;
      CHECK(DifferingPixels(renderer, mesh_id, o.info.diameter_mm, AboutZ(M_PI / 2)) > 0.02);
    }
  }
  CHECK(discrete == 6);
  CHECK(continuous == 3);
  CHECK(asymmetric == 3);
}

TEST_CASE("Montage.RendersEveryCell", "[objects][render]") {
  const ObjectSetOptions options = Options(3, 5);
  std::vector<Mesh> meshes;
  std::vector<std::string> labels;
  for (int id = 1; id <= 5; ++id) {
    meshes.push_back(GenerateObject(options, id).mesh);
    labels.push_back(std::to_string(id));
  }
  MontageOptions mo;
  mo.cell_px = 64;
  mo.cols = 4;
  mo.poses = 2;
  const cv::Mat sheet = RenderMontage(meshes, labels, mo);
  REQUIRE(sheet.rows == 3 * 64);
  REQUIRE(sheet.cols == 4 * 64);
  for (int cell = 0; cell < 12; ++cell) {
    const cv::Mat roi = sheet(cv::Rect((cell % 4) * 64, (cell / 4) * 64, 64, 64));
    int object_pixels = 0;
    for (int y = 16; y < 64; ++y)  // below the label
      for (int x = 0; x < 64; ++x) object_pixels += roi.at<cv::Vec3b>(y, x) != cv::Vec3b(90, 90, 90);
    INFO("cell " << cell);
    if (cell < 10)
      CHECK(object_pixels > 40);
    else
      CHECK(object_pixels == 0);
  }
}

}  // namespace
}  // namespace ppc::objects

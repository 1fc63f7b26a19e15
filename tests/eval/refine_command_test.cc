#include "eval/refine_command.h"
#include "eval/sweep_command.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/geometry/so3.h"
#include "core/io/bop/dataset.h"
#include "core/io/bop/models_info.h"
#include "core/io/bop/results_csv.h"
#include "core/io/bop/scene.h"
#include "core/io/image.h"
#include "core/render/primitive_meshes.h"
#include "core/util/fs.h"
#include "tests/support/synthetic_bop.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

const Intrinsics kCam{572.4, 573.6, 325.3, 242.0};

// A one-object BOP dataset (a 100 mm sphere with a colour gradient) with one scene of `frames`
// black images, each with one instance; returns the ground truths.
std::vector<Rigid3d> MakeDataset(const std::string& root, int frames, Rng& rng) {
  testing::SyntheticBop bop(root);
  ObjectInfo info;
  info.diameter_mm = 100.0;
  bop.AddObject(1, MakeGeodesicSphere(3, 50.0, Eigen::Vector3f(-1, -1, -1)), info);
  std::vector<Rigid3d> gts;
  for (int im = 0; im < frames; ++im) {
    gts.emplace_back(RandomRotation(rng),
                     kCam.Backproject({Uniform(rng, 200, 440), Uniform(rng, 150, 330)}, Uniform(rng, 600, 1000)));
    bop.AddImage("test", 1, im, testing::SyntheticImage(kCam, {GtInstance{1, gts.back()}}, testing::BlackImage()));
  }
  bop.Write();
  return gts;
}

// Proposals of image i = the ground truth gts[i] turned by exp(rotvec) and scaled in depth by `scale`.
std::vector<PoseEstimate> Perturbed(const std::vector<Rigid3d>& gts, const Eigen::Vector3d& rotvec, double scale) {
  std::vector<PoseEstimate> proposals;
  for (size_t im = 0; im < gts.size(); ++im) {
    PoseEstimate p{1, static_cast<int>(im), 1, 1.0, gts[im], -1.0};
    p.cam_from_model.rotation = ExpSO3(rotvec) * gts[im].rotation;
    p.cam_from_model.translation *= scale;
    proposals.push_back(p);
  }
  return proposals;
}

// ppc_eval refine of tmp's dataset ds/ and proposals.csv into `out` (a name in tmp).
RefineCommandOptions RefineOptions(const testing::TempDir& tmp, const std::string& out) {
  RefineCommandOptions o;
  o.dataset = tmp.File("ds");
  o.proposals = tmp.File("proposals.csv");
  o.out = tmp.File(out);
  return o;
}

// Reads a sweep CSV: header, then (x, estimated, true) rows.
std::vector<std::array<double, 3>> ReadSweep(const std::string& path, std::string* header) {
  std::vector<std::array<double, 3>> rows;
  std::istringstream in(ReadFile(path));
  std::getline(in, *header);
  std::array<double, 3> r{};
  char c1, c2;
  while (in >> r[0] >> c1 >> r[1] >> c2 >> r[2]) rows.push_back(r);
  return rows;
}

TEST_CASE("SweepCommand.OracleRotationAndDepthSweepsBottomOutAtTheTruth", "[eval]") {
  testing::TempDir tmp;
  Rng rng = testing::SeededRng("SweepCommand.OracleRotationAndDepthSweepsBottomOutAtTheTruth");
  MakeDataset(tmp.File("ds"), 2, rng);
  for (const SweepAxis axis : {SweepAxis::kY, SweepAxis::kDepth}) {
    SweepCommandOptions o;
    o.dataset = tmp.File("ds");
    o.frames = {"1:1:1"};
    o.axis = axis;
    o.range_deg = 10;
    o.step_deg = 2.5;
    o.out = tmp.File("sweep");
    REQUIRE(RunSweep(o) == 0);
    const std::string stem =
        tmp.File("sweep") + "/sweep_000001_000001_000001" + (axis == SweepAxis::kDepth ? "_depth" : "");
    CHECK(std::filesystem::exists(stem + ".png"));
    std::string header;
    const auto rows = ReadSweep(stem + ".csv", &header);
    CHECK(header == (axis == SweepAxis::kDepth ? "depth_pct,estimated_px,true_px" : "angle_deg,estimated_px,true_px"));
    REQUIRE(rows.size() == 9u);
    for (size_t i = 0; i < rows.size(); ++i) {
      INFO(EnumName(axis) << " " << rows[i][0]);
      CHECK(rows[i][0] == Approx(-10 + 2.5 * static_cast<double>(i)));
      CHECK(rows[i][1] == Approx(rows[i][2]).margin(0.05 * rows[i][2] + 0.01));  // the oracle is eq. (1)
      // Zero at the truth and growing away from it on both sides.
      if (i == 4) CHECK(rows[i][2] == Approx(0.0).margin(1e-6));
      if (i < 4) CHECK(rows[i][2] > rows[i + 1][2]);
      if (i > 4) CHECK(rows[i][2] > rows[i - 1][2]);
    }
  }
}

TEST_CASE("RefineCommand.OracleOneRowPerInputRow", "[eval]") {
  testing::TempDir tmp;
  Rng rng = testing::SeededRng("RefineCommand.OracleOneRowPerInputRow");
  const std::vector<Rigid3d> gts = MakeDataset(tmp.File("ds"), 6, rng);
  std::vector<PoseEstimate> proposals = Perturbed(gts, Eigen::Vector3d(0.1, -0.08, 0.05), 1.05);
  proposals[2].cam_from_model.translation = Eigen::Vector3d(9000, 0, 500);  // outside the image
  proposals[4].cam_from_model.rotation = Eigen::Vector3d(-1, -1, 1).asDiagonal() * proposals[4].cam_from_model.rotation;
  proposals[4].cam_from_model.translation *= -1.0;  // negative depth
  WriteResultsCsv(proposals, tmp.File("proposals.csv"));

  RefineCommandOptions o = RefineOptions(tmp, "out/refined.csv");
  o.overrides = {"refine.iterations=60"};
  REQUIRE(RunRefine(o) == 0);
  const std::vector<PoseEstimate> refined = ReadResultsCsv(o.out);
  REQUIRE(refined.size() == proposals.size());
  for (size_t i = 0; i < refined.size(); ++i) {
    CHECK(refined[i].im_id == proposals[i].im_id);
    CHECK(refined[i].time_s >= 0.0);
    if (i == 2) {
      CHECK(refined[i].cam_from_model.translation.x() == 9000.0);  // passed through
      continue;
    }
    CHECK(RotationAngleDeg(refined[i].cam_from_model.rotation * gts[i].rotation.transpose()) < 2.0);
    CHECK((refined[i].cam_from_model.translation - gts[i].translation).norm() < 10.0);
  }
  const nlohmann::json summary = nlohmann::json::parse(ReadFile(tmp.File("out/refined.summary.json")));
  CHECK(summary["status"]["ok"] == 5);
  CHECK(summary["status"]["outside_image"] == 1);
  CHECK(summary["depth_corrected"] == 1);
  CHECK(summary["iterations"] == 60);
  CHECK(std::filesystem::exists(tmp.File("out/resolved_config.yaml")));
}

TEST_CASE("RefineCommand.TimeIsTheWholeMethodPerImage", "[eval]") {
  // BOP's time is the whole method's per image: the proposal's time plus the refinement's. Two
  // frames refined jointly share one refinement time; the second frame's proposal has none (-1).
  testing::TempDir tmp;
  Rng rng = testing::SeededRng("RefineCommand.TimeIsTheWholeMethodPerImage");
  const std::vector<Rigid3d> gts = MakeDataset(tmp.File("ds"), 2, rng);
  std::vector<PoseEstimate> proposals{PoseEstimate{1, 0, 1, 1.0, gts[0], 0.5},
                                      PoseEstimate{1, 1, 1, 1.0, gts[1], -1.0}};
  for (PoseEstimate& p : proposals) p.cam_from_model.translation *= 1.03;
  WriteResultsCsv(proposals, tmp.File("proposals.csv"));
  RefineCommandOptions o = RefineOptions(tmp, "total.csv");
  o.overrides = {"refine.iterations=5"};
  o.batch_frames = 2;
  REQUIRE(RunRefine(o) == 0);
  const std::vector<PoseEstimate> total = ReadResultsCsv(o.out);
  const double refine_s = total[1].time_s;  // no proposal time: the refinement's alone
  CHECK(refine_s >= 0.0);
  CHECK(refine_s < 0.5);
  CHECK(total[0].time_s == Approx(0.5 + refine_s).epsilon(1e-9));
  o.time_mode = RefineTimeMode::kRefine;
  o.out = tmp.File("refine.csv");
  REQUIRE(RunRefine(o) == 0);
  const std::vector<PoseEstimate> alone = ReadResultsCsv(o.out);
  CHECK(alone[0].time_s < 0.5);
  CHECK(alone[0].time_s == alone[1].time_s);
}

TEST_CASE("RefineCommand.TraceHoldsEveryIterateOfEveryRow", "[eval]") {
  // --trace: per row, the start (the proposal), every iterate and the final pose with the
  // objective's value; a row outside the image is not refined and has no lines.
  testing::TempDir tmp;
  Rng rng = testing::SeededRng("RefineCommand.TraceHoldsEveryIterateOfEveryRow");
  const std::vector<Rigid3d> gts = MakeDataset(tmp.File("ds"), 3, rng);
  std::vector<PoseEstimate> proposals = Perturbed(gts, Eigen::Vector3d(0.08, 0.05, -0.06), 1.04);
  proposals[1].cam_from_model.translation = Eigen::Vector3d(9000, 0, 500);  // outside the image
  WriteResultsCsv(proposals, tmp.File("proposals.csv"));
  RefineCommandOptions o = RefineOptions(tmp, "refined.csv");
  o.trace = tmp.File("trace.csv");
  o.overrides = {"refine.iterations=12"};
  REQUIRE(RunRefine(o) == 0);
  const std::vector<PoseEstimate> refined = ReadResultsCsv(o.out);
  std::istringstream in(ReadFile(o.trace));
  std::string line;
  std::getline(in, line);
  CHECK(line == "scene_id,im_id,obj_id,est_line,twin,iteration,estimated_error_px,R,t");
  std::map<int, std::vector<std::pair<double, Rigid3d>>> by_image;  // im_id -> (estimate, pose) per iteration
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    REQUIRE(f.size() == 9u);
    const int im = std::stoi(f[1]);
    CHECK(std::stoi(f[3]) == im + 2);  // the proposal's line in its file (header = line 1)
    CHECK(f[4] == "0");
    CHECK(std::stoi(f[5]) == static_cast<int>(by_image[im].size()));
    Rigid3d pose;
    std::istringstream r(f[7]), t(f[8]);
    for (int i = 0; i < 9; ++i) r >> pose.rotation(i / 3, i % 3);
    for (int i = 0; i < 3; ++i) t >> pose.translation(i);
    by_image[im].emplace_back(std::stod(f[6]), pose);
  }
  REQUIRE(by_image.size() == 2u);
  CHECK(by_image.count(1) == 0);
  for (const auto& [im, its] : by_image) {
    INFO("image " << im);
    REQUIRE(its.size() == 13u);  // the start, 11 more iterates, the pose after the 12th step
    CHECK((its.front().second.translation - proposals[im].cam_from_model.translation).norm() < 1e-9);
    CHECK((its.back().second.translation - refined[im].cam_from_model.translation).norm() < 1e-9);
    CHECK(RotationAngleDeg(its.back().second.rotation * refined[im].cam_from_model.rotation.transpose()) < 1e-6);
    CHECK(its.back().first < 0.5 * its.front().first);  // the oracle's estimate falls
  }
}

TEST_CASE("RefineCommand.BadConfigKeyIsRejected", "[eval]") {
  testing::TempDir tmp;
  Rng rng = testing::SeededRng("RefineCommand.BadConfigKeyIsRejected");
  MakeDataset(tmp.File("ds"), 1, rng);
  WriteResultsCsv({PoseEstimate{}}, tmp.File("p.csv"));
  RefineCommandOptions o;
  o.dataset = tmp.File("ds");
  o.proposals = tmp.File("p.csv");
  o.out = tmp.File("r.csv");
  o.overrides = {"refine.iteratons=3"};
  CHECK_THROWS_WITH(RunRefine(o), Catch::Contains("iteratons"));
  CHECK_FALSE(std::filesystem::exists(tmp.File("r.csv")));
}

}  // namespace
}  // namespace ppc

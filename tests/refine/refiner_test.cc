#include "core/refine/refiner.h"

#include <catch2/catch.hpp>
#include <limits>

#include "core/geometry/so3.h"
#include "core/refine/oracle_error.h"
#include "tests/refine/refine_fixtures.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

using testing::kHeight;
using testing::kLmCam;
using testing::kWidth;

// Refines `n` oracle problems with the default-magnitude perturbations; returns the pass shares.
std::pair<double, double> OracleShares(const std::string& name, const RefineOptions& options, int n) {
  Rng rng = testing::SeededRng(name);
  const Eigen::Matrix3Xd points = testing::MakeObjectPoints(rng);
  const double diameter = testing::Diameter(points);
  std::vector<Rigid3d> gts;
  std::vector<std::unique_ptr<OracleErrorFunction>> oracles;
  std::vector<RefineProblem> problems;
  for (int i = 0; i < n; ++i) {
    gts.push_back(testing::RandomGtPose(rng));
    oracles.push_back(std::make_unique<OracleErrorFunction>(kLmCam, points, diameter, gts.back()));
    RefineProblem p;
    p.proposal = testing::PerturbPose(rng, gts.back(), diameter, 8.0, 0.03, 0.06);
    p.k = kLmCam;
    p.width = kWidth;
    p.height = kHeight;
    p.object.diameter_mm = diameter;
    p.error = oracles.back().get();
    problems.push_back(p);
  }
  const std::vector<RefineResult> results = Refiner(options).RefineMany(problems);
  int pass_cm = 0, pass_px = 0;
  for (int i = 0; i < n; ++i) {
    REQUIRE(results[i].stats.status == RefineStatus::kOk);
    pass_cm += testing::Passes5cm5deg(results[i].cam_from_model, gts[i]);
    pass_px += testing::PassesReproj5px(points, results[i].cam_from_model, gts[i]);
  }
  return {pass_cm / double(n), pass_px / double(n)};
}

TEST_CASE("Refiner.OracleConvergesFromPaperSizedProposals", "[refine]") {
  const RefineOptions options;
  const auto [cm, px] = OracleShares("Refiner.OracleConvergesFromPaperSizedProposals", options, 100);
  INFO("5cm/5deg " << cm << " reproj-5px " << px);
  CHECK(cm >= 0.95);
  CHECK(px >= 0.95);
}

TEST_CASE("Refiner.OracleConvergesWithCentralDifferencesAndBestIterate", "[refine]") {
  RefineOptions options;
  options.gradient = GradientScheme::kCentral;
  options.result = ResultIterate::kBest;
  const auto [cm, px] = OracleShares("Refiner.OracleConvergesWithCentralDifferencesAndBestIterate", options, 40);
  CHECK(cm >= 0.95);
  CHECK(px >= 0.95);
}

TEST_CASE("Refiner.StatsAndBatching", "[refine]") {
  Rng rng = testing::SeededRng("Refiner.StatsAndBatching");
  const Eigen::Matrix3Xd points = testing::MakeObjectPoints(rng, 200);
  const Rigid3d gt = testing::RandomGtPose(rng);
  OracleErrorFunction oracle(kLmCam, points, testing::Diameter(points), gt);
  RefineOptions options;
  options.iterations = 30;
  const Rigid3d proposal = testing::PerturbPose(rng, gt, testing::Diameter(points), 8.0, 0.03, 0.06);
  const RefineResult r =
      RefinePose(proposal, kLmCam, kWidth, kHeight, ObjectModel{testing::Diameter(points), {}}, oracle, options);
  CHECK(oracle.calls() == 31);  // one batch per iteration + the final iterate
  CHECK(oracle.poses_evaluated() == 30 * 7 + 1);
  CHECK(r.stats.iterations == 30);
  CHECK(r.stats.errors.size() == 30);
  CHECK(r.stats.iterates.size() == 31);
  CHECK(r.stats.evaluations == 211);
  CHECK(r.stats.final_error < r.stats.initial_error);
  CHECK(r.stats.time_s >= r.stats.error_time_s);
  // Same seed, same result.
  const RefineResult again =
      RefinePose(proposal, kLmCam, kWidth, kHeight, ObjectModel{testing::Diameter(points), {}}, oracle, options);
  CHECK((again.cam_from_model.translation - r.cam_from_model.translation).norm() == 0.0);
}

TEST_CASE("Refiner.SymmetricTwinIsChosenWhenItIsBetter", "[refine]") {
  Rng rng = testing::SeededRng("Refiner.SymmetricTwinIsChosenWhenItIsBetter");
  const Eigen::Matrix3Xd points = testing::MakeObjectPoints(rng, 300);
  const double diameter = testing::Diameter(points);
  const Rigid3d twin = RotationAboutAxis(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero(), 180.0);
  for (const bool flipped : {false, true}) {
    const Rigid3d gt = testing::RandomGtPose(rng);
    OracleErrorFunction oracle(kLmCam, points, diameter, gt);
    Rigid3d proposal = testing::PerturbPose(rng, gt, diameter, 5.0, 0.02, 0.03);
    if (flipped) proposal = proposal * twin;  // a proposal of the "wrong side"
    const RefineOptions options;
    const RefineResult r = RefinePose(proposal, kLmCam, kWidth, kHeight, ObjectModel{diameter, twin}, oracle, options);
    CHECK(r.stats.used_twin == flipped);
    CHECK(testing::Passes5cm5deg(r.cam_from_model, gt));
    CHECK(r.stats.evaluations == 2 * (100 * 7 + 1));
  }
}

TEST_CASE("Refiner.BadProposalsPassThrough", "[refine]") {
  Rng rng = testing::SeededRng("Refiner.BadProposalsPassThrough");
  const Eigen::Matrix3Xd points = testing::MakeObjectPoints(rng, 100);
  const double diameter = testing::Diameter(points);
  const Rigid3d gt = testing::RandomGtPose(rng);
  OracleErrorFunction oracle(kLmCam, points, diameter, gt);
  RefineOptions options;
  options.iterations = 20;
  std::vector<RefineProblem> problems(4);
  for (auto& p : problems) {
    p = RefineProblem{gt, kLmCam, kWidth, kHeight, ObjectModel{diameter, {}}, &oracle};
  }
  problems[0].proposal.translation.x() = std::numeric_limits<double>::quiet_NaN();
  problems[1].proposal.translation = Eigen::Vector3d(5000, 0, 500);  // far outside the image
  problems[2].proposal = CorrectNegativeDepth(testing::PerturbPose(rng, gt, diameter, 3.0, 0.01, 0.02));
  problems[3].error = nullptr;
  const std::vector<RefineResult> r = Refiner(options).RefineMany(problems);
  REQUIRE(r.size() == 4);
  CHECK(r[0].stats.status == RefineStatus::kNonFinite);
  CHECK(std::isnan(r[0].cam_from_model.translation.x()));
  CHECK(r[1].stats.status == RefineStatus::kOutsideImage);
  CHECK(r[1].cam_from_model.translation.x() == 5000.0);
  CHECK(r[2].stats.status == RefineStatus::kOk);
  CHECK(r[2].stats.depth_corrected);
  CHECK(r[2].cam_from_model.translation.z() > 0);
  CHECK(testing::Passes5cm5deg(r[2].cam_from_model, gt));
  CHECK(r[3].stats.status == RefineStatus::kFailed);
}

// An error function that fails: throws, or returns NaN.
class BrokenError : public ErrorFunction {
 public:
  explicit BrokenError(bool throws) : throws_(throws) {}
  std::vector<double> Evaluate(const std::vector<Rigid3d>& poses) override {
    if (throws_) throw std::runtime_error("broken");
    return std::vector<double>(poses.size(), std::numeric_limits<double>::quiet_NaN());
  }

 private:
  bool throws_;
};

// An error function that is flat (the gradient is zero, so theta stays at the proposal) and keeps
// every batch of poses it is asked for.
class RecordingFlatError : public ErrorFunction {
 public:
  std::vector<double> Evaluate(const std::vector<Rigid3d>& poses) override {
    batches.push_back(poses);
    return std::vector<double>(poses.size(), 1.0);
  }
  std::vector<std::vector<Rigid3d>> batches;
};

// refine.fd_schedule multiplies the three finite-difference steps per iteration: the stencil's
// rotation offsets are fd_step_rotation x the multiplier (as an angle), its depth offsets
// exp(+-fd_step_log_depth x the multiplier) in z.
TEST_CASE("Refiner.FiniteDifferenceStepsFollowTheirSchedule", "[refine]") {
  RefineOptions options;
  options.iterations = 4;
  options.fd_step_rotation = 0.01;
  options.fd_step_log_depth = 0.005;
  options.fd_schedule.iterations = {0, 2};
  options.fd_schedule.multipliers = {3.0, 1.0};
  RecordingFlatError flat;
  const Rigid3d pose(ExpSO3(Eigen::Vector3d(0.2, -0.1, 0.3)), Eigen::Vector3d(20, -10, 800));
  RefinePose(pose, kLmCam, kWidth, kHeight, ObjectModel{100.0, {}}, flat, options);
  REQUIRE(flat.batches.size() == 5);                  // 4 iterations + the final iterate
  const double multipliers[] = {3.0, 2.0, 1.0, 1.0};  // cosine halfway between the knots at 1
  for (int it = 0; it < 4; ++it) {
    const std::vector<Rigid3d>& b = flat.batches[it];
    REQUIRE(b.size() == 7);
    double max_angle = 0.0, max_log_z = 0.0;
    for (size_t i = 1; i < b.size(); ++i) {
      max_angle = std::max(max_angle, RotationAngleDeg(b[i].rotation * b[0].rotation.transpose()));
      max_log_z = std::max(max_log_z, std::abs(std::log(b[i].translation.z() / b[0].translation.z())));
    }
    INFO("iteration " << it);
    CHECK(max_angle == Approx(0.01 * multipliers[it] * 180.0 / M_PI).epsilon(1e-6));
    CHECK(max_log_z == Approx(0.005 * multipliers[it]).epsilon(1e-6));
  }
  options.fd_schedule.multipliers = {3.0, 0.0};
  CHECK_THROWS(options.Check());
}

TEST_CASE("Refiner.FailingErrorFunctionIsReported", "[refine]") {
  const Rigid3d pose(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 800));
  for (const bool throws : {true, false}) {
    BrokenError broken(throws);
    const RefineOptions options;
    const RefineResult r = RefinePose(pose, kLmCam, kWidth, kHeight, ObjectModel{100.0, {}}, broken, options);
    CHECK(r.stats.status == RefineStatus::kFailed);
    CHECK(r.cam_from_model.translation.z() == 800.0);
  }
}

}  // namespace
}  // namespace ppc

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

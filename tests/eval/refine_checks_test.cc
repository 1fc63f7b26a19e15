// The checks of refined poses (eval/refine_checks.h): the second opinion gives a refined pose the
// proposal back exactly when the second critic estimates it worse than the proposal by more than
// the tolerance (checked against that critic's own estimates), and the summary counts what it did.
#include "eval/refine_checks.h"

#include <torch/torch.h>

#include <nlohmann/json.hpp>

#include "core/geometry/so3.h"
#include "core/render/primitive_meshes.h"
#include "core/util/errors.h"
#include "core/util/rng.h"
#include "tests/support/temp_dir.h"
#include "tests/support/untrained_critic.h"

// glog (pulled in by libtorch) defines CHECK; Catch2's must win in tests.
#undef CHECK
#include <catch2/catch.hpp>

namespace ppc {
namespace {

// An untrained critic of the CPU profile's input size and width whose estimates differ from pose to
// pose, which is all the check needs: its fc biases are raised so that the fc ReLUs pass something
// (at their initial values this untrained network's estimate was one constant).
std::string WriteSecondCritic(const testing::TempDir& dir) {
  testing::UntrainedCritic c;
  c.input_size = 128;
  c.width = 0.25;
  c.fc_bias = 0.5f;
  return testing::WriteUntrainedCritic(dir.File("second.pt"), c);
}

TEST_CASE("RefineChecks.SecondOpinionRevertsWhatTheOtherCriticEstimatesWorse", "[eval]") {
  testing::TempDir dir;
  Rng rng = testing::SeededRng("RefineChecks.SecondOpinionRevertsWhatTheOtherCriticEstimatesWorse");
  EvalConfig config;
  config.critic.device = DeviceChoice::kCpu;
  std::map<int, EvalObject> objects;
  EvalObject& o = objects[3];
  o.obj_id = 3;
  o.mesh = MakeGeodesicSphere(8, 50.0f, Eigen::Vector3f(0.8f, 0.3f, 0.2f));
  o.model.diameter_mm = 100.0;
  Renderer renderer;
  int renderer_calls = 0;
  auto renderer_fn = [&] {
    ++renderer_calls;
    return &renderer;
  };
  auto mesh_fn = [](int) -> int { throw std::logic_error("the second opinion needs no mesh id"); };
  const Intrinsics k{572.4, 573.6, 325.3, 242.0};
  cv::Mat rgb(480, 640, CV_8UC3);
  cv::randu(rgb, 0, 255);

  {  // both checks off: nothing runs, nothing is made
    RefineChecks off(config, objects, renderer_fn, mesh_fn);
    CHECK_FALSE(off.enabled());
    nlohmann::json j;
    off.Summarise(&j);
    CHECK(j.is_null());
  }

  config.second_opinion.critics = WriteSecondCritic(dir);
  config.second_opinion.tolerance_px = 0.0;
  CriticBackend reference(config.second_opinion.critics, &renderer, o.mesh, o.model.diameter_mm, config.critic);
  RefineChecks checks(config, objects, renderer_fn, mesh_fn);
  REQUIRE(checks.enabled());
  int kept = 0, reverted = 0;
  for (int i = 0; i < 6; ++i) {
    const Rigid3d proposal(ExpSO3(RandomUnitVector(rng) * 0.3), Eigen::Vector3d(Normal(rng, 0, 20), 0, 600));
    const Rigid3d refined(ExpSO3(RandomUnitVector(rng) * 0.3) * proposal.rotation,
                          proposal.translation + Eigen::Vector3d(Normal(rng, 0, 20), Normal(rng, 0, 20), 0));
    const std::vector<double> e = CriticErrorFunction(&reference, rgb, k).Evaluate({proposal, refined});
    INFO("second critic: " << e[0] << " -> " << e[1]);
    REQUIRE(e[0] != e[1]);
    const bool keep = checks.Keep(rgb, k, 3, proposal, refined);
    CHECK(keep == (e[1] <= e[0]));
    // Swapped, the other answer: the check reads the estimates, not the order.
    CHECK(checks.Keep(rgb, k, 3, refined, proposal) == !keep);
    keep ? ++kept : ++reverted;
  }
  nlohmann::json j;
  checks.Summarise(&j);
  CHECK(j["second_opinion_checked"] == 12);
  CHECK(j["second_opinion_reverted"] == 6);  // one of each swapped pair
  CHECK_FALSE(j.contains("edge_checked"));
  CHECK(renderer_calls == 1);  // the second critic is loaded once per object

  // A tolerance above every difference keeps everything.
  config.second_opinion.tolerance_px = 1e9;
  RefineChecks lenient(config, objects, renderer_fn, mesh_fn);
  const Rigid3d p(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 600));
  const Rigid3d q(ExpSO3(Eigen::Vector3d(0.4, 0, 0)), Eigen::Vector3d(30, 0, 600));
  CHECK(lenient.Keep(rgb, k, 3, p, q));
  CHECK(lenient.Keep(rgb, k, 3, q, p));
  INFO("kept " << kept << ", reverted " << reverted);
}

TEST_CASE("RefineChecks.ViewCheckJudgesOnTheViewsRefinementDidNotAverage", "[eval]") {
  testing::TempDir dir;
  Rng rng = testing::SeededRng("RefineChecks.ViewCheckJudgesOnTheViewsRefinementDidNotAverage");
  const testing::UntrainedCritic tiny = testing::ResponsiveUntrainedCritic();
  const std::string checkpoint = testing::WriteUntrainedCritic(dir.File("critic.pt"), tiny);
  EvalConfig config;
  config.critic.device = DeviceChoice::kCpu;
  config.critic.test_views = 2;  // the objective: as is and turned 180 degrees
  config.view_check.enabled = true;
  config.Check();
  Renderer renderer;
  std::map<int, EvalObject> objects;
  EvalObject& o = objects[3];
  o.obj_id = 3;
  o.mesh = MakeGeodesicSphere(8, 50.0f, Eigen::Vector3f(0.8f, 0.3f, 0.2f));
  o.model.diameter_mm = 100.0;
  o.critic = std::make_unique<CriticBackend>(checkpoint, &renderer, o.mesh, o.model.diameter_mm, config.critic);
  objects[4].obj_id = 4;  // refined by the oracle: no critic, nothing to check
  auto renderer_fn = [&] { return &renderer; };
  auto mesh_fn = [](int) -> int { throw std::logic_error("the view check needs no mesh id"); };
  const Intrinsics k{572.4, 573.6, 325.3, 242.0};
  cv::Mat rgb(480, 640, CV_8UC3);
  cv::randu(rgb, 0, 255);
  // The reference: the same critic on the quarter turns (90 and 270 degrees) alone.
  CriticBackend held_out(checkpoint, &renderer, o.mesh, o.model.diameter_mm, config.critic);
  held_out.set_views({1, 3});
  RefineChecks checks(config, objects, renderer_fn, mesh_fn);
  REQUIRE(checks.enabled());
  int disagreements = 0;
  for (int i = 0; i < 8; ++i) {
    const Rigid3d proposal(ExpSO3(RandomUnitVector(rng) * 0.3), Eigen::Vector3d(Normal(rng, 0, 20), 0, 600));
    const Rigid3d refined(ExpSO3(RandomUnitVector(rng) * 0.3) * proposal.rotation,
                          proposal.translation + Eigen::Vector3d(Normal(rng, 0, 20), Normal(rng, 0, 20), 0));
    const std::vector<double> e = CriticErrorFunction(&held_out, rgb, k).Evaluate({proposal, refined});
    const std::vector<double> own = CriticErrorFunction(o.critic.get(), rgb, k).Evaluate({proposal, refined});
    INFO("held-out views: " << e[0] << " -> " << e[1] << "; the objective's: " << own[0] << " -> " << own[1]);
    REQUIRE(e[0] != e[1]);
    CHECK(own[0] != Approx(e[0]).epsilon(1e-6));  // other views, other estimates
    disagreements += (own[1] <= own[0]) != (e[1] <= e[0]);
    const bool keep = checks.Keep(rgb, k, 3, proposal, refined);
    CHECK(keep == (e[1] <= e[0]));
    CHECK(checks.Keep(rgb, k, 3, refined, proposal) == !keep);
    CHECK(o.critic->views() == std::vector<int>{0, 2});  // the objective's views are back
    CHECK(checks.Keep(rgb, k, 4, proposal, refined));    // the oracle's object: kept, not counted
  }
  INFO("the objective's views and the held-out ones disagreed on " << disagreements << " of 8");
  nlohmann::json j;
  checks.Summarise(&j);
  CHECK(j["view_check_checked"] == 16);
  CHECK(j["view_check_reverted"] == 8);  // one of each swapped pair
  CHECK(j["view_check_mean_proposal_px"] == Approx(j["view_check_mean_refined_px"].get<double>()));

  // The whole objective: an ensemble member of the same patches is judged on its held-out views too.
  testing::UntrainedCritic other = tiny;
  other.seed = tiny.seed + 1;
  const std::string member = testing::WriteUntrainedCritic(dir.File("member.pt"), other);
  REQUIRE(o.critic->AddEnsembleMember(member));
  CriticBackend held_out_pair(checkpoint, &renderer, o.mesh, o.model.diameter_mm, config.critic);
  REQUIRE(held_out_pair.AddEnsembleMember(member));
  held_out_pair.set_views({1, 3});
  const Rigid3d p(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 600));
  const Rigid3d q(ExpSO3(Eigen::Vector3d(0.3, 0, 0)), Eigen::Vector3d(25, -10, 610));
  const std::vector<double> e = CriticErrorFunction(&held_out_pair, rgb, k).Evaluate({p, q});
  REQUIRE(e[0] != e[1]);
  CHECK(checks.Keep(rgb, k, 3, p, q) == (e[1] <= e[0]));
  CHECK(checks.Keep(rgb, k, 3, q, p) == (e[0] <= e[1]));

  // A tolerance above every difference keeps everything.
  config.view_check.tolerance_px = 1e9;
  RefineChecks lenient(config, objects, renderer_fn, mesh_fn);
  CHECK(lenient.Keep(rgb, k, 3, p, q));
  CHECK(lenient.Keep(rgb, k, 3, q, p));
}

TEST_CASE("RefineChecks.ViewCheckConfig", "[eval]") {
  EvalConfig c;
  c.view_check.enabled = true;
  for (int views : {1, 2, 4}) {
    c.critic.test_views = views;
    c.Check();
  }
  c.critic.test_views = 8;  // no view left over
  CHECK_THROWS_WITH(c.Check(), Catch::Contains("view_check.enabled"));
  c.ensemble.critics = "generic";  // an ensemble's views are ensemble.test_views'
  c.ensemble.test_views = 2;
  CHECK(c.RefiningTestViews() == 2);
  c.Check();
  c.ensemble.test_views = 0;  // 0: critic.test_views
  CHECK_THROWS_WITH(c.Check(), Catch::Contains("view_check.enabled"));
  c.view_check.enabled = false;
  c.Check();
  c.view_check.tolerance_px = -0.5;
  CHECK_THROWS_WITH(c.Check(), Catch::Contains("view_check.tolerance_px"));
}

TEST_CASE("RefineChecks.SecondOpinionConfig", "[eval]") {
  SecondOpinionOptions o;
  o.Check();  // off by default
  o.critics = "oracle";
  CHECK_THROWS_WITH(o.Check(), Catch::Contains("second_opinion.critics"));
  o.critics = "generic";
  o.tolerance_px = -1;
  CHECK_THROWS_WITH(o.Check(), Catch::Contains("second_opinion.tolerance_px"));
}

}  // namespace
}  // namespace ppc

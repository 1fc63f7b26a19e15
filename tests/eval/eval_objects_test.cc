// Which critic ppc_eval uses for an object (eval/eval_objects.h): a folder of obj_XXXXXX/ critics,
// one critic for every object ('generic' or a checkpoint), and --fallback for the objects a folder
// has none for; and the objective of an object with an ensemble of critics.
#include "eval/eval_objects.h"

#include <torch/torch.h>

#include <cstdlib>

#include "core/geometry/so3.h"
#include "core/render/primitive_meshes.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "tests/support/temp_dir.h"
#include "tests/support/untrained_critic.h"

// glog (pulled in by libtorch) defines CHECK; Catch2's must win in tests.
#undef CHECK
#include <catch2/catch.hpp>

namespace ppc {
namespace {

TEST_CASE("EvalObjects.CriticOfEachObject", "[eval]") {
  testing::TempDir dir;
  EnsureDirectory(dir.File("critics/obj_000001"));
  WriteFileAtomic(dir.File("critics/obj_000001/critic.pt"), "x");
  WriteFileAtomic(dir.File("one.pt"), "x");
  const std::string critics = dir.File("critics");
  CHECK(CriticCheckpointFor(critics, "", 1) == dir.File("critics/obj_000001/critic.pt"));
  // An object without a critic is an error naming it, the folder and the way out ...
  REQUIRE_THROWS_AS(CriticCheckpointFor(critics, "", 2), IoError);
  REQUIRE_THROWS_WITH(CriticCheckpointFor(critics, "", 2), Catch::Contains("no critic for object 2") &&
                                                               Catch::Contains(critics) &&
                                                               Catch::Contains("--fallback generic"));
  // ... unless a fallback is given; objects that have their own keep it.
  CHECK(CriticCheckpointFor(critics, dir.File("one.pt"), 2) == dir.File("one.pt"));
  CHECK(CriticCheckpointFor(critics, dir.File("one.pt"), 1) == dir.File("critics/obj_000001/critic.pt"));
  // One checkpoint for every object.
  CHECK(CriticCheckpointFor(dir.File("one.pt"), "", 7) == dir.File("one.pt"));
  // 'generic': the shipped critic (here a PPC_CRITICS_DIR of the test's own).
  EnsureDirectory(dir.File("shipped/generic/checkpoints"));
  WriteFileAtomic(dir.File("shipped/generic/checkpoints/last.pt"), "x");
  setenv("PPC_CRITICS_DIR", dir.File("shipped").c_str(), 1);
  CHECK(CriticCheckpointFor("generic", "", 3) == dir.File("shipped/generic/checkpoints/last.pt"));
  CHECK(CriticCheckpointFor(critics, "generic", 3) == dir.File("shipped/generic/checkpoints/last.pt"));
  unsetenv("PPC_CRITICS_DIR");
  CHECK_THROWS_WITH(CriticCheckpointFor(dir.File("nowhere"), "", 1), Catch::Contains("neither 'oracle'"));
}

// config ensemble.critics (eval/eval_objects.h MakeCriticError): the objective is the mean of the
// object's critic and the ensemble's, checked against each critic's own estimates.
TEST_CASE("EvalObjects.EnsembleObjectiveIsTheMeanOfBothCritics", "[eval]") {
  testing::TempDir dir;
  EvalConfig config;
  config.critic.device = DeviceChoice::kCpu;
  Renderer renderer;
  EvalObject o;
  o.obj_id = 3;
  o.mesh = MakeGeodesicSphere(8, 50.0f, Eigen::Vector3f(0.8f, 0.3f, 0.2f));
  o.model.diameter_mm = 100.0;
  testing::UntrainedCritic other;
  other.input_size = 128;
  other.width = 0.25;
  other.fc_bias = 0.3f;
  other.seed = 11;
  testing::UntrainedCritic one = other;
  one.fc_bias = 0.5f;
  one.seed = 3;
  const std::string first = testing::WriteUntrainedCritic(dir.File("one.pt"), one);
  const std::string second = testing::WriteUntrainedCritic(dir.File("other.pt"), other);
  o.critic = std::make_unique<CriticBackend>(first, &renderer, o.mesh, o.model.diameter_mm, config.critic);
  CriticBackend alone(second, &renderer, o.mesh, o.model.diameter_mm, config.critic);
  const Intrinsics k{572.4, 573.6, 325.3, 242.0};
  cv::Mat rgb(480, 640, CV_8UC3);
  cv::randu(rgb, 0, 255);
  const std::vector<Rigid3d> poses = {Rigid3d(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 600)),
                                      Rigid3d(ExpSO3(Eigen::Vector3d(0.3, 0, 0)), Eigen::Vector3d(20, -10, 650))};
  const std::vector<double> a = CriticErrorFunction(o.critic.get(), rgb, k).Evaluate(poses);
  const std::vector<double> b = CriticErrorFunction(&alone, rgb, k).Evaluate(poses);
  REQUIRE(a != b);
  // Without an ensemble: the critic alone.
  CHECK(MakeCriticError(o, rgb, k)->Evaluate(poses) == a);
  o.ensemble.push_back(std::make_unique<CriticBackend>(second, &renderer, o.mesh, o.model.diameter_mm, config.critic));
  const std::vector<double> mean = MakeCriticError(o, rgb, k)->Evaluate(poses);
  REQUIRE(mean.size() == 2);
  for (size_t i = 0; i < 2; ++i) CHECK(mean[i] == Approx((a[i] + b[i]) / 2).epsilon(1e-6));
  // A second critic of the same patch geometry is averaged inside the first backend (the patches
  // made once): the very same numbers as the two backends' ensemble; one of another geometry is
  // refused there.
  EvalObject shared;
  shared.critic = std::make_unique<CriticBackend>(first, &renderer, o.mesh, o.model.diameter_mm, config.critic);
  REQUIRE(shared.critic->AddEnsembleMember(second));
  CHECK(shared.critic->ensemble_size() == 2);
  CHECK(MakeCriticError(shared, rgb, k)->Evaluate(poses) == mean);
  testing::UntrainedCritic small;  // 64-px input
  CHECK_FALSE(shared.critic->AddEnsembleMember(testing::WriteUntrainedCritic(dir.File("small.pt"), small)));
  CHECK(shared.critic->ensemble_size() == 2);
  // The oracle is no member of an ensemble.
  config.ensemble.critics = "oracle";
  CHECK_THROWS_WITH(config.ensemble.Check(), Catch::Contains("ensemble.critics"));
}

}  // namespace
}  // namespace ppc

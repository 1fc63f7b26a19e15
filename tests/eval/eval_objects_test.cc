// Which critic ppc_eval uses for an object (eval/eval_objects.h): a folder of obj_XXXXXX/ critics,
// one critic for every object ('generic' or a checkpoint), and --fallback for the objects a folder
// has none for; and the objective of an object with an ensemble of critics.
#include "eval/eval_objects.h"

#include <torch/torch.h>

#include <cstdlib>

#include "core/geometry/so3.h"
#include "core/io/bop/dataset.h"
#include "core/io/bop/models_info.h"
#include "core/render/primitive_meshes.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "tests/support/synthetic_bop.h"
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

// ensemble.critics as a comma-separated list: LoadEvalObjects puts every entry in the objective (here
// all of one patch geometry, so all inside the object's one backend), whose estimate is the mean of
// the three critics' own; empty entries and the oracle are refused.
TEST_CASE("EvalObjects.EnsembleOfThreeCriticsFromAList", "[eval]") {
  EnsembleOptions list;
  CHECK(list.List().empty());
  list.critics = "a.pt, b/ ,generic";
  CHECK(list.List() == std::vector<std::string>{"a.pt", "b/", "generic"});
  list.critics = "a.pt,,b.pt";
  CHECK_THROWS_WITH(list.Check(), Catch::Contains("empty entry"));
  list.critics = "a.pt,oracle";
  CHECK_THROWS_WITH(list.Check(), Catch::Contains("oracle"));

  testing::TempDir dir;
  testing::SyntheticBop bop(dir.File("ds"));
  ObjectInfo info;
  info.diameter_mm = 100.0;
  bop.AddObject(1, MakeGeodesicSphere(8, 50.0f, Eigen::Vector3f(0.8f, 0.3f, 0.2f)), info);
  bop.Write();
  std::vector<std::string> files;
  for (int i = 0; i < 3; ++i) {
    testing::UntrainedCritic c;
    c.input_size = 128;
    c.width = 0.25;
    c.fc_bias = 0.2f + 0.2f * static_cast<float>(i);
    c.seed = 5 + i;
    files.push_back(testing::WriteUntrainedCritic(dir.File("c" + std::to_string(i) + ".pt"), c));
  }
  EvalConfig config;
  config.critic.device = DeviceChoice::kCpu;
  config.ensemble.critics = files[1] + "," + files[2];
  Renderer renderer;
  const BopDataset dataset(dir.File("ds"));
  std::map<int, EvalObject> objects = LoadEvalObjects(dataset, {1}, files[0], config, &renderer);
  const EvalObject& o = objects.at(1);
  CHECK(o.critic->ensemble_size() == 3);
  CHECK(o.ensemble.empty());
  const Intrinsics k{572.4, 573.6, 325.3, 242.0};
  cv::Mat rgb(480, 640, CV_8UC3);
  cv::randu(rgb, 0, 255);
  const std::vector<Rigid3d> poses = {Rigid3d(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 600)),
                                      Rigid3d(ExpSO3(Eigen::Vector3d(0, 0.2, 0.1)), Eigen::Vector3d(-15, 10, 700))};
  std::vector<double> sum(poses.size(), 0.0);
  for (const std::string& f : files) {
    CriticBackend alone(f, &renderer, o.mesh, o.model.diameter_mm, config.critic);
    const std::vector<double> e = CriticErrorFunction(&alone, rgb, k).Evaluate(poses);
    for (size_t i = 0; i < poses.size(); ++i) sum[i] += e[i];
  }
  const std::vector<double> mean = MakeCriticError(o, rgb, k)->Evaluate(poses);
  REQUIRE(mean.size() == poses.size());
  for (size_t i = 0; i < poses.size(); ++i) CHECK(mean[i] == Approx(sum[i] / 3).epsilon(1e-6));
  // ensemble.test_views: the views of every critic of an ensemble (0: critic.test_views); a single
  // critic keeps critic.test_views.
  config.critic.test_views = 4;
  config.ensemble.test_views = 2;
  CHECK(LoadEvalObjects(dataset, {1}, files[0], config, &renderer).at(1).critic->test_views() == 2);
  config.ensemble.test_views = 0;
  CHECK(LoadEvalObjects(dataset, {1}, files[0], config, &renderer).at(1).critic->test_views() == 4);
  config.ensemble.test_views = 2;
  const std::string ensemble_critics = config.ensemble.critics;
  config.ensemble.critics = "";
  CHECK(LoadEvalObjects(dataset, {1}, files[0], config, &renderer).at(1).critic->test_views() == 4);
  config.ensemble.test_views = 3;
  CHECK_THROWS_WITH(config.ensemble.Check(), Catch::Contains("ensemble.test_views"));
  config.ensemble.test_views = 0;
  config.ensemble.critics = ensemble_critics;
  // One of the first critic's patch geometry and one of another: refused (unequal weights).
  testing::UntrainedCritic small;  // 64-px input
  config.ensemble.critics = files[1] + "," + testing::WriteUntrainedCritic(dir.File("small.pt"), small);
  CHECK_THROWS_WITH(LoadEvalObjects(dataset, {1}, files[0], config, &renderer), Catch::Contains("one patch geometry"));
}

}  // namespace
}  // namespace ppc

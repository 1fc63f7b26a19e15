// CriticErrorFunction with a real (tiny, untrained) critic and the real renderer: pipelined patch
// making gives exactly the estimates of the plain path, and EvaluateMany over several observations
// equals one Evaluate per observation.
#include "core/refine/critic_error.h"

#include <torch/torch.h>

#include "core/geometry/so3.h"
#include "core/model/checkpoint.h"
#include "core/model/critic.h"
#include "core/render/primitive_meshes.h"
#include "tests/support/temp_dir.h"

// glog (pulled in by libtorch) defines CHECK; Catch2's must win in tests.
#undef CHECK
#include <catch2/catch.hpp>

namespace ppc {
namespace {

std::string WriteTinyCritic(const testing::TempDir& dir) {
  torch::manual_seed(3);
  CriticOptions o;
  o.input_size = 64;
  o.width = 0.125;
  o.fc_hidden = 16;
  Critic critic(o);
  const std::string path = dir.File("critic.pt");
  SaveCheckpoint(path, critic, nullptr, CheckpointState{});
  return path;
}

std::vector<Rigid3d> Candidates(Rng& rng, int n) {
  std::vector<Rigid3d> poses;
  for (int i = 0; i < n; ++i) {
    poses.emplace_back(ExpSO3(Eigen::Vector3d(Normal(rng, 0, 0.3), Normal(rng, 0, 0.3), Normal(rng, 0, 0.3))),
                       Eigen::Vector3d(Normal(rng, 0, 20), Normal(rng, 0, 20), 600 + Normal(rng, 0, 30)));
  }
  return poses;
}

TEST_CASE("CriticErrorFunction.PipelineMatchesPlainPath", "[refine]") {
  testing::TempDir dir;
  Rng rng = testing::SeededRng("CriticErrorFunction.PipelineMatchesPlainPath");
  const std::string checkpoint = WriteTinyCritic(dir);
  Renderer renderer;
  const Mesh mesh = MakeGeodesicSphere(8, 50.0f, Eigen::Vector3f(0.8f, 0.3f, 0.2f));
  const Intrinsics k{572.4, 573.6, 325.3, 242.0};
  cv::Mat image_a(480, 640, CV_8UC3), image_b(480, 640, CV_8UC3);
  cv::randu(image_a, 0, 255);
  cv::randu(image_b, 0, 255);

  CriticErrorOptions plain_options;
  plain_options.device = "cpu";
  plain_options.pipeline = false;  // the default is on: compare against the plain path
  CriticErrorOptions piped_options = plain_options;
  piped_options.pipeline = true;
  piped_options.pipeline_min_chunk = 4;
  CriticBackend plain(checkpoint, &renderer, mesh, 100.0, plain_options);
  CriticBackend piped(checkpoint, &renderer, mesh, 100.0, piped_options);

  const std::vector<Rigid3d> poses_a = Candidates(rng, 13), poses_b = Candidates(rng, 7);
  CriticErrorFunction plain_a(&plain, image_a, k), plain_b(&plain, image_b, k);
  CriticErrorFunction piped_a(&piped, image_a, k), piped_b(&piped, image_b, k);
  const std::vector<double> ea = plain_a.Evaluate(poses_a), eb = plain_b.Evaluate(poses_b);
  const auto joint = piped.EvaluateMany({&piped_a, &piped_b}, {poses_a, poses_b});
  REQUIRE(joint.size() == 2);
  REQUIRE(joint[0].size() == poses_a.size());
  REQUIRE(joint[1].size() == poses_b.size());
  for (size_t i = 0; i < poses_a.size(); ++i) CHECK(joint[0][i] == Approx(ea[i]).epsilon(1e-5));
  for (size_t i = 0; i < poses_b.size(); ++i) CHECK(joint[1][i] == Approx(eb[i]).epsilon(1e-5));
  // The estimates depend on the pose (a constant function would pass the equalities above).
  CHECK(*std::max_element(ea.begin(), ea.end()) > *std::min_element(ea.begin(), ea.end()));
  CHECK(piped.timing().poses == 20);
}

}  // namespace
}  // namespace ppc

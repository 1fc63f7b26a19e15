// CriticErrorFunction with a real (tiny, untrained) critic and the real renderer: pipelined patch
// making gives exactly the estimates of the plain path, and EvaluateMany over several observations
// equals one Evaluate per observation.
#include "core/refine/critic_error.h"

#include <algorithm>

#include <torch/torch.h>

#include "core/geometry/so3.h"
#include "core/model/checkpoint.h"
#include "core/render/primitive_meshes.h"
#include "core/util/errors.h"
#include "tests/support/temp_dir.h"
#include "tests/support/tinted_frame.h"
#include "tests/support/untrained_critic.h"

// glog (pulled in by libtorch) defines CHECK; Catch2's must win in tests.
#undef CHECK
#include <catch2/catch.hpp>

namespace ppc {
namespace {

// A tiny untrained critic saved with the patch geometry of zoom `zoom_scale`.
std::string WriteTinyCritic(const testing::TempDir& dir, double zoom_scale = 1.2) {
  testing::UntrainedCritic c;
  c.zoom_scale = zoom_scale;
  return testing::WriteUntrainedCritic(dir.File("critic.pt"), c);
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
  plain_options.device = DeviceChoice::kCpu;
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

TEST_CASE("CriticBackend.PatchesFollowTheCheckpointsContract", "[refine]") {
  // A critic trained at zoom 1.5 gets zoom 1.5 patches; no eval option can change the zoom, and
  // critic.render_size replaces only the render size (with a warning).
  testing::TempDir dir;
  const std::string checkpoint = WriteTinyCritic(dir, 1.5);
  Renderer renderer;
  const Mesh mesh = MakeGeodesicSphere(8, 50.0f, Eigen::Vector3f(0.8f, 0.3f, 0.2f));
  CriticErrorOptions options;
  options.device = DeviceChoice::kCpu;
  CriticBackend backend(checkpoint, &renderer, mesh, 100.0, options);
  CHECK(backend.patch().zoom_scale == 1.5);
  CHECK(backend.patch().input_size == 64);
  CHECK(backend.patch().render_size == 32);
  const Intrinsics k{572.4, 573.6, 325.3, 242.0};
  cv::Mat image(480, 640, CV_8UC3);
  cv::randu(image, 0, 255);
  const std::vector<Rigid3d> poses = {Rigid3d(ExpSO3(Eigen::Vector3d(0.1, 0.2, 0.0)), Eigen::Vector3d(5, -3, 600))};
  const std::vector<PatchPair> got = backend.Patches(image, k, poses);
  PatchGeometry at_12 = backend.patch();
  at_12.zoom_scale = 1.2;
  const int mesh_id = renderer.AddMesh(mesh);
  const std::vector<PatchPair> other = MakePatches(renderer, mesh_id, 100.0, image, k, poses, at_12);
  const std::vector<PatchPair> same = MakePatches(renderer, mesh_id, 100.0, image, k, poses, backend.patch());
  CHECK(cv::norm(got[0].observed, same[0].observed, cv::NORM_INF) == 0.0);
  CHECK(cv::norm(got[0].rendered, same[0].rendered, cv::NORM_INF) == 0.0);
  CHECK(cv::norm(got[0].observed, other[0].observed, cv::NORM_INF) > 0.0);
  options.render_size = 48;
  CHECK(CriticBackend(checkpoint, &renderer, mesh, 100.0, options).patch().render_size == 48);
}

// critic.test_views: each estimate is the mean of the plain estimates of the same pair turned by
// quarter turns (counter-clockwise, as torch::rot90 turns dims {2, 3}) and, for 8, mirrored left
// to right first; the turned pairs made here by OpenCV, independently of the backend's tensors.
TEST_CASE("CriticBackend.TestViewsAverageTurnedAndMirroredPatches", "[refine]") {
  testing::TempDir dir;
  Rng rng = testing::SeededRng("CriticBackend.TestViewsAverageTurnedAndMirroredPatches");
  const testing::UntrainedCritic tiny = testing::ResponsiveUntrainedCritic();
  const std::string checkpoint = testing::WriteUntrainedCritic(dir.File("critic.pt"), tiny);
  Renderer renderer;
  const Mesh mesh = MakeGeodesicSphere(8, 50.0f, Eigen::Vector3f(0.8f, 0.3f, 0.2f));
  const Intrinsics k{572.4, 573.6, 325.3, 242.0};
  cv::Mat image(480, 640, CV_8UC3);
  cv::randu(image, 0, 255);
  CriticErrorOptions options;
  options.device = DeviceChoice::kCpu;
  CriticBackend plain(checkpoint, &renderer, mesh, 100.0, options);
  const std::vector<PatchPair> pairs = plain.Patches(image, k, Candidates(rng, 5));
  const auto view = [](const cv::Mat& m, int v) {
    cv::Mat out = m.clone();
    if (v >= 4) cv::flip(m, out, 1);
    static const int kTurn[] = {0, cv::ROTATE_90_COUNTERCLOCKWISE, cv::ROTATE_180, cv::ROTATE_90_CLOCKWISE};
    if (v % 4 != 0) cv::rotate(out.clone(), out, kTurn[v % 4]);
    return out;
  };
  const std::vector<double> as_is = plain.Forward(pairs);
  const auto expected_of = [&](const std::vector<int>& which) {
    std::vector<double> expected(pairs.size(), 0.0);
    for (int v : which) {
      std::vector<PatchPair> turned;
      for (const PatchPair& p : pairs) turned.push_back({view(p.observed, v), view(p.rendered, v)});
      const std::vector<double> e = plain.Forward(turned);
      for (size_t i = 0; i < e.size(); ++i) expected[i] += e[i] / static_cast<double>(which.size());
    }
    return expected;
  };
  const auto check_views = [&](const std::vector<double>& got, const std::vector<double>& expected) {
    REQUIRE(got.size() == pairs.size());
    for (size_t i = 0; i < got.size(); ++i) CHECK(got[i] == Approx(expected[i]).epsilon(1e-5));
    // This critic is not invariant to the turns: the views change the estimates.
    double differ = 0;
    for (size_t i = 0; i < got.size(); ++i) differ = std::max(differ, std::abs(got[i] - as_is[i]));
    CHECK(differ > 1e-4);  // 5e-4 here; 20 times the tolerance of the equalities above
  };
  for (int views : {2, 4, 8}) {
    CAPTURE(views);
    const std::vector<int> which = views == 2   ? std::vector<int>{0, 2}
                                   : views == 4 ? std::vector<int>{0, 1, 2, 3}
                                                : std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7};
    CHECK(TestViews(views) == which);
    CriticErrorOptions with = options;
    with.test_views = views;
    CriticBackend backend(checkpoint, &renderer, mesh, 100.0, with);
    CHECK(backend.views() == which);
    check_views(backend.Forward(pairs), expected_of(which));
  }
  // The held-out views of the view check: the other turns, then the mirror images; set_views
  // gives a backend any views and its estimates follow.
  CHECK(HeldOutViews(1) == std::vector<int>{1, 2, 3});
  CHECK(HeldOutViews(2) == std::vector<int>{1, 3});
  CHECK(HeldOutViews(4) == std::vector<int>{4, 5, 6, 7});
  CHECK(HeldOutViews(8).empty());
  for (int views : {1, 2, 4}) {
    CAPTURE(views);
    const std::vector<int> held_out = HeldOutViews(views);
    for (const int v : TestViews(views))
      CHECK(std::find(held_out.begin(), held_out.end(), v) == held_out.end());  // disjoint
    plain.set_views(held_out);
    CHECK(plain.test_views() == static_cast<int>(held_out.size()));
    const std::vector<double> got = plain.Forward(pairs);
    plain.set_views({0});
    check_views(got, expected_of(held_out));
  }
  CHECK(plain.Forward(pairs) == as_is);  // back on the one view
  CHECK_THROWS(plain.set_views({}));
  CHECK_THROWS(plain.set_views({8}));
  options.test_views = 3;
  CHECK_THROWS(options.Check());
}

// critic.colour_match: a frame whose colours went through a per-channel gain (and, for "affine",
// a raised black level) is mapped back, inside the proposal's silhouette, to the statistics of the
// rendering, which here is the frame itself before the change (a Lambertian render of the object
// in the frame's camera over a grey backdrop); pixels outside the silhouette get the same mapping.
TEST_CASE("CriticBackend.MatchColoursUndoesAChannelGainInsideTheSilhouette", "[refine]") {
  testing::TempDir dir;
  const std::string checkpoint = WriteTinyCritic(dir);
  Renderer renderer;
  const Mesh mesh = MakeGeodesicSphere(8, 50.0f, Eigen::Vector3f(0.8f, 0.5f, 0.3f));
  const Intrinsics k{572.4, 573.6, 325.3, 242.0};
  const Rigid3d pose(ExpSO3(Eigen::Vector3d(0.1, 0.2, 0.0)), Eigen::Vector3d(15, -10, 600));
  const testing::ObjectFrame frame = testing::RenderOnGrey(renderer, renderer.AddMesh(mesh), pose, k, 640, 480);
  const cv::Mat& silhouette = frame.silhouette;
  const cv::Mat& truth = frame.rgb;
  const cv::Scalar gain(0.6, 1.5, 1.8), black(0, 10, 20);
  const auto mean_in = [&](const cv::Mat& m) { return cv::mean(m, silhouette); };

  for (const std::string mode : {"gain", "affine"}) {
    CAPTURE(mode);
    const cv::Mat tinted = testing::Tint(truth, gain, mode == "affine" ? black : cv::Scalar(0, 0, 0));
    const cv::Mat before = tinted.clone();
    CriticErrorOptions options;
    options.device = DeviceChoice::kCpu;
    options.colour_match = mode;
    CriticBackend backend(checkpoint, &renderer, mesh, 100.0, options);
    const cv::Mat mapped = backend.MatchColours(tinted, k, pose);
    CHECK(cv::norm(tinted, before, cv::NORM_INF) == 0.0);  // the frame itself is not changed
    const cv::Scalar want = mean_in(truth), got = mean_in(mapped), tint = mean_in(tinted);
    for (int c = 0; c < 3; ++c) {
      CAPTURE(c);
      CHECK(std::abs(got[c] - want[c]) < 6.0);    // the patch render is not the frame: a few levels
      CHECK(std::abs(tint[c] - want[c]) > 30.0);  // the tint was large: the test can fail
    }
    // Outside the silhouette the same per-channel map: the grey backdrop comes back near grey.
    const cv::Scalar backdrop = cv::mean(mapped, ~silhouette);
    for (int c = 0; c < 3; ++c) CHECK(std::abs(backdrop[c] - 90.0) < 12.0);
  }
  // "off" hands the frame back; a silhouette outside the frame leaves it as it is.
  CriticErrorOptions off;
  off.device = DeviceChoice::kCpu;
  CriticBackend plain(checkpoint, &renderer, mesh, 100.0, off);
  CHECK(plain.MatchColours(truth, k, pose).data == truth.data);
  off.colour_match = "affine";
  CriticBackend away(checkpoint, &renderer, mesh, 100.0, off);
  const Rigid3d outside(Eigen::Matrix3d::Identity(), Eigen::Vector3d(5000, 0, 600));
  CHECK(away.MatchColours(truth, k, outside).data == truth.data);
  off.colour_match = "histogram";
  CHECK_THROWS(off.Check());
  // "auto" (the default) maps as the critic was trained: its checkpoint's sample.colour_match.
  testing::UntrainedCritic trained;
  trained.config_yaml = "sample: {zoom_scale: 1.2, colour_match: affine}\n";
  const std::string mapped_critic = testing::WriteUntrainedCritic(dir.File("mapped.pt"), trained);
  CHECK(ReadCriticContract(mapped_critic).colour_match == "affine");
  CHECK(ReadCriticContract(checkpoint).colour_match == "off");  // no training config: off
  CriticErrorOptions defaults;
  defaults.device = DeviceChoice::kCpu;
  CHECK(defaults.colour_match == "auto");
  CHECK(CriticBackend(mapped_critic, &renderer, mesh, 100.0, defaults).colour_match() == "affine");
  CHECK(CriticBackend(checkpoint, &renderer, mesh, 100.0, defaults).colour_match() == "off");
  defaults.colour_match = "off";  // an explicit mode wins
  CHECK(CriticBackend(mapped_critic, &renderer, mesh, 100.0, defaults).colour_match() == "off");
  trained.config_yaml = "sample: {colour_match: sepia}\n";
  CHECK_THROWS_AS(ReadCriticContract(testing::WriteUntrainedCritic(dir.File("bad.pt"), trained)), IoError);
}

}  // namespace
}  // namespace ppc

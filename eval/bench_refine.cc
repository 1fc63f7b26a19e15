// The refine section of `ppc_eval bench` (eval/bench_sections.h): the wall time of one refinement
// iteration of `instances` jointly refined objects (one render batch + one forward pass of all their
// stencils) against the critic's forward pass of the same batch alone.
#include <algorithm>
#include <array>
#include <memory>

#include "core/geometry/so3.h"
#include "core/io/bop/dataset.h"
#include "core/model/checkpoint.h"
#include "core/model/critic.h"
#include "core/refine/critic_error.h"
#include "core/util/progress.h"
#include "core/util/rng.h"
#include "eval/bench_sections.h"

namespace ppc {
namespace {

const Intrinsics kBenchCam{572.4, 573.6, 325.3, 242.0};

// The checkpoint to time: --critic, or a random critic of the CPU profile saved to the scratch folder.
std::string CriticCheckpoint(const BenchContext& ctx) {
  if (!ctx.options.critic.empty()) return ctx.options.critic;
  Critic critic(ctx.train.model);
  const std::string path = ctx.scratch + "/bench_critic.pt";
  CheckpointState state;
  state.patch = ctx.train.Patches();
  SaveCheckpoint(path, critic, nullptr, state);
  return path;
}

// The observation: the objects rendered (Phong) in a 640 x 480 frame at ~800 mm.
struct BenchScene {
  cv::Mat rgb;
  std::vector<Rigid3d> proposals;  // 8 degrees and 3 % depth off the truth
};

BenchScene MakeScene(Renderer& renderer, int mesh_id, int instances) {
  Rng rng(7);
  BenchScene scene;
  RenderRequest req;
  req.k = kBenchCam;
  req.width = 640;
  req.height = 480;
  req.shading = Shading::kPhong;
  for (int i = 0; i < instances; ++i) {
    const Rigid3d gt(RandomRotation(rng), Eigen::Vector3d(-150 + 150.0 * (i % 3), -60 + 60.0 * (i / 3), 800));
    req.items.push_back(RenderItem{mesh_id, gt, i + 1});
    scene.proposals.emplace_back(ExpSO3(Eigen::Vector3d(0.1, 0.08, 0.0)) * gt.rotation, gt.translation * 1.03);
  }
  scene.rgb = renderer.Render(req).rgb;
  return scene;
}

}  // namespace

nlohmann::json BenchRefine(BenchContext& ctx) {
  const BenchCommandOptions& o = ctx.options;
  RendererOptions render_options = ctx.eval.renderer;
  render_options.max_width = std::max(render_options.max_width, 640);
  render_options.max_height = std::max(render_options.max_height, 480);
  Renderer renderer(render_options);
  const BopDataset dataset(o.dataset);
  const Mesh mesh = LoadMesh(o.mesh.empty() ? dataset.ModelPath(o.obj_id) : o.mesh);
  const double diameter = o.mesh.empty() ? dataset.object_info(o.obj_id).diameter_mm : mesh.ComputeDiameter();
  CriticBackend backend(CriticCheckpoint(ctx), &renderer, mesh, diameter, ctx.eval.critic);
  const int mesh_id = renderer.AddMesh(mesh);
  RefineOptions ro = ctx.eval.refine;
  ro.iterations = o.iterations;
  const int per_instance = EvaluationsPerIteration(ro.gradient);

  // One measurement: `instances` objects refined jointly (as ppc_eval refine does with the objects of
  // --batch-frames frames). Returns {iteration s, forward s, patch s, forward-in-iteration s}.
  auto measure = [&](int instances) {
    const BenchScene scene = MakeScene(renderer, mesh_id, instances);
    std::vector<std::unique_ptr<CriticErrorFunction>> fns;
    std::vector<RefineProblem> problems;
    for (int i = 0; i < instances; ++i) {
      fns.push_back(std::make_unique<CriticErrorFunction>(&backend, scene.rgb, kBenchCam));
      problems.push_back(RefineProblem{scene.proposals[static_cast<size_t>(i)], kBenchCam, scene.rgb.cols,
                                       scene.rgb.rows, ObjectModel{diameter, {}}, fns.back().get()});
    }
    // One iteration's batch: the stencil of every instance (1 + 6 or 1 + 12 evaluations each).
    std::vector<Rigid3d> batch;
    for (const Rigid3d& p : scene.proposals) batch.insert(batch.end(), per_instance, p);
    const std::vector<PatchPair> pairs = backend.Patches(scene.rgb, kBenchCam, batch);
    backend.Forward(pairs);  // warm-up (allocations, kernel choice) before anything is timed
    // Rounds of (a refinement of o.iterations iterations, then as many forward passes alone),
    // interleaved so that load from other processes hits both alike; medians over the rounds.
    const double evaluations = o.iterations + 1.0 / per_instance;  // + the initial pose (1 of its batch)
    std::vector<double> iteration, forward, patch, in_forward;
    for (int r = 0; r < o.repeats; ++r) {
      const CriticTiming before = backend.timing();
      const std::vector<RefineResult> results = Refiner(ro).RefineMany(problems);
      iteration.push_back(results.front().stats.time_s / evaluations);
      patch.push_back((backend.timing().patch_s - before.patch_s) / evaluations);
      in_forward.push_back((backend.timing().forward_s - before.forward_s) / evaluations);
      const double t0 = NowSeconds();
      for (int i = 0; i < o.iterations; ++i) backend.Forward(pairs);
      forward.push_back((NowSeconds() - t0) / o.iterations);
    }
    return std::array<double, 4>{Median(iteration), Median(forward), Median(patch), Median(in_forward)};
  };

  nlohmann::json j;
  j["refine_device"] = backend.device();
  j["refine_gl_renderer"] = renderer.gl_renderer();
  j["refine_critic_input_size"] = backend.input_size();
  j["refine_iterations"] = o.iterations;
  const std::array<double, 4> m = measure(o.instances);
  j["refine_batch_size"] = o.instances * per_instance;
  j["refine_instances"] = o.instances;
  j["refine_iteration_ms"] = 1000.0 * m[0];
  j["critic_forward_batch_ms"] = 1000.0 * m[1];
  j["refine_overhead_ratio"] = m[0] / m[1];
  // With patches pipelined, patch time overlaps the forward passes: the two need not add up.
  j["refine_patch_ms_per_iteration"] = 1000.0 * m[2];
  j["refine_forward_ms_per_iteration"] = 1000.0 * m[3];
  if (o.instances > 1) {
    // One object alone (below the pipelining threshold: patches, then the forward pass).
    const std::array<double, 4> s = measure(1);
    j["refine_single_iteration_ms"] = 1000.0 * s[0];
    j["refine_single_forward_ms"] = 1000.0 * s[1];
    j["refine_single_overhead_ratio"] = s[0] / s[1];
  }
  return j;
}

}  // namespace ppc

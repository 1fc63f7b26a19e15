#include "eval/bench_command.h"

#include <torch/torch.h>

#include <functional>
#include <nlohmann/json.hpp>

#include "core/geometry/so3.h"
#include "core/model/checkpoint.h"
#include "core/refine/critic_error.h"
#include "core/render/primitive_meshes.h"
#include "core/util/check.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "core/util/logging.h"
#include "core/util/progress.h"
#include "eval/eval_config.h"

namespace ppc {
namespace {

const Intrinsics kBenchCam{572.4, 573.6, 325.3, 242.0};

// A critic checkpoint to time: the given one, or a random critic saved to `scratch`.
std::string CriticCheckpoint(const BenchCommandOptions& o, const std::string& scratch) {
  if (!o.critic.empty()) return o.critic;
  CriticOptions co;
  co.backbone = o.backbone;
  co.input_size = o.input_size;
  co.width = o.width;
  co.fc_hidden = o.fc_hidden;
  Critic critic(co);
  const std::string path = scratch + "/bench_critic.pt";
  SaveCheckpoint(path, critic, nullptr, CheckpointState{});
  return path;
}

nlohmann::json BenchRefine(const BenchCommandOptions& o, const EvalConfig& config, const std::string& scratch) {
  RendererOptions render_options = config.renderer;  // the observation is a 640 x 480 frame
  render_options.max_width = std::max(render_options.max_width, 640);
  render_options.max_height = std::max(render_options.max_height, 480);
  Renderer renderer(render_options);
  Mesh mesh = o.mesh.empty() ? MakeGeodesicSphere(16, 50.0, Eigen::Vector3f(-1, -1, -1)) : LoadMesh(o.mesh);
  const double diameter = mesh.ComputeDiameter();
  CriticBackend backend(CriticCheckpoint(o, scratch), &renderer, mesh, diameter, config.critic);
  // The observation: the object rendered (Phong) in a 640 x 480 frame; proposals 8 deg off.
  Rng rng(7);
  std::vector<Rigid3d> gts, proposals;
  RenderRequest req;
  req.k = kBenchCam;
  req.width = 640;
  req.height = 480;
  req.shading = Shading::kPhong;
  const int mesh_id = renderer.AddMesh(mesh);
  for (int i = 0; i < o.instances; ++i) {
    gts.emplace_back(RandomRotation(rng), Eigen::Vector3d(-150 + 300.0 * (i % 3) / 2, -60 + 60.0 * (i / 3), 800));
    req.items.push_back(RenderItem{mesh_id, gts.back(), i + 1});
    proposals.emplace_back(ExpSO3(Eigen::Vector3d(0.1, 0.08, 0.0)) * gts.back().rotation, gts.back().translation * 1.03);
  }
  const cv::Mat rgb = renderer.Render(req).rgb;
  RefineOptions ro = config.refine;
  ro.iterations = o.iterations;
  std::vector<std::unique_ptr<CriticErrorFunction>> fns;
  std::vector<RefineProblem> problems;
  for (int i = 0; i < o.instances; ++i) {
    fns.push_back(std::make_unique<CriticErrorFunction>(&backend, rgb, kBenchCam));
    problems.push_back(RefineProblem{proposals[i], kBenchCam, rgb.cols, rgb.rows, ObjectModel{diameter, {}}, fns.back().get()});
  }
  const std::vector<RefineResult> results = Refiner(ro).RefineMany(problems);
  const double iteration_s = results.front().stats.time_s / (o.iterations + 1.0 / 7.0);
  // The critic's forward pass on one iteration's batch, alone.
  const int per_instance = ro.gradient == "central" ? 13 : 7;
  std::vector<Rigid3d> batch;
  for (int i = 0; i < o.instances; ++i) batch.insert(batch.end(), per_instance, proposals[i]);
  const std::vector<PatchPair> pairs = backend.Patches(rgb, kBenchCam, batch);
  double forward_s = 0.0;
  for (int r = 0; r < o.repeats; ++r) {
    const double t0 = NowSeconds();
    backend.Forward(pairs);
    forward_s += (NowSeconds() - t0) / o.repeats;
  }
  nlohmann::json j;
  j["device"] = backend.device();
  j["gl_renderer"] = renderer.gl_renderer();
  j["critic_input_size"] = backend.input_size();
  j["batch_size"] = static_cast<int>(batch.size());
  j["instances"] = o.instances;
  j["iterations"] = o.iterations;
  j["iteration_s"] = iteration_s;
  j["critic_forward_s"] = forward_s;
  j["ratio_iteration_to_forward"] = iteration_s / forward_s;
  j["share_outside_forward"] = 1.0 - forward_s / iteration_s;
  j["patch_s_per_iteration"] = backend.timing().patch_s / (o.iterations + 1);
  return j;
}

using BenchSection = std::function<nlohmann::json(const BenchCommandOptions&, const EvalConfig&, const std::string&)>;

// The registered sections: name -> function returning its JSON figures.
const std::map<std::string, BenchSection>& BenchSections() {
  static const std::map<std::string, BenchSection> sections = {{"refine", BenchRefine}};
  return sections;
}

}  // namespace

void BenchCommandOptions::Check() const {
  PPC_CHECK_MSG(!json.empty(), "--json is required");
  PPC_CHECK_GE(instances, 1);
  PPC_CHECK_GE(iterations, 1);
  PPC_CHECK_GE(repeats, 1);
  for (const std::string& s : sections) {
    PPC_CHECK_MSG(BenchSections().count(s), "unknown bench section '" << s << "'");
  }
}

int RunBench(const BenchCommandOptions& options) {
  options.Check();
  const EvalConfig config = LoadEvalConfig(options.config, options.overrides);
  const std::string scratch = options.json + ".scratch";
  EnsureDirectory(scratch);
  nlohmann::json out;
  out["torch_threads"] = torch::get_num_threads();
  for (const std::string& s : options.sections) {
    out[s] = BenchSections().at(s)(options, config, scratch);
    PPC_LOG_INFO("bench {}: {}", s, out[s].dump());
  }
  std::filesystem::remove_all(scratch);
  WriteFileAtomic(options.json, out.dump(2) + "\n");
  return 0;
}

void SetupBench(CLI::App& app) {
  auto opt = std::make_shared<BenchCommandOptions>();
  CLI::App* sub = app.add_subcommand("bench", "timing: refinement iteration vs critic forward pass, ...");
  sub->add_option("--config", opt->config, "YAML config (configs/eval/*.yaml)");
  sub->add_option("--set", opt->overrides, "config override key.path=value (repeatable)");
  sub->add_option("--critic", opt->critic, "critic checkpoint (default: a random critic)");
  sub->add_option("--backbone", opt->backbone, "random critic: flownets or resnet18");
  sub->add_option("--input-size", opt->input_size, "random critic: patch side S");
  sub->add_option("--width", opt->width, "random critic: channel multiplier");
  sub->add_option("--fc-hidden", opt->fc_hidden, "random critic: hidden FC neurons");
  sub->add_option("--mesh", opt->mesh, "object mesh (default: a sphere)");
  sub->add_option("--instances", opt->instances, "objects refined jointly");
  sub->add_option("--iterations", opt->iterations, "refinement iterations timed");
  sub->add_option("--repeats", opt->repeats, "forward-pass repeats");
  sub->add_option("--sections", opt->sections, "sections to run")->delimiter(',');
  sub->add_option("--json", opt->json, "output JSON")->required();
  sub->callback([opt]() { RunBench(*opt); });
}

}  // namespace ppc

#include "eval/bench_command.h"

#include <fmt/format.h>
#include <unistd.h>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>

#include "core/cli/cli_app.h"
#include "core/util/check.h"
#include "core/util/config.h"
#include "core/util/fs.h"
#include "core/util/logging.h"
#include "core/util/progress.h"
#include "eval/bench_sections.h"

namespace ppc {
namespace {

using BenchSection = std::function<nlohmann::json(BenchContext&)>;

// The registered sections in their default order: name -> function returning its figures.
const std::vector<std::pair<std::string, BenchSection>>& BenchSections() {
  static const std::vector<std::pair<std::string, BenchSection>> sections = {
      {"render", BenchRender}, {"critic", BenchCritic},   {"refine", BenchRefine},
      {"train", BenchTrain},   {"datagen", BenchDatagen}, {"score", BenchScore}};
  return sections;
}

const BenchSection* FindSection(const std::string& name) {
  for (const auto& [n, f] : BenchSections())
    if (n == name) return &f;
  return nullptr;
}

// Removes the scratch folder however the run ends.
struct ScratchGuard {
  std::string path;
  ~ScratchGuard() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

std::string FormatValue(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  return fmt::format("{:.4g}", v.get<double>());
}

// The one-line summary: the headline figure of every section that ran.
std::string SummaryLine(const nlohmann::json& j, const std::string& json_path) {
  std::string line = "ppc_eval bench:";
  const std::vector<std::pair<std::string, std::string>> headline = {
      {"render_per_s_5k", "renders/s 5K"},
      {"render_per_s_50k", "renders/s 50K"},
      {"critic_forward_ms_cpu_profile", "critic ms CPU"},
      {"critic_forward_ms_paper_profile", "critic ms paper"},
      {"refine_overhead_ratio", "refine overhead"},
      {"train_samples_per_s", "train samples/s"},
      {"train_data_wait_share", "train data wait"},
      {"datagen_frames_per_s", "datagen frames/s"}};
  for (const auto& [key, label] : headline)
    if (j.contains(key)) line += fmt::format(" {} {};", label, FormatValue(j[key]));
  return line + " -> " + json_path;
}

void ApplyQuick(BenchCommandOptions* o) {
  o->repeats = std::min(o->repeats, 2);
  o->render_batch = std::min(o->render_batch, 4);
  o->critic_batch = std::min(o->critic_batch, 2);
  o->train_batches = std::min(o->train_batches, 3);
  o->iterations = std::min(o->iterations, 3);
}

}  // namespace

void BenchCommandOptions::Check() const {
  PPC_CHECK_MSG(!json.empty(), "--json is required");
  PPC_CHECK_GE(instances, 1);
  PPC_CHECK_GE(iterations, 1);
  PPC_CHECK_GE(repeats, 1);
  PPC_CHECK_GE(render_batch, 1);
  PPC_CHECK_GE(critic_batch, 1);
  PPC_CHECK_GE(train_batches, 1);
  PPC_CHECK_MSG(datagen_frames >= 10, "--datagen-frames must be >= 10 (the train section holds out a tail)");
  PPC_CHECK_MSG(!sections.empty(), "--sections is empty");
  for (const std::string& s : sections)
    PPC_CHECK_MSG(FindSection(s), "unknown bench section '" << s << "' (render, critic, refine, train, datagen)");
}

int RunBench(BenchCommandOptions options) {
  if (options.quick) ApplyQuick(&options);
  options.Check();
  BenchContext ctx;
  ctx.options = options;
  ctx.eval = LoadOptions<EvalConfig>(options.config, options.overrides);
  if (!options.train_config.empty()) ctx.train = LoadOptions<TrainOptions>(options.train_config);
  ctx.scratch =
      IsStdout(options.json)
          ? (std::filesystem::temp_directory_path() / ("ppc_bench.scratch." + std::to_string(::getpid()))).string()
          : options.json + ".scratch";
  ScratchGuard guard{ctx.scratch};
  std::filesystem::remove_all(ctx.scratch);
  EnsureDirectory(ctx.scratch);
  nlohmann::json out;
  for (const std::string& s : options.sections) {
    const double t0 = NowSeconds();
    const nlohmann::json figures = (*FindSection(s))(ctx);
    PPC_LOG_INFO("bench {} ({:.1f} s): {}", s, NowSeconds() - t0, figures.dump());
    for (const auto& [key, value] : figures.items()) out[key] = value;
  }
  std::ostream& summary = SummaryStream({options.json});
  for (const auto& [key, value] : out.items()) summary << fmt::format("  {:<40} {}\n", key, FormatValue(value));
  WriteOutput(options.json, out.dump(2) + "\n");
  summary << SummaryLine(out, options.json) << std::endl;
  return 0;
}

void SetupBench(CLI::App& app) {
  auto opt = std::make_shared<BenchCommandOptions>();
  CLI::App* sub =
      app.add_subcommand("bench", "timing side by side: renders/s, critic forward, refine overhead, training, datagen");
  sub->add_option("--sections", opt->sections, "comma-separated subset of render,critic,refine,train,datagen,score")
      ->delimiter(',');
  sub->add_flag("--quick", opt->quick, "2 repeats, small batches, 3 iterations (a short run)");
  sub->add_option("--json", opt->json, "output JSON of the figures (- : standard output)")->required();
  sub->add_option("--config", opt->config, "eval YAML for refine (configs/eval/*.yaml; default: built-in)");
  sub->add_option("--set", opt->overrides, "eval config override key.path=value (repeatable)");
  sub->add_option("--train-config", opt->train_config, "train YAML: the CPU profile and the train section")
      ->capture_default_str();
  sub->add_option("--datagen-config", opt->datagen_config, "datagen YAML")->capture_default_str();
  sub->add_option("--dataset", opt->dataset, "BOP root with models/ and models_info.json")->capture_default_str();
  sub->add_option("--obj", opt->obj_id, "object id for datagen, train and refine")
      ->capture_default_str()
      ->check(IntInRange(1, 999999));
  sub->add_option("--critic", opt->critic, "refine: critic checkpoint (default: a random CPU-profile critic)");
  sub->add_option("--mesh", opt->mesh, "refine: object mesh (default: the dataset's model of --obj)");
  sub->add_option("--instances", opt->instances, "refine: objects refined jointly")
      ->capture_default_str()
      ->check(IntInRange(1, 1024));
  sub->add_option("--iterations", opt->iterations, "refine: iterations timed")
      ->capture_default_str()
      ->check(IntInRange(1, 10000));
  sub->add_option("--repeats", opt->repeats, "timed repeats per measurement (median)")
      ->capture_default_str()
      ->check(IntInRange(1, 1000));
  sub->add_option("--render-batch", opt->render_batch, "render: requests per batch")
      ->capture_default_str()
      ->check(IntInRange(1, 4096));
  sub->add_option("--critic-batch", opt->critic_batch, "critic: the small batch size")
      ->capture_default_str()
      ->check(IntInRange(1, 4096));
  sub->add_option("--train-batches", opt->train_batches, "train: timed batches")
      ->capture_default_str()
      ->check(IntInRange(1, 10000));
  sub->add_option("--datagen-frames", opt->datagen_frames, "datagen: frames (>= 10)")
      ->capture_default_str()
      ->check(IntInRange(10, 100000));
  sub->callback([opt]() {
    CheckCommandLine(*opt);
    RunBench(*opt);
  });
}

}  // namespace ppc

#include "eval/score_command.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/cli/cli_app.h"
#include "core/io/bop/results_csv.h"
#include "core/io/bop/targets.h"
#include "core/metrics/instances_csv.h"
#include "core/metrics/tables.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "core/util/logging.h"
#include "eval/refine_shards.h"
#include "eval/score_depth.h"

namespace ppc {

void ScoreOptions::Check() const {
  if (dataset.empty()) throw ConfigError("ppc_eval score: --dataset is required");
  if (split.empty()) throw ConfigError("ppc_eval score: --split is required (e.g. test)");
  if (results.empty()) throw ConfigError("ppc_eval score: at least one --results FILE is required");
  if (!instances.empty() && results.size() > 1) {
    throw ConfigError(
        "ppc_eval score: --instances takes one --results file; with several use --out DIR "
        "(instances_<column>.csv each)");
  }
  if (json == "-" && instances == "-") {
    throw ConfigError("ppc_eval score: --json - and --instances - both want standard output; give one a file name");
  }
  if (im_width < 0) throw ConfigError("ppc_eval score: --im-width must be positive");
  BopOptions b = bop_metrics;
  b.image_width = 640;  // checked where it is known
  try {
    b.Check();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("ppc_eval score: --mssd-th/--mspd-th/--vsd-tau/--vsd-th need positive values and "
                                  "--vsd-delta > 0: ") +
                      e.what());
  }
  metrics.Check();
}

void SetupScore(CLI::App& app) {
  auto opt = std::make_shared<ScoreOptions>();
  CLI::App* sub = app.add_subcommand("score",
                                     "score BOP results CSVs: ADD(-S), reproj(-s), 5cm/5deg(-s) recalls and "
                                     "the BOP 19 AR_VSD, AR_MSSD, AR_MSPD, AR");
  sub->add_option("--dataset", opt->dataset, "BOP dataset root")->required();
  sub->add_option("--split", opt->split, "split folder (test, train, ...)")->required();
  sub->add_option("--results", opt->results,
                  "BOP results CSV, or a folder of `refine --num-shards` shards scored as one CSV (repeatable: "
                  "one column each)")
      ->required();
  sub->add_option("--targets", opt->targets, "test_targets_bop19.json-style targets (default: every GT instance)");
  sub->add_option("--obj", opt->objects, "scored obj_ids, comma-separated (default: all)")
      ->delimiter(',')
      ->check(IntInRange(1, 999999));
  CLI::Option* objects =
      sub->add_option("--objects", opt->objects, "deprecated alias of --obj")->delimiter(',')->group("");
  CLI::Option* sym = sub->add_option("--symmetric", opt->symmetric,
                                     "obj_ids scored with ADD-S (default: those models_info declares symmetric)")
                         ->delimiter(',')
                         ->expected(0, 1000);
  sub->add_option("--json", opt->json, "write the recalls as JSON here (- : standard output)");
  AddEnumOption(sub, "--table", &opt->table, "printed table format");
  sub->add_option("--out", opt->out, "write scores.{json,md,tex,csv} and instances_<column>.csv into this folder");
  sub->add_option("--instances", opt->instances,
                  "write the per-instance CSV (errors, pass flags) here (- : standard output)");
  AddEnumOption(sub, "--bop", &opt->bop, "BOP 19 metrics: auto when scene_gt_info and the image width are there");
  sub->add_flag("--no-vsd", opt->no_vsd, "skip VSD (no depth reading or rendering)");
  BopOptions& b = opt->bop_metrics;
  sub->add_option("--mssd-th", b.mssd_th, "MSSD thresholds, x diameter")->delimiter(',')->capture_default_str();
  sub->add_option("--mspd-th", b.mspd_th, "MSPD thresholds, px at 640 px width")->delimiter(',')->capture_default_str();
  sub->add_option("--vsd-tau", b.vsd_tau, "VSD misalignment tolerances tau, x diameter")
      ->delimiter(',')
      ->capture_default_str();
  sub->add_option("--vsd-th", b.vsd_th, "VSD correctness thresholds")->delimiter(',')->capture_default_str();
  sub->add_option("--vsd-delta", b.vsd_delta_mm, "VSD visibility tolerance delta, mm")->capture_default_str();
  sub->add_option("--visib-gt-min", b.visib_gt_min, "BOP metrics count instances with visib_fract >= this")
      ->capture_default_str();
  sub->add_option("--im-width", opt->im_width, "image width (px) for MSPD (0: <dataset>/camera.json width)")
      ->capture_default_str()
      ->check(IntInRange(0, 32768));
  sub->add_option("--vsd-dump", opt->vsd_dump, "write the depth images VSD used (for tools/check_bop_metrics.py)")
      ->group("");
  sub->callback([opt, sym, objects]() {
    opt->symmetric_given = sym->count() > 0;
    if (objects->count() > 0) PPC_LOG_WARN("ppc_eval score: --objects is deprecated; use --obj");
    CheckCommandLine(*opt);
    RunScore(*opt);
  });
}

namespace {

void Warn(const std::string& message) { PPC_LOG_WARN("{}", message); }

// Column names: the file stems, or the paths when two stems collide.
std::vector<std::string> ColumnNames(const std::vector<std::string>& paths) {
  std::vector<std::string> names;
  for (const std::string& p : paths) {
    const std::filesystem::path path = std::filesystem::path(p).lexically_normal();
    // "runs/shards/" names its column "shards".
    names.push_back(path.has_filename() ? path.stem().string() : path.parent_path().filename().string());
  }
  for (size_t i = 0; i < names.size(); ++i) {
    for (size_t j = 0; j < names.size(); ++j) {
      if (i != j && names[i] == names[j]) return paths;
    }
  }
  return names;
}

std::string BopSummary(const RecallTable& t) {
  if (!t.bop_scored) return "";
  auto cell = [](const std::optional<double>& v) { return v ? fmt::format("{:.1f}", *v) : std::string("-"); };
  return fmt::format(", AR {} (VSD {}, MSSD {}, MSPD {}; pooled as BOP reports it {})",
                     cell(t.MeanBopRecall(BopMetric::kAr)), cell(t.MeanBopRecall(BopMetric::kVsd)),
                     cell(t.MeanBopRecall(BopMetric::kMssd)), cell(t.MeanBopRecall(BopMetric::kMspd)),
                     cell(t.PooledBopRecall(BopMetric::kAr)));
}

std::string Summary(const std::vector<RecallTable>& tables, const std::vector<std::string>& names) {
  std::string line = fmt::format("ppc_eval score: {} object(s), {} instance(s);", tables[0].objects.size(),
                                 tables[0].TotalInstances());
  for (size_t i = 0; i < tables.size(); ++i) {
    line += fmt::format(" {}: ADD(-S) {:.1f}, reproj {:.1f}, 5cm/5deg {:.1f}{} ({} estimates used, {} ignored);",
                        names[i], tables[i].MeanRecall(Metric::kAddS), tables[i].MeanRecall(Metric::kReproj),
                        tables[i].MeanRecall(Metric::kCm5Deg5), BopSummary(tables[i]), tables[i].used_estimates,
                        tables[i].ignored_estimates);
  }
  line.pop_back();
  // What refinement broke: instances the first file passes and a later one fails.
  for (size_t i = 1; i < tables.size(); ++i) {
    line += fmt::format("\n{} vs {}: passing before, failing after:", names[i], names[0]);
    for (Metric m : {Metric::kAddS, Metric::kReprojS, Metric::kCm5Deg5S}) {
      const Regressions r = CountRegressions(tables[0], tables[i], m);
      line +=
          fmt::format(" {} {} of {} ({:.1f} %);", MetricTitle(m), r.failed_after, r.passed_before, 100.0 * r.Share());
    }
    line.pop_back();
  }
  return line;
}

// For several files: "regressions_vs_<first>" in each later file's entry, per metric key.
void AddRegressions(const std::vector<RecallTable>& tables, const std::vector<std::string>& names, nlohmann::json* j) {
  for (size_t i = 1; i < tables.size(); ++i) {
    nlohmann::json r = nlohmann::json::object();
    for (Metric m : kAllMetrics) {
      const Regressions c = CountRegressions(tables[0], tables[i], m);
      nlohmann::json lost = nlohmann::json::array();
      for (const auto& [scene, im, obj, index] : c.lost)
        lost.push_back({{"scene_id", scene}, {"im_id", im}, {"obj_id", obj}, {"gt_index", index}});
      r[MetricKey(m)] = {{"passed_before", c.passed_before}, {"failed_after", c.failed_after}, {"lost", lost}};
    }
    (*j)[names[i]]["regressions_vs_" + names[0]] = r;
  }
}

// <root>/camera.json "width" (BOP's dataset-level camera file); 0 when the file or field is absent.
int DatasetImageWidth(const std::string& root) {
  const std::string path = root + "/camera.json";
  if (!std::filesystem::exists(path)) return 0;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(ReadFile(path));
  } catch (const nlohmann::json::exception& e) {
    throw IoError(path + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.contains("width")) return 0;
  if (!j["width"].is_number_integer() || j["width"].get<int>() <= 0) {
    throw IoError(path + ": field 'width': expected a positive integer (image width in px)");
  }
  return j["width"].get<int>();
}

// Whether the BOP metrics can be scored; a warning (auto) or an IoError (on) when not.
std::optional<BopOptions> ResolveBop(const ScoreOptions& o, const BopDataset& dataset, const ScoringSet& set) {
  if (o.bop == BopMetricsMode::kOff) return std::nullopt;
  std::string why;
  if (!set.scenes_without_gt_info.empty()) {
    const int scene_id = *set.scenes_without_gt_info.begin();
    const std::string path = dataset.SceneDir(o.split, scene_id) + "/scene_gt_info.json";
    why = path + (std::filesystem::exists(path) ? " lacks a scored image" : " is missing") +
          " (the BOP metrics count instances with visib_fract >= " + fmt::format("{:g}", o.bop_metrics.visib_gt_min) +
          ")";
  }
  BopOptions b = o.bop_metrics;
  b.image_width = o.im_width > 0 ? o.im_width : DatasetImageWidth(dataset.root());
  if (why.empty() && b.image_width == 0) {
    why = "the image width for MSPD is unknown: no 'width' in " + dataset.root() + "/camera.json; pass --im-width";
  }
  if (why.empty()) return b;
  if (o.bop == BopMetricsMode::kOn) throw IoError("ppc_eval score --bop on: " + why);
  Warn("BOP 19 metrics (ar_vsd, ar_mssd, ar_mspd, ar) not scored, reported null: " + why + "; --bop off silences this");
  return std::nullopt;
}

// The VSD depth source, or null (with a warning when depth/ is missing).
std::unique_ptr<RenderedDepthSource> ResolveVsd(const ScoreOptions& o,
                                                const BopDataset& dataset,
                                                const ScoringSet& set) {
  if (o.no_vsd) return nullptr;
  std::set<int> scenes;
  for (const auto& [key, group] : set.groups) scenes.insert(std::get<0>(key));
  std::string missing;
  if (!SplitHasDepth(dataset, o.split, scenes, &missing)) {
    Warn("VSD unavailable (ar_vsd and ar null): no depth folder " + missing + "; --no-vsd silences this");
    return nullptr;
  }
  return std::make_unique<RenderedDepthSource>(dataset, o.split, o.vsd_dump);
}

// Writes every output (each atomically); called once everything is computed.
void WriteOutputs(const ScoreOptions& options,
                  const std::vector<RecallTable>& tables,
                  const std::vector<std::string>& names,
                  const std::string& json) {
  const std::vector<double>& taus = options.bop_metrics.vsd_tau;
  std::vector<std::string> instances;
  for (const RecallTable& t : tables) instances.push_back(InstancesCsv(t, taus));
  if (!options.json.empty()) WriteOutput(options.json, json);
  if (!options.instances.empty()) WriteOutput(options.instances, instances[0]);
  if (options.out.empty()) return;
  EnsureDirectory(options.out);
  WriteFileAtomic(options.out + "/scores.json", json);
  for (TableFormat f : {TableFormat::kMarkdown, TableFormat::kLatex, TableFormat::kCsv}) {
    WriteFileAtomic(options.out + "/scores." + TableExtension(f), FormatTables(tables, names, f));
  }
  for (size_t i = 0; i < tables.size(); ++i) {
    std::string name = names[i];
    std::replace(name.begin(), name.end(), '/', '_');
    WriteFileAtomic(options.out + "/instances_" + name + ".csv", instances[i]);
  }
}

void WarnNoValidInstances(const RecallTable& table, const std::string& source) {
  if (!table.bop_scored) return;
  for (const auto& [obj_id, counts] : table.bop) {
    if (counts.targets == 0) {
      Warn(source + ": object " + std::to_string(obj_id) +
           " has no instance with visib_fract >= the minimum; its BOP "
           "metrics are null and the mean leaves it out");
    }
  }
}

}  // namespace

int RunScore(const ScoreOptions& options) {
  options.Check();
  const TableFormat format = options.table;
  const BopDataset dataset(options.dataset);
  std::vector<Target> targets;
  if (!options.targets.empty()) targets = ReadTargets(options.targets);
  std::vector<std::vector<PoseEstimate>> estimates;
  for (const std::string& path : options.results) {
    // A folder: the shards of one sharded refine run in it, checked and merged as one column.
    estimates.push_back(std::filesystem::is_directory(path) ? ReadShardedResults(CheckShardSet({path}))
                                                            : ReadResultsCsv(path));
  }

  const ScoringSet set =
      BuildScoringSet(dataset, options.split, options.targets.empty() ? nullptr : &targets, options.objects);
  std::optional<std::set<int>> symmetric;
  if (options.symmetric_given) symmetric = std::set<int>(options.symmetric.begin(), options.symmetric.end());
  const std::map<int, MetricObject> objects = LoadMetricObjects(dataset, set.obj_ids, symmetric, options.metrics);
  const std::optional<BopOptions> bop = ResolveBop(options, dataset, set);
  std::unique_ptr<RenderedDepthSource> depth = bop ? ResolveVsd(options, dataset, set) : nullptr;
  std::vector<RecallTable> tables;
  for (size_t i = 0; i < estimates.size(); ++i) {
    tables.push_back(ScoreEstimates(set, objects, dataset.models_info(), estimates[i], options.metrics,
                                    options.results[i], bop ? &*bop : nullptr, depth.get()));
    if (tables.back().ignored_estimates > 0) {
      Warn(fmt::format("{}: {} estimate(s) outside the scored frames/objects were ignored", options.results[i],
                       tables.back().ignored_estimates));
    }
    WarnNoValidInstances(tables.back(), options.results[i]);
  }
  if (depth) depth->FinishDump();
  const std::vector<std::string> names = ColumnNames(options.results);
  nlohmann::json scores = ScoresJson(tables, names);
  if (tables.size() > 1) AddRegressions(tables, names, &scores);
  // All output is computed; now write (each file atomically).
  std::ostream& summary = SummaryStream({options.json, options.instances});
  WriteOutputs(options, tables, names, scores.dump(2) + "\n");
  summary << FormatTables(tables, names, format) << Summary(tables, names) << std::endl;
  return 0;
}

}  // namespace ppc

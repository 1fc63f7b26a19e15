#include "eval/score_command.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "core/io/bop/results_csv.h"
#include "core/io/bop/targets.h"
#include "core/metrics/tables.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "core/util/logging.h"

namespace ppc {

void ScoreOptions::Check() const {
  if (dataset.empty()) throw ConfigError("ppc_eval score: --dataset is required");
  if (split.empty()) throw ConfigError("ppc_eval score: --split is required (e.g. test)");
  if (results.empty()) throw ConfigError("ppc_eval score: at least one --results FILE is required");
  ParseTableFormat(table);
  metrics.Check();
}

void SetupScore(CLI::App& app) {
  auto opt = std::make_shared<ScoreOptions>();
  CLI::App* sub = app.add_subcommand("score", "score BOP results CSVs: ADD(-S), reproj(-s), 5cm/5deg(-s) recalls");
  sub->add_option("--dataset", opt->dataset, "BOP dataset root")->required();
  sub->add_option("--split", opt->split, "split folder (test, train, ...)")->required();
  sub->add_option("--results", opt->results, "BOP results CSV (repeatable: one column each)")->required();
  sub->add_option("--targets", opt->targets, "test_targets_bop19.json-style targets (default: every GT instance)");
  sub->add_option("--objects", opt->objects, "scored obj_ids, comma-separated (default: all)")->delimiter(',');
  CLI::Option* sym = sub->add_option("--symmetric", opt->symmetric,
                                     "obj_ids scored with ADD-S (default: those models_info declares symmetric)")
                         ->delimiter(',')
                         ->expected(0, 1000);
  sub->add_option("--json", opt->json, "write the recalls as JSON here");
  sub->add_option("--table", opt->table, "printed table format: md, latex or csv");
  sub->add_option("--out", opt->out, "write scores.{json,md,tex,csv} into this folder");
  sub->callback([opt, sym]() {
    opt->symmetric_given = sym->count() > 0;
    RunScore(*opt);
  });
}

namespace {

// Column names: the file stems, or the paths when two stems collide.
std::vector<std::string> ColumnNames(const std::vector<std::string>& paths) {
  std::vector<std::string> names;
  for (const std::string& p : paths) names.push_back(std::filesystem::path(p).stem().string());
  for (size_t i = 0; i < names.size(); ++i) {
    for (size_t j = 0; j < names.size(); ++j) {
      if (i != j && names[i] == names[j]) return paths;
    }
  }
  return names;
}

std::string Summary(const std::vector<RecallTable>& tables, const std::vector<std::string>& names) {
  std::string line = fmt::format("ppc_eval score: {} object(s), {} instance(s);", tables[0].objects.size(),
                                 tables[0].TotalInstances());
  for (size_t i = 0; i < tables.size(); ++i) {
    line += fmt::format(" {}: ADD(-S) {:.1f}, reproj {:.1f}, 5cm/5deg {:.1f} ({} estimates used, {} ignored);",
                        names[i], tables[i].MeanRecall(Metric::kAddS), tables[i].MeanRecall(Metric::kReproj),
                        tables[i].MeanRecall(Metric::kCm5Deg5), tables[i].used_estimates,
                        tables[i].ignored_estimates);
  }
  line.pop_back();
  // What refinement broke: instances the first file passes and a later one fails.
  for (size_t i = 1; i < tables.size(); ++i) {
    line += fmt::format("\n{} vs {}: passing before, failing after:", names[i], names[0]);
    for (Metric m : {Metric::kAddS, Metric::kReprojS, Metric::kCm5Deg5S}) {
      const Regressions r = CountRegressions(tables[0], tables[i], m);
      line += fmt::format(" {} {} of {} ({:.1f} %);", MetricTitle(m), r.failed_after, r.passed_before, 100.0 * r.Share());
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

}  // namespace

int RunScore(const ScoreOptions& options) {
  options.Check();
  const TableFormat format = ParseTableFormat(options.table);
  const BopDataset dataset(options.dataset);
  std::vector<Target> targets;
  if (!options.targets.empty()) targets = ReadTargets(options.targets);
  std::vector<std::vector<PoseEstimate>> estimates;
  for (const std::string& path : options.results) estimates.push_back(ReadResultsCsv(path));

  const ScoringSet set =
      BuildScoringSet(dataset, options.split, options.targets.empty() ? nullptr : &targets, options.objects);
  std::optional<std::set<int>> symmetric;
  if (options.symmetric_given) symmetric = std::set<int>(options.symmetric.begin(), options.symmetric.end());
  const std::map<int, MetricObject> objects = LoadMetricObjects(dataset, set.obj_ids, symmetric, options.metrics);
  std::vector<RecallTable> tables;
  for (size_t i = 0; i < estimates.size(); ++i) {
    tables.push_back(
        ScoreEstimates(set, objects, dataset.models_info(), estimates[i], options.metrics, options.results[i]));
    if (tables.back().ignored_estimates > 0) {
      PPC_LOG_WARN("{}: {} estimate(s) outside the scored frames/objects were ignored", options.results[i],
                   tables.back().ignored_estimates);
    }
  }
  const std::vector<std::string> names = ColumnNames(options.results);
  nlohmann::json scores = ScoresJson(tables, names);
  if (tables.size() > 1) AddRegressions(tables, names, &scores);
  const std::string json = scores.dump(2) + "\n";
  const std::string printed = FormatTables(tables, names, format);
  // All output is computed; now write (each file atomically).
  if (!options.json.empty()) WriteFileAtomic(options.json, json);
  if (!options.out.empty()) {
    EnsureDirectory(options.out);
    WriteFileAtomic(options.out + "/scores.json", json);
    for (TableFormat f : {TableFormat::kMarkdown, TableFormat::kLatex, TableFormat::kCsv}) {
      WriteFileAtomic(options.out + "/scores." + TableExtension(f), FormatTables(tables, names, f));
    }
  }
  std::cout << printed << Summary(tables, names) << std::endl;
  return 0;
}

}  // namespace ppc

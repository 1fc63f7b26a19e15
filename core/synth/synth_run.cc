#include "core/synth/synth_run.h"

#include <filesystem>

#include "core/util/config.h"
#include "core/util/errors.h"
#include "core/util/fs.h"

namespace ppc {

YAML::Node RecordToYaml(const SynthRunRecord& record) {
  YAML::Node run(YAML::NodeType::Map);
  run["format"] = record.format;
  run["seed"] = record.seed;
  run["num_shards"] = record.num_shards;
  if (!record.like.empty()) run["like"] = record.like;
  YAML::Node ids(YAML::NodeType::Sequence);
  for (int id : record.obj_ids) ids.push_back(id);
  run["obj_ids"] = ids;
  return run;
}

void CheckSplitMadeAlike(const std::string& out, const DatagenOptions& options, const SynthRunRecord& record) {
  namespace fs = std::filesystem;
  const std::string config = out + "/resolved_config.yaml", run = out + "/run.yaml";
  if (!fs::is_regular_file(config)) return;
  bool finished = false;
  for (const auto& e : fs::directory_iterator(out)) finished = finished || fs::exists(e.path() / "scene_gt.json");
  if (!finished) return;
  std::string changes = YamlChanges(LoadConfigYaml(config), OptionsToYaml(options));
  if (fs::is_regular_file(run)) changes += YamlChanges(LoadConfigYaml(run), RecordToYaml(record));
  if (changes.empty()) return;
  throw IoError(out + " holds finished scenes made with another configuration or seed (" + config + ", " + run +
                " -> now):" + changes + "\nthey would be kept as they are: use another --out, or delete " + out +
                " to regenerate it");
}

std::string WriteSynthRunFiles(const DatagenOptions& options, const SynthRunRecord& record, const std::string& out) {
  const YAML::Node run = RecordToYaml(record);
  EnsureDirectory(out);
  WriteYamlFile(OptionsToYaml(options), out + "/resolved_config.yaml");
  WriteYamlFile(run, out + "/run.yaml");
  YAML::Node hashed = OptionsToYaml(options);
  hashed["run"] = run;
  return YamlHash(hashed);
}

}  // namespace ppc

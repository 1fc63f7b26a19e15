#include "core/synth/synth_run.h"

#include <filesystem>
#include <set>

#include "core/io/shards/shard_reader.h"
#include "core/util/config.h"
#include "core/util/errors.h"
#include "core/util/fs.h"

namespace ppc {

YAML::Node RecordToYaml(const SynthRunRecord& record) {
  YAML::Node run(YAML::NodeType::Map);
  run["format"] = EnumName(record.format);
  run["seed"] = record.seed;
  run["num_shards"] = record.num_shards;
  if (!record.like.empty()) run["like"] = record.like;
  YAML::Node ids(YAML::NodeType::Sequence);
  for (int id : record.obj_ids) ids.push_back(id);
  run["obj_ids"] = ids;
  if (!record.earlier_shard_hashes.empty()) {
    YAML::Node hashes(YAML::NodeType::Sequence);
    for (const std::string& h : record.earlier_shard_hashes) hashes.push_back(h);
    run["earlier_shard_hashes"] = hashes;
  }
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

namespace {

std::string HashWithRun(YAML::Node config, const YAML::Node& run) {
  config["run"] = run;
  return YamlHash(config);
}

// A run record less what does not make an object's shards: the other target objects and the
// bookkeeping of earlier hashes.
YAML::Node ShardRecord(const YAML::Node& run) {
  YAML::Node r = YAML::Clone(run);
  r.remove("obj_ids");
  r.remove("earlier_shard_hashes");
  return r;
}

}  // namespace

std::string ShardConfigHash(const DatagenOptions& options, const SynthRunRecord& record) {
  return HashWithRun(OptionsToYaml(options), ShardRecord(RecordToYaml(record)));
}

ShardHashes AcceptedShardHashes(const std::string& out, const DatagenOptions& options, const SynthRunRecord& record) {
  namespace fs = std::filesystem;
  ShardHashes h;
  h.accepted.push_back(ShardConfigHash(options, record));
  const std::string config_path = out + "/resolved_config.yaml", run_path = out + "/run.yaml";
  if (!fs::is_regular_file(config_path)) return h;
  YAML::Node config = LoadConfigYaml(config_path);
  YAML::Node run;  // (a default Node is a defined null: whether there is a record is kept apart)
  bool have_run = fs::is_regular_file(run_path);
  if (have_run) {
    run = LoadConfigYaml(run_path);
  } else if (config["run"]) {  // ppc before run.yaml: the record inside the config
    run = YAML::Clone(config["run"]);
    config.remove("run");
    have_run = true;
  }
  const YAML::Node defaults = OptionsToYaml(DatagenOptions());
  h.changes = YamlChanges(config, OptionsToYaml(options), nullptr, &defaults);
  if (have_run) h.changes += YamlChanges(ShardRecord(run), ShardRecord(RecordToYaml(record)));
  if (!h.changes.empty() || !have_run) return h;
  // The earlier run is this one: its shards carry the hash of its own files (ppc before
  // ShardConfigHash: the whole record; a configuration without the keys ppc gained since), or one
  // that it recognised in turn. Kept when a finished shard of OUT carries it.
  std::set<std::string> candidates;
  if (const YAML::Node earlier = run["earlier_shard_hashes"]) {
    for (const auto& e : earlier) candidates.insert(e.as<std::string>());
  }
  YAML::Node whole = YAML::Clone(run);
  whole.remove("earlier_shard_hashes");
  candidates.insert(HashWithRun(config, whole));
  candidates.erase(h.accepted.front());
  std::set<std::string> carried;
  for (const auto& dir : fs::directory_iterator(out)) {
    if (!dir.is_directory() || dir.path().filename().string().rfind("obj_", 0) != 0) continue;
    for (const auto& f : fs::directory_iterator(dir.path())) {
      if (f.path().extension() != ".h5" || !IsCompleteShard(f.path().string())) continue;
      const std::string hash = ShardReader(f.path().string()).header().config_hash;
      if (candidates.count(hash)) carried.insert(hash);
    }
  }
  h.accepted.insert(h.accepted.end(), carried.begin(), carried.end());
  return h;
}

std::string WriteSynthRunFiles(const DatagenOptions& options, const SynthRunRecord& record, const std::string& out) {
  EnsureDirectory(out);
  WriteYamlFile(OptionsToYaml(options), out + "/resolved_config.yaml");
  WriteYamlFile(RecordToYaml(record), out + "/run.yaml");
  return ShardConfigHash(options, record);
}

}  // namespace ppc

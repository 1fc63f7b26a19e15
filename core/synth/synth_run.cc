#include "core/synth/synth_run.h"

#include "core/util/config.h"
#include "core/util/fs.h"

namespace ppc {

std::string WriteSynthRunFiles(const DatagenOptions& options, const SynthRunRecord& record, const std::string& out) {
  YAML::Node run(YAML::NodeType::Map);
  run["format"] = record.format;
  run["seed"] = record.seed;
  run["num_shards"] = record.num_shards;
  if (!record.like.empty()) run["like"] = record.like;
  YAML::Node ids(YAML::NodeType::Sequence);
  for (int id : record.obj_ids) ids.push_back(id);
  run["obj_ids"] = ids;
  EnsureDirectory(out);
  WriteYamlFile(OptionsToYaml(options), out + "/resolved_config.yaml");
  WriteYamlFile(run, out + "/run.yaml");
  YAML::Node hashed = OptionsToYaml(options);
  hashed["run"] = run;
  return YamlHash(hashed);
}

}  // namespace ppc

#include "train/resume_check.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>

#include "core/model/checkpoint.h"
#include "core/synth/datagen_options.h"
#include "core/util/config.h"
#include "core/util/errors.h"
#include "core/util/logging.h"

namespace ppc {

bool IsRunOnlyKey(const std::string& key_path) {
  static const std::set<std::string> kRunOnly = {
      "train.stop_after_epochs", "train.intra_op_threads", "train.device", "data.workers",
      "data.prefetch_batches",   "data.render_threads"};
  return kRunOnly.count(key_path) > 0;
}

bool CheckResume(const std::string& checkpoint,
                 const std::string& config_yaml,
                 bool allow_changes,
                 const std::string& defaults_yaml) {
  if (!std::filesystem::exists(checkpoint)) {
    PPC_LOG_WARN(
        "--resume: no checkpoint {} (no earlier run in this folder, or it ended before its first epoch): "
        "training from scratch",
        checkpoint);
    return false;
  }
  const YAML::Node defaults = defaults_yaml.empty() ? YAML::Node() : YAML::Load(defaults_yaml);
  const std::string changes = YamlChanges(YAML::Load(ReadCheckpointConfig(checkpoint)), YAML::Load(config_yaml),
                                          IsRunOnlyKey, defaults_yaml.empty() ? nullptr : &defaults);
  if (changes.empty()) return true;
  if (!allow_changes) {
    throw ConfigError("--resume: the configuration differs from the one " + checkpoint +
                      " was trained with (checkpoint -> now):" + changes +
                      "\nresume with the same config, or pass --resume-changed-config to continue with the new values");
  }
  PPC_LOG_WARN("--resume-changed-config: continuing {} with a changed configuration (checkpoint -> now):{}", checkpoint,
               changes);
  return true;
}

void CheckResumeOnlineFrames(const std::string& record, const std::string& now_yaml, bool allow_changes) {
  if (!std::filesystem::exists(record)) {
    PPC_LOG_WARN(
        "--resume: no {} (a run of ppc from before it was recorded): the online frames' randomisation "
        "cannot be compared with the one this run started with; recording today's",
        record);
    return;
  }
  const YAML::Node defaults = OptionsToYaml(DatagenOptions());
  const std::string changes = YamlChanges(LoadConfigYaml(record), YAML::Load(now_yaml), nullptr, &defaults);
  if (changes.empty()) return;
  if (!allow_changes) {
    throw ConfigError("--resume: the online frames' randomisation differs from the one this run was trained with (" +
                      record + " -> now):" + changes +
                      "\nrestore the datagen YAML, or pass --resume-changed-config to continue with the new values");
  }
  PPC_LOG_WARN("--resume-changed-config: continuing with a changed online-frame randomisation ({} -> now):{}", record,
               changes);
}

}  // namespace ppc

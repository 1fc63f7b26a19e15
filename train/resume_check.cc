#include "train/resume_check.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <set>

#include "core/model/checkpoint.h"
#include "core/util/config.h"
#include "core/util/errors.h"
#include "core/util/logging.h"

namespace ppc {

bool IsRunOnlyKey(const std::string& key_path) {
  static const std::set<std::string> kRunOnly = {"train.stop_after_epochs", "train.intra_op_threads", "train.device",
                                                 "data.workers",           "data.prefetch_batches",  "data.render_threads"};
  return kRunOnly.count(key_path) > 0;
}

namespace {

// Every scalar or sequence of `node` by its dotted key path.
void Flatten(const YAML::Node& node, const std::string& prefix, std::map<std::string, std::string>* out) {
  if (node.IsMap()) {
    for (const auto& kv : node) Flatten(kv.second, prefix.empty() ? kv.first.as<std::string>() : prefix + "." + kv.first.as<std::string>(), out);
  } else {
    YAML::Emitter e;
    e << YAML::Flow << node;
    (*out)[prefix] = e.c_str();
  }
}

}  // namespace

bool CheckResume(const std::string& checkpoint, const std::string& config_yaml, bool allow_changes,
                 const std::string& defaults_yaml) {
  if (!std::filesystem::exists(checkpoint)) {
    PPC_LOG_WARN("--resume: no checkpoint {} (no earlier run in this folder, or it ended before its first epoch): "
                 "training from scratch",
                 checkpoint);
    return false;
  }
  const YAML::Node before = YAML::Load(ReadCheckpointConfig(checkpoint)), now = YAML::Load(config_yaml);
  std::map<std::string, std::string> old_keys, new_keys, default_keys;
  Flatten(before, "", &old_keys);
  Flatten(now, "", &new_keys);
  if (!defaults_yaml.empty()) Flatten(YAML::Load(defaults_yaml), "", &default_keys);
  std::set<std::string> new_at_default;  // keys ppc gained since the checkpoint, at their default
  for (const auto& [key, value] : new_keys) {
    const auto d = default_keys.find(key);
    if (!old_keys.count(key) && d != default_keys.end() && d->second == value) new_at_default.insert(key);
  }
  const std::string changes = YamlChanges(before, now, [&new_at_default](const std::string& key) {
    return IsRunOnlyKey(key) || new_at_default.count(key) > 0;
  });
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

}  // namespace ppc

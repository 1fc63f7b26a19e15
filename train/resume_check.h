// What `ppc_train --resume` may continue from (issue 15): never silently from scratch, never with a
// configuration other than the one the checkpoint was trained with.
#pragma once

#include <string>

namespace ppc {

// The keys that may change between a run and its resume: they say how to run, not what is
// trained (stop_after_epochs interrupts a run on purpose; threads, workers and the device do not
// change the result, which is seeded per batch).
bool IsRunOnlyKey(const std::string& key_path);

// Whether a `--resume` run continues from `checkpoint` (checkpoints/last.pt of the output folder):
//   - no checkpoint: a `warning:` line, false (the run trains from scratch);
//   - a checkpoint whose config differs from `config_yaml` (the resolved configuration now) in a key
//     other than the run-only ones: ConfigError naming each key with its old and new value, unless
//     `allow_changes` (--resume-changed-config), then a `warning:` line per key;
//   - otherwise true.
// A key the checkpoint's config lacks whose value now is its default (`defaults_yaml`, the resolved
// default options) is no change: a key ppc gained since, whose default does what ppc did before.
// Called before resolved_config.yaml is written, so a refused resume leaves the folder as it was.
bool CheckResume(const std::string& checkpoint,
                 const std::string& config_yaml,
                 bool allow_changes,
                 const std::string& defaults_yaml = "");

// The online frames' randomisation on --resume: the datagen YAML behind data.online_datagen_config
// (or the shards' resolved_config.yaml) can be edited between sessions while its path, all that the
// training config holds, stays the same. `record` is the run folder's online_datagen_config.yaml,
// written by the run being continued; `now_yaml` the randomisation resolved now.
//   - no record (a run of ppc from before it was kept): a `warning:` line, the run goes on;
//   - a difference: ConfigError naming each key with its old and new value, unless `allow_changes`
//     (--resume-changed-config), then a `warning:` line per key. A key the record lacks at its
//     default (DatagenOptions()) is no change.
void CheckResumeOnlineFrames(const std::string& record, const std::string& now_yaml, bool allow_changes);

}  // namespace ppc

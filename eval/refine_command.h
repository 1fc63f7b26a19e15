// `ppc_eval refine --config FILE --dataset DIR --split NAME --proposals FILE --critics
// DIR|generic|CHECKPOINT|oracle [--fallback generic] --out FILE` (ARCHITECTURE.md): refines every row of a BOP results
// CSV and writes one row per input row, in the same order. `time` is per image, as BOP defines it for the whole method:
// the proposal's time of the row's frame plus the refinement seconds of that frame (`--time refine` keeps the
// refinement's alone; proposals with time -1 give the refinement's alone and a warning). All instances of a frame are
// refined jointly (one render batch and one forward pass per object and iteration). Beside the output:
// <out>.summary.json (per-frame and per-iteration time, status counts, estimated errors) and resolved_config.yaml.
// `--montage-dir DIR --montage-count K`: PNGs of the observed/rendered patches at the start, at
// iteration 10 and at the end for the first K refined rows (paper appendix figure).
// `--num-shards N --shard-index I`: only the rows of shard I (eval/refine_shards.h; a frame is never
// split), then the sidecar <out>.shard.json for `ppc_eval merge`; a rerun whose CSV and sidecar are
// complete for the same proposals and configuration is skipped (info line). Seeds are keyed by
// (scene_id, im_id, row within the frame), so shards merge to a one-process run except `time`.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "core/util/enum_names.h"

namespace ppc {

// What the refined CSV's `time` column holds.
enum class RefineTimeMode {
  kTotal,   // proposal time + refinement time of the image (BOP: the whole method)
  kRefine,  // refinement time of the image alone
};

inline const EnumNameTable<RefineTimeMode>& EnumNames(RefineTimeMode) {
  static const EnumNameTable<RefineTimeMode> names = {{RefineTimeMode::kTotal, "total"},
                                                      {RefineTimeMode::kRefine, "refine"}};
  return names;
}

struct RefineCommandOptions {
  std::string config;                  // configs/eval/*.yaml (empty: defaults)
  std::vector<std::string> overrides;  // "refine.iterations=50", ...
  std::string dataset;                 // BOP root
  std::string split = "test";
  std::string proposals;           // BOP results CSV
  std::string critics = "oracle";  // DIR of obj_XXXXXX/ critic folders, "generic", a checkpoint, or "oracle"
  std::string fallback;            // critic of the objects DIR has none for ("generic", a checkpoint, a run)
  std::string out;                 // refined BOP results CSV
  std::string montage_dir;         // empty: no montages
  std::string trace;               // empty: none; else a CSV of every refinement iterate (pose, estimate)
  int montage_count = 4;
  int batch_frames = 1;  // frames refined jointly
  int num_shards = 0;    // > 0: refine shard `shard_index` only (eval/refine_shards.h)
  int shard_index = 0;   // 0 .. num_shards - 1
  RefineTimeMode time_mode = RefineTimeMode::kTotal;
  void Check() const;
};

void SetupRefine(CLI::App& app);
int RunRefine(const RefineCommandOptions& options);

}  // namespace ppc

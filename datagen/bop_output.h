// BOP split output of ppc_datagen (--format bop; the HDF5 shards are core/synth/shard_plan.h's).
#pragma once

#include "core/synth/shard_plan.h"

namespace ppc {

// A BOP split in OUT: one scene per shard (scene_id = shard index), every object annotated, and
// OUT/test_targets_bop19.json listing the targets of all finished scenes.
OutputStats WriteBopSplit(const OutputContext& context);

}  // namespace ppc

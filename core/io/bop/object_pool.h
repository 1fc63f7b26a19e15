// Object pools: the selection of objects a command works on, shared by ppc_datagen and ppc_train
// (issue 13). Syntax: comma-separated items, each an obj_id ("7"), an inclusive range ("1-5") or the
// word "all" (alone: every object of the models folder's models_info.json); spaces around items are
// ignored. Examples: "1,4,7", "1-5,9", "all". The result is ascending and without repeats.
#pragma once

#include <string>
#include <vector>

#include "core/io/bop/models_info.h"

namespace ppc {

// Parses `spec` against the ids that exist (`available`, e.g. the keys of models_info.json, named by
// `source` in messages). ConfigError naming the spec and the offending item for bad syntax ("1-",
// "a", "5-2", "all,3", an empty item), an id not in `available`, or an empty selection.
std::vector<int> ParseObjectPool(const std::string& spec, const std::vector<int>& available, const std::string& source);

// The same against the objects of a models_info.json (read with ReadModelsInfo: IoError if missing).
std::vector<int> ReadObjectPool(const std::string& spec, const std::string& models_info_path);

// The obj_ids of `info`, ascending.
std::vector<int> ObjectIds(const ModelsInfo& info);

}  // namespace ppc

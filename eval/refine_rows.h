// Small helpers of `ppc_eval refine` (eval/refine_command.cc) over its proposals rows.
#pragma once

#include <vector>

#include "core/geometry/rigid3.h"
#include "core/io/bop/scene.h"

namespace ppc {

// The ground-truth instance of `obj_id` in `gts` nearest (in translation) to `proposal`; -1 if none.
int NearestGt(const std::vector<GtInstance>& gts, int obj_id, const Rigid3d& proposal);

// The mean of `v`; 0 if it is empty.
double Mean(const std::vector<double>& v);

}  // namespace ppc

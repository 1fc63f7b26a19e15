// Small helpers of `ppc_eval refine` (eval/refine_command.cc) over its proposals rows.
#pragma once

#include <utility>
#include <vector>

#include "core/geometry/rigid3.h"
#include "core/io/bop/results_csv.h"
#include "core/io/bop/scene.h"

namespace ppc {

// The ground-truth instance of `obj_id` in `gts` nearest (in translation) to `proposal`; -1 if none.
int NearestGt(const std::vector<GtInstance>& gts, int obj_id, const Rigid3d& proposal);

// The proposal's time of a frame: the rows' `time` (BOP: one per image; the largest if they
// differ, then *differ is set), -1 if any row has none.
double ProposalTime(const std::vector<PoseEstimate>& proposals, const std::vector<size_t>& rows, bool* differ);

// `rows` (indices into `proposals`) grouped by frame, (scene_id, im_id), in the order of first
// appearance; each group keeps its rows' order.
std::vector<std::pair<std::pair<int, int>, std::vector<size_t>>> GroupRowsByFrame(
    const std::vector<PoseEstimate>& proposals, const std::vector<size_t>& rows);

// The mean of `v`; 0 if it is empty.
double Mean(const std::vector<double>& v);

}  // namespace ppc

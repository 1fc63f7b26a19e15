// The per-instance CSV of `ppc_eval score --instances` (docs/formats.md): one row per scored
// ground-truth instance (RecallTable::instances), header
//   scene_id,im_id,obj_id,gt_id,est_line,visib_fract,bop_valid,add,adi,reproj,reproj_s,rot_deg,
//   trans_mm,mssd,mspd,vsd_<tau>...,<metric key> pass flags (0/1)...,mssd_passed,mspd_passed,vsd_passed
// Errors in mm / px / deg (VSD unitless) with 17 significant digits; an empty field where there is
// no value (no estimate, no scene_gt_info, BOP metrics or VSD not computed).
#pragma once

#include <string>
#include <vector>

#include "core/metrics/recall.h"

namespace ppc {

// `vsd_taus`: the taus of the vsd_<tau> columns (BopOptions::vsd_tau; the records' vsd lists are
// either empty or this long).
std::string InstancesCsv(const RecallTable& table, const std::vector<double>& vsd_taus);

}  // namespace ppc

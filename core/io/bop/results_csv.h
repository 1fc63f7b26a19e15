// BOP results CSV (the BOP challenge format), one pose estimate per line after the header
//   scene_id,im_id,obj_id,score,R,t,time
// R: nine space-separated numbers, row-major cam_R_m2c; t: three space-separated numbers, mm;
// time: seconds (-1 if unknown). Files written here are readable by the BOP toolkit.
#pragma once

#include <string>
#include <vector>

#include "core/geometry/rigid3.h"

namespace ppc {

struct PoseEstimate {
  int scene_id = 0;
  int im_id = 0;
  int obj_id = 0;
  double score = 0.0;
  Rigid3d cam_from_model;  // R, t (mm)
  double time_s = -1.0;    // seconds, -1 if unknown
  int line_no = 0;         // 1-based line in the file it was read from (0: not read from a file)
};

// Reads a results file. IoError naming the file, the line (with scene/image/object when read) and
// the field for a wrong header, a wrong field count, an R with other than 9 or a t with other than
// 3 numbers, a non-finite number (NaN, inf), an R that is not a rotation (|R R^T - I| > 1e-3).
std::vector<PoseEstimate> ReadResultsCsv(const std::string& path);

// The "R,t" fields of a results line for `pose` (nine and three space-separated numbers, round-trip
// precision): shared by every CSV that lists poses (results, ppc_eval refine --trace).
std::string FormatPoseFields(const Rigid3d& pose);

// Writes a results file with round-trip precision (atomic).
void WriteResultsCsv(const std::vector<PoseEstimate>& estimates, const std::string& path);

}  // namespace ppc

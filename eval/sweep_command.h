// `ppc_eval sweep --config FILE --dataset DIR --split NAME --critics DIR|oracle --frames S:I:O,...
// [--axis x|y|z] [--range-deg 30] [--step-deg 1] --out DIR` (the paper's figure 1): for each frame
// (scene S, image I, object O; its first ground-truth instance) the estimated error J along a
// rotation of the ground truth about a fixed camera axis through the object centre, from -range to
// +range degrees, beside the true eq. (1) error. Writes DIR/sweep_S_I_O.csv
// (angle_deg,estimated_px,true_px) and DIR/sweep_S_I_O.png (both curves, estimated minimum marked).
// --axis depth sweeps the depth instead: t scaled by 1 + a/100 for a in [-range, range] percent
// (the centre's projection fixed), into DIR/sweep_S_I_O_depth.{csv,png} (depth_pct,...).
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "core/util/enum_names.h"

namespace ppc {

// What a sweep varies: a rotation about the camera's x, y or z axis, or the depth along the ray.
enum class SweepAxis { kX, kY, kZ, kDepth };

inline const EnumNameTable<SweepAxis>& EnumNames(SweepAxis) {
  static const EnumNameTable<SweepAxis> names = {
      {SweepAxis::kX, "x"}, {SweepAxis::kY, "y"}, {SweepAxis::kZ, "z"}, {SweepAxis::kDepth, "depth"}};
  return names;
}

struct SweepCommandOptions {
  std::string config;
  std::vector<std::string> overrides;
  std::string dataset;
  std::string split = "test";
  std::string critics = "oracle";
  std::vector<std::string> frames;  // "scene:im:obj"
  SweepAxis axis = SweepAxis::kY;   // camera axis of the rotation, or depth
  double range_deg = 30.0;
  double step_deg = 1.0;
  std::string out;  // output folder
  void Check() const;
};

void SetupSweep(CLI::App& app);
int RunSweep(const SweepCommandOptions& options);

}  // namespace ppc

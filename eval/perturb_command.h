// `ppc_eval perturb`: proposals made by perturbing the ground truth of a BOP split, written as a
// BOP results CSV. It is how the demo (and anyone testing a refiner without a pose estimator)
// gets proposals with a known error: each instance's pose is rotated by `rot_deg` about a random
// axis through the object centre, moved laterally (parallel to the image plane) by
// `lateral_frac` x diameter in a random direction, and its depth multiplied by (1 +/- depth_frac)
// with a random sign. `--jitter` draws each magnitude from |N(m, 0.25 m)| instead of exactly m.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry/rigid3.h"
#include "core/util/rng.h"

namespace ppc {

struct PerturbOptions {
  std::string dataset;
  std::string split = "test";
  std::string out;
  std::vector<int> objects;    // empty: all objects
  double rot_deg = 8.0;        // rotation magnitude, degrees
  double lateral_frac = 0.03;  // lateral offset / object diameter
  double depth_frac = 0.06;    // relative depth error
  bool jitter = false;
  uint64_t seed = 1;
  void Check() const;
};

// The perturbed pose (see the file comment); deterministic in `rng`.
// @param gt          ground-truth cam_from_model (mm)
// @param diameter_mm object diameter
// @param options     magnitudes
// @param rng         random stream (one draw sequence per instance)
Rigid3d PerturbPose(const Rigid3d& gt, double diameter_mm, const PerturbOptions& options, Rng& rng);

void SetupPerturb(CLI::App& app);
int RunPerturb(const PerturbOptions& options);

}  // namespace ppc

// Finite-difference gradients of J(theta) for theta = [theta_r (3); theta_l (2); theta_d (1)]
// (paper sec. 3, Part III: "we apply numerical differentiation for robustly estimating grad J").
// The stencil of one iteration is evaluated as ONE batch: the centre first, then the offsets.
//   one-sided, random sign s_i in {-1, +1}:  g_i = (J(theta + s_i h_i e_i) - J(theta)) / (s_i h_i)
//   central:                                 g_i = (J(theta + h_i e_i) - J(theta - h_i e_i)) / (2 h_i)
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/util/rng.h"

namespace ppc {

using Vector6d = Eigen::Matrix<double, 6, 1>;

struct FdStencil {
  std::vector<Vector6d> points;  // points[0] = theta, then 6 (one-sided) or 12 (central) offsets
  Vector6d signed_steps;         // s_i h_i (one-sided) or h_i (central)
  bool central = false;
};

// The stencil around `theta` with per-parameter steps `steps` (> 0). `rng` draws the signs of the
// one-sided stencil (unused, may be null, when `central`).
FdStencil MakeStencil(const Vector6d& theta, const Vector6d& steps, bool central, Rng* rng);

// The gradient from the stencil's values (values[i] = J(stencil.points[i])).
Vector6d GradientFromStencil(const FdStencil& stencil, const std::vector<double>& values);

}  // namespace ppc

#include "core/refine/finite_difference.h"

#include "core/util/check.h"

namespace ppc {

FdStencil MakeStencil(const Vector6d& theta, const Vector6d& steps, bool central, Rng* rng) {
  PPC_CHECK_MSG((steps.array() > 0.0).all(), "finite-difference steps must be positive");
  FdStencil s;
  s.central = central;
  s.points.push_back(theta);
  for (int i = 0; i < 6; ++i) {
    Vector6d e = Vector6d::Zero();
    if (central) {
      s.signed_steps(i) = steps(i);
      e(i) = steps(i);
      s.points.push_back(theta + e);
      s.points.push_back(theta - e);
    } else {
      PPC_CHECK(rng != nullptr);
      const double sign = Bernoulli(*rng, 0.5) ? 1.0 : -1.0;
      s.signed_steps(i) = sign * steps(i);
      e(i) = s.signed_steps(i);
      s.points.push_back(theta + e);
    }
  }
  return s;
}

Vector6d GradientFromStencil(const FdStencil& stencil, const std::vector<double>& values) {
  PPC_CHECK_EQ(values.size(), stencil.points.size());
  Vector6d g;
  for (int i = 0; i < 6; ++i) {
    if (stencil.central) {
      g(i) = (values[1 + 2 * i] - values[2 + 2 * i]) / (2.0 * stencil.signed_steps(i));
    } else {
      g(i) = (values[1 + i] - values[0]) / stencil.signed_steps(i);
    }
  }
  return g;
}

}  // namespace ppc

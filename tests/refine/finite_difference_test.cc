#include "core/refine/finite_difference.h"

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include "core/refine/optimizers.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

// J(x) = 1/2 (x - c)^T A (x - c) + b^T x, gradient A (x - c) + b.
struct Quadratic {
  Eigen::Matrix<double, 6, 6> a;
  Vector6d b, c;
  double operator()(const Vector6d& x) const { return 0.5 * (x - c).dot(a * (x - c)) + b.dot(x); }
  Vector6d Gradient(const Vector6d& x) const { return a * (x - c) + b; }
};

Quadratic RandomQuadratic(Rng& rng) {
  Quadratic q;
  Eigen::Matrix<double, 6, 6> m;
  for (int i = 0; i < 36; ++i) m(i / 6, i % 6) = Normal(rng, 0, 1);
  q.a = m * m.transpose() + Eigen::Matrix<double, 6, 6>::Identity();
  for (int i = 0; i < 6; ++i) {
    q.b(i) = Normal(rng, 0, 1);
    q.c(i) = Normal(rng, 0, 1);
  }
  return q;
}

std::vector<double> Values(const Quadratic& q, const FdStencil& s) {
  std::vector<double> v;
  for (const Vector6d& p : s.points) v.push_back(q(p));
  return v;
}

TEST_CASE("FiniteDifference.CentralIsExactOnQuadratic", "[refine]") {
  Rng rng = testing::SeededRng("FiniteDifference.CentralIsExactOnQuadratic");
  for (int trial = 0; trial < 20; ++trial) {
    const Quadratic q = RandomQuadratic(rng);
    Vector6d x, h;
    for (int i = 0; i < 6; ++i) x(i) = Normal(rng, 0, 2);
    h << 0.01, 0.01, 0.01, 1.0, 1.0, 0.005;
    const FdStencil s = MakeStencil(x, h, true, nullptr);
    REQUIRE(s.points.size() == 13);
    CHECK((GradientFromStencil(s, Values(q, s)) - q.Gradient(x)).norm() < 1e-8 * (1 + q.Gradient(x).norm()));
  }
}

TEST_CASE("FiniteDifference.OneSidedErrorIsHalfStepTimesCurvature", "[refine]") {
  Rng rng = testing::SeededRng("FiniteDifference.OneSidedErrorIsHalfStepTimesCurvature");
  const Quadratic q = RandomQuadratic(rng);
  Vector6d x = Vector6d::Constant(0.3), h;
  h << 0.01, 0.01, 0.01, 1.0, 1.0, 0.005;
  int positive = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const FdStencil s = MakeStencil(x, h, false, &rng);
    REQUIRE(s.points.size() == 7);
    const Vector6d g = GradientFromStencil(s, Values(q, s));
    for (int i = 0; i < 6; ++i) {
      // Exact for a quadratic: (J(x + s h e_i) - J(x)) / (s h) = g_i + s h A_ii / 2.
      CHECK(g(i) == Approx(q.Gradient(x)(i) + 0.5 * s.signed_steps(i) * q.a(i, i)).margin(1e-7));
      CHECK(std::abs(s.signed_steps(i)) == Approx(h(i)));
      positive += s.signed_steps(i) > 0;
    }
  }
  CHECK(positive > 100);  // both signs drawn (300 draws)
  CHECK(positive < 200);
}

TEST_CASE("Optimizers.AdamAndMomentumMinimiseAQuadratic", "[refine]") {
  Rng rng = testing::SeededRng("Optimizers.AdamAndMomentumMinimiseAQuadratic");
  const Quadratic q = RandomQuadratic(rng);
  const Eigen::Matrix<double, 6, 1> minimum = q.c - q.a.ldlt().solve(q.b);
  Vector6d x = Vector6d::Zero();
  AdamState adam(6, 0.6, 0.9, 1e-8);
  for (int it = 0; it < 3000; ++it) x += adam.Step(q.Gradient(x), 0.02 * std::pow(0.1, it / 3000.0));
  CHECK((x - minimum).norm() < 0.05);
  x.setZero();
  MomentumSgdState sgd(6, 0.5);
  const double step = 0.5 / q.a.eigenvalues().real().maxCoeff();
  for (int it = 0; it < 5000; ++it) x += sgd.Step(q.Gradient(x), step);
  CHECK((x - minimum).norm() < 1e-6);
}

TEST_CASE("Optimizers.AdamFirstStepIsStepSizedSign", "[refine]") {
  AdamState adam(2, 0.6, 0.9, 1e-12);
  const Eigen::VectorXd d = adam.Step(Eigen::Vector2d(3.0, -0.01), 0.13);
  CHECK(d(0) == Approx(-0.13));
  CHECK(d(1) == Approx(0.13));
}

}  // namespace
}  // namespace ppc

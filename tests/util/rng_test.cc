// Seeded distributions: the normal quantile against tabulated values, the per-pixel normals'
// moments, tails and independence, and same seed, same sequence.
#include "core/util/rng.h"

#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

namespace ppc {
namespace {

TEST_CASE("Rng.NormalQuantileMatchesTabulatedValues", "[util]") {
  CHECK(NormalQuantile(0.5) == Approx(0.0).margin(1e-12));
  CHECK(NormalQuantile(0.975) == Approx(1.959963984540054).epsilon(1e-8));
  CHECK(NormalQuantile(0.8413447460685429) == Approx(1.0).epsilon(1e-8));    // Phi(1)
  CHECK(NormalQuantile(0.02275013194817921) == Approx(-2.0).epsilon(1e-8));  // Phi(-2), lower tail
  CHECK(NormalQuantile(1e-6) == Approx(-4.753424308822899).epsilon(1e-8));
  CHECK(NormalQuantile(1 - 1e-6) == Approx(4.753424308822899).epsilon(1e-7));  // upper tail
  for (double p : {0.001, 0.02, 0.3, 0.6, 0.99})
    CHECK(NormalQuantile(p) == Approx(-NormalQuantile(1 - p)).epsilon(1e-7));
  CHECK_THROWS(NormalQuantile(0.0));
  CHECK_THROWS(NormalQuantile(1.0));
}

TEST_CASE("Rng.PixelNormalsAreStandardNormalAndIndependent", "[util]") {
  PixelNormals normal(11);
  constexpr int kN = 1 << 20;
  std::vector<float> x(kN);
  for (float& v : x) v = normal.Next();
  double mean = 0, var = 0, kurt = 0, within1 = 0, beyond3 = 0, lag1 = 0;
  for (float v : x) mean += v / kN;
  for (int i = 0; i < kN; ++i) {
    const double d = x[i] - mean;
    var += d * d / kN;
    kurt += d * d * d * d / kN;
    within1 += std::abs(x[i]) < 1 ? 1.0 / kN : 0.0;
    beyond3 += std::abs(x[i]) > 3 ? 1.0 / kN : 0.0;
    if (i + 1 < kN) lag1 += d * (x[i + 1] - mean) / (kN - 1);  // neighbours in one 64-bit draw and across
  }
  CHECK(std::abs(mean) < 0.005);  // sigma of the mean: 0.001
  CHECK(var == Approx(1.0).epsilon(0.005));
  CHECK(kurt / (var * var) == Approx(3.0).epsilon(0.02));
  CHECK(within1 == Approx(0.6826895).epsilon(0.003));
  CHECK(beyond3 == Approx(0.0026998).epsilon(0.1));
  CHECK(std::abs(lag1 / var) < 0.005);
  PixelNormals again(11), other(12);
  bool same = true, differs = false;
  for (int i = 0; i < 1000; ++i) {
    const float a = again.Next();
    same = same && a == x[i];
    differs = differs || other.Next() != x[i];
  }
  CHECK(same);
  CHECK(differs);
}

}  // namespace
}  // namespace ppc

#include "core/util/rng.h"

#include <cmath>

namespace ppc {
namespace {

uint64_t SplitMix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

}  // namespace

uint64_t DeriveSeed(uint64_t base, uint64_t key0, uint64_t key1, uint64_t key2) {
  uint64_t h = SplitMix(base);
  h = SplitMix(h ^ key0);
  h = SplitMix(h ^ key1);
  h = SplitMix(h ^ key2);
  return h;
}

uint64_t HashString(std::string_view text) {
  uint64_t h = 1469598103934665603ULL;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

double Uniform(Rng& rng, double lo, double hi) {
  // 53 random bits -> [0, 1).
  const double u = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
  return lo + (hi - lo) * u;
}

double Normal(Rng& rng, double mean, double stddev) {
  // Box-Muller; u1 in (0, 1] so log is finite.
  const double u1 = 1.0 - Uniform(rng, 0.0, 1.0);
  const double u2 = Uniform(rng, 0.0, 1.0);
  return mean + stddev * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

int UniformInt(Rng& rng, int lo, int hi_inclusive) {
  const uint64_t span = static_cast<uint64_t>(hi_inclusive - lo) + 1;
  return lo + static_cast<int>(rng() % span);
}

bool Bernoulli(Rng& rng, double p) { return Uniform(rng, 0.0, 1.0) < p; }

}  // namespace ppc

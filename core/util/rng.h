// Seeded random numbers. Every random stream in ppc derives from a base seed and a key
// (e.g. shard index, frame index, worker id) through DeriveSeed, so results do not depend on
// thread scheduling or the order in which shards are built.
#pragma once

#include <cstdint>
#include <random>
#include <string_view>

namespace ppc {

using Rng = std::mt19937_64;

// SplitMix64 mixing of a base seed with up to three keys; equal inputs give equal seeds.
uint64_t DeriveSeed(uint64_t base, uint64_t key0, uint64_t key1 = 0, uint64_t key2 = 0);

// FNV-1a hash of a string, e.g. to key seeds by a test name or an object name.
uint64_t HashString(std::string_view text);

// Portable distributions: std:: distributions differ between standard libraries, these do not.
double Uniform(Rng& rng, double lo, double hi);
double Normal(Rng& rng, double mean, double stddev);
int UniformInt(Rng& rng, int lo, int hi_inclusive);
bool Bernoulli(Rng& rng, double p);

// The standard normal's quantile function (inverse CDF) at p in (0, 1): Acklam's rational
// approximation, relative error below 1.2e-9. Precondition: 0 < p < 1.
double NormalQuantile(double p);

// Standard normal draws for every pixel of a frame (sensor noise): 16 random bits pick one of the
// 65,536 quantiles NormalQuantile((i + 0.5) / 65536) (|x| <= 4.33), four draws per 64-bit number.
// A table lookup instead of Normal's log, cos and two 64-bit draws: Box-Muller per pixel was 70 %
// of an online frame's cost in the generic pretraining. Same seed, same sequence.
class PixelNormals {
 public:
  static constexpr int kLevels = 65536;
  explicit PixelNormals(uint64_t seed);
  float Next() {
    if (left_ == 0) {
      bits_ = rng_();
      left_ = 4;
    }
    const float x = table_[bits_ & (kLevels - 1)];
    bits_ >>= 16;
    --left_;
    return x;
  }

 private:
  Rng rng_;
  const float* table_;
  uint64_t bits_ = 0;
  int left_ = 0;
};

}  // namespace ppc

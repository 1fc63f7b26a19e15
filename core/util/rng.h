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

}  // namespace ppc

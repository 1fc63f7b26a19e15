// Untrained critic checkpoints for tests that need a real critic file but not a trained one.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/model/critic_options.h"

namespace ppc::testing {

struct UntrainedCritic {
  int input_size = 64;  // the critic's S
  double width = 0.125;
  int fc_hidden = 16;
  double zoom_scale = 1.2;       // of the patch geometry saved with it (reference patch 512)
  uint64_t seed = 3;             // torch::manual_seed before the weights are drawn
  std::optional<float> fc_bias;  // set every fc layer's bias to this (an untrained network's
                                 // fc ReLUs can pass nothing, its estimate one constant)
  float weight_gain = 1.0f;      // multiply every weight (not biases, not batch norm) by this: an
                                 // untrained network that responds to its input more than a little
  std::string config_yaml;       // saved as the checkpoint's training configuration ("": none)
};

// An untrained critic whose estimate depends on its input enough to tell views and poses apart:
// fc ReLUs that pass something (fc_bias 0.3) and weights twice their initial size.
inline UntrainedCritic ResponsiveUntrainedCritic() {
  UntrainedCritic c;
  c.fc_bias = 0.3f;
  c.weight_gain = 2.0f;
  return c;
}

// Writes the weights-only checkpoint of `c` to `path` and returns `path`.
std::string WriteUntrainedCritic(const std::string& path, const UntrainedCritic& c = {});

}  // namespace ppc::testing

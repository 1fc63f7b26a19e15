#include "tests/support/untrained_critic.h"

#include <torch/torch.h>

#include "core/model/checkpoint.h"
#include "core/model/critic.h"

namespace ppc::testing {

std::string WriteUntrainedCritic(const std::string& path, const UntrainedCritic& c) {
  torch::manual_seed(c.seed);
  CriticOptions o;
  o.input_size = c.input_size;
  o.width = c.width;
  o.fc_hidden = c.fc_hidden;
  Critic critic(o);
  {
    torch::NoGradGuard no_grad;
    for (auto& p : critic->named_parameters()) {
      const bool bias = p.key().find("bias") != std::string::npos;
      if (c.fc_bias && bias && p.key().find("fc") != std::string::npos) p.value().fill_(*c.fc_bias);
      if (c.weight_gain != 1.0f && p.key().find("weight") != std::string::npos && p.value().dim() > 1)
        p.value().mul_(c.weight_gain);
    }
  }
  CheckpointState state;
  state.patch = o.Patches(c.zoom_scale, 512);
  state.config_yaml = c.config_yaml;
  SaveCheckpoint(path, critic, nullptr, state);
  return path;
}

}  // namespace ppc::testing

#include "eval/blend_command.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <yaml-cpp/yaml.h>

#include <iostream>

#include "core/cli/cli_app.h"
#include "core/model/checkpoint.h"
#include "core/model/critic_files.h"
#include "core/util/check.h"
#include "core/util/config.h"
#include "core/util/errors.h"

namespace ppc {
namespace {

// The model options on one line (the YAML the checkpoint stores them as, in flow style).
std::string OptionsLine(const CriticOptions& options) {
  YAML::Emitter line;
  line << YAML::Flow << OptionsToYaml(options);
  return line.c_str();
}

// `into` = weight * into + (1 - weight) * other, for each floating tensor of the same name.
template <class Items>
void Blend(const Items& into, const Items& other, double weight, const std::string& what, const std::string& path) {
  for (const auto& p : into) {
    const torch::Tensor* q = other.find(p.key());
    if (!q || !q->sizes().equals(p.value().sizes()))
      throw IoError(fmt::format("{}: {} {} is missing or has another shape", path, what, p.key()));
    if (p.value().is_floating_point()) p.value().mul_(weight).add_(*q, 1.0 - weight);
  }
}

}  // namespace

void BlendCommandOptions::Check() const {
  PPC_CHECK_MSG(in.size() == 2, "--in takes two critics (given " << in.size() << ")");
  PPC_CHECK_MSG(weight >= 0.0 && weight <= 1.0, "--weight must be in [0, 1], got " << weight);
  PPC_CHECK_MSG(!out.empty(), "--out is required");
  for (const std::string& f : in) PPC_CHECK_MSG(f != out, "--out must differ from the inputs (" << f << ")");
}

int RunBlendCritics(const BlendCommandOptions& options) {
  options.Check();
  const std::string a_path = ResolveCriticCheckpoint(options.in[0]);
  const std::string b_path = ResolveCriticCheckpoint(options.in[1]);
  CriticContract a_contract, b_contract;
  Critic a = LoadCriticForInference(a_path, &a_contract);
  Critic b = LoadCriticForInference(b_path, &b_contract);
  if (OptionsHash(a_contract.model) != OptionsHash(b_contract.model))
    throw IoError(fmt::format("{}: model options {} differ from {}'s {}: only critics of one architecture blend",
                              b_path, OptionsLine(b_contract.model), a_path, OptionsLine(a_contract.model)));
  if (!(a_contract.patch == b_contract.patch))
    throw IoError(
        fmt::format("{}: patch geometry differs from {}'s: the two critics read different patches", b_path, a_path));
  {
    torch::NoGradGuard no_grad;
    Blend(a->named_parameters(), b->named_parameters(), options.weight, "parameter", b_path);
    Blend(a->named_buffers(), b->named_buffers(), options.weight, "buffer", b_path);
  }
  // A's record (epoch, step, configuration), read without its optimiser: a second read of A, since
  // LoadCriticForInference gives the weights a checkpoint is used with (its moving average when it
  // has one) but not its state; a one-off command, ~10 MB.
  Critic scratch(a_contract.model);
  CheckpointState state = LoadCheckpoint(a_path, scratch, nullptr);
  state.patch = a_contract.patch;
  SaveCheckpoint(options.out, a, nullptr, state);
  std::cout << fmt::format("ppc_eval blend-critics: {} = {} x {} + {} x {}", options.out, options.weight, a_path,
                           1.0 - options.weight, b_path)
            << std::endl;
  return 0;
}

void SetupBlendCritics(CLI::App& app) {
  auto opt = std::make_shared<BlendCommandOptions>();
  CLI::App* sub = app.add_subcommand("blend-critics", "weights W x A + (1 - W) x B of two critics of one architecture");
  sub->add_option("--in", opt->in, "the two critics (checkpoint, run folder or 'generic'), A then B")->required();
  sub->add_option("--weight", opt->weight, "W, the weight of the first critic");
  sub->add_option("--out", opt->out, "blended checkpoint (weights only)")->required();
  sub->callback([opt]() {
    CheckCommandLine(*opt);
    RunBlendCritics(*opt);
  });
}

}  // namespace ppc

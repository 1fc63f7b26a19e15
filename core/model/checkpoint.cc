#include "core/model/checkpoint.h"

#include <ATen/CPUGeneratorImpl.h>

#include <filesystem>

#include <vector>

#include "core/util/config.h"
#include "core/util/errors.h"
#include "core/util/fs.h"

namespace ppc {
namespace {

std::string ReadString(torch::serialize::InputArchive& archive, const std::string& key, const std::string& path) {
  c10::IValue value;
  if (!archive.try_read(key, value) || !value.isString())
    throw IoError(path + ": checkpoint has no '" + key + "'; is it a ppc_train checkpoint?");
  return value.toStringRef();
}

int64_t ReadInt(torch::serialize::InputArchive& archive, const std::string& key, const std::string& path) {
  c10::IValue value;
  if (!archive.try_read(key, value) || !value.isInt())
    throw IoError(path + ": checkpoint has no integer '" + key + "'");
  return value.toInt();
}

// Opens the archive; IoError "truncated or corrupt checkpoint" when libtorch cannot read it whole
// (a killed copy, a file cut short), so that it is not mistaken for a critic of other options.
void LoadArchive(const std::string& path, torch::serialize::InputArchive* root) {
  if (!std::filesystem::exists(path)) throw IoError(path + ": no such checkpoint");
  CheckInputFile(path, "a checkpoint (.pt) of ppc_train");
  try {
    root->load_from(path);
  } catch (const c10::Error& e) {
    throw IoError(path + ": truncated or corrupt checkpoint file (not a complete libtorch archive: " +
                  std::string(e.what_without_backtrace()).substr(0, 200) + ")");
  }
}

}  // namespace

void SaveCheckpoint(const std::string& path,
                    Critic& critic,
                    torch::optim::Optimizer* optimizer,
                    const CheckpointState& state,
                    Critic* averaged) {
  torch::serialize::OutputArchive root, model_archive;
  critic->save(model_archive);
  root.write("model", model_archive);
  if (averaged) {
    torch::serialize::OutputArchive averaged_archive;
    (*averaged)->save(averaged_archive);
    root.write("model_average", averaged_archive);
  }
  if (optimizer) {
    torch::serialize::OutputArchive optimizer_archive;
    optimizer->save(optimizer_archive);
    root.write("optimizer", optimizer_archive);
  }
  root.write("epoch", c10::IValue(state.epoch));
  root.write("step", c10::IValue(state.step));
  root.write("rng_state", c10::IValue(state.rng_state));
  root.write("config_yaml", c10::IValue(state.config_yaml));
  root.write("critic_options_yaml", c10::IValue(YAML::Dump(OptionsToYaml(critic->options()))));
  root.write("torch_cpu_rng", at::detail::getDefaultCPUGenerator().get_state());
  AtomicWrite write(path);  // a failed or killed write leaves no file that a later run keeps
  try {
    root.save_to(write.temp());
  } catch (const c10::Error& e) {
    throw IoError(path + ": cannot write checkpoint: " + e.what_without_backtrace());
  }
  write.Commit();
}

CheckpointState LoadCheckpoint(const std::string& path,
                               Critic& critic,
                               torch::optim::Optimizer* optimizer,
                               Critic* averaged) {
  torch::serialize::InputArchive root;
  LoadArchive(path, &root);
  try {
    torch::serialize::InputArchive model_archive;
    root.read("model", model_archive);
    // Module::load adopts the stored shapes silently; compare them to the critic's own.
    std::vector<std::vector<int64_t>> shapes;
    for (const auto& p : critic->named_parameters()) shapes.push_back(p.value().sizes().vec());
    critic->load(model_archive);
    size_t i = 0;
    for (const auto& p : critic->named_parameters()) {
      if (p.value().sizes().vec() != shapes[i++])
        throw IoError(path + ": checkpoint parameter " + p.key() +
                      " has another shape than this critic's; was it trained with other model options?");
    }
    if (averaged) {
      torch::serialize::InputArchive averaged_archive;
      if (!root.try_read("model_average", averaged_archive))
        throw IoError(path + ": checkpoint has no 'model_average' (was it trained with train.weight_average = 0?)");
      (*averaged)->load(averaged_archive);
    }
    if (optimizer) {
      torch::serialize::InputArchive optimizer_archive;
      root.read("optimizer", optimizer_archive);
      optimizer->load(optimizer_archive);
    }
    torch::Tensor rng;
    if (root.try_read("torch_cpu_rng", rng)) {
      at::Generator generator = at::detail::getDefaultCPUGenerator();
      generator.set_state(rng);
    }
  } catch (const c10::Error& e) {
    throw IoError(path + ": checkpoint does not fit this critic (" + e.what_without_backtrace() +
                  "); was it trained with other model options?");
  }
  CheckpointState state;
  state.epoch = ReadInt(root, "epoch", path);
  state.step = ReadInt(root, "step", path);
  state.rng_state = ReadString(root, "rng_state", path);
  state.config_yaml = ReadString(root, "config_yaml", path);
  return state;
}

std::string ReadCheckpointConfig(const std::string& path) {
  torch::serialize::InputArchive root;
  LoadArchive(path, &root);
  return ReadString(root, "config_yaml", path);
}

Critic LoadCriticForInference(const std::string& path, CriticOptions* options_out) {
  CriticOptions options;
  {
    torch::serialize::InputArchive root;
    LoadArchive(path, &root);
    ReadOptions(YAML::Load(ReadString(root, "critic_options_yaml", path)), path + ": critic_options_yaml:", &options);
  }
  Critic critic(options);
  LoadCheckpoint(path, critic, nullptr);
  critic->eval();
  if (options_out) *options_out = options;
  return critic;
}

}  // namespace ppc

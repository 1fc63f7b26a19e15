#include "core/model/checkpoint.h"

#include <ATen/CPUGeneratorImpl.h>
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <vector>

#include "core/geometry/patch_geometry.h"  // IsColourMatchMode
#include "core/util/config.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "core/util/logging.h"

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
torch::serialize::InputArchive OpenArchive(const std::string& path) {
  if (!std::filesystem::exists(path)) throw IoError(path + ": no such checkpoint");
  CheckInputFile(path, "a checkpoint (.pt) of ppc_train");
  torch::serialize::InputArchive root;
  try {
    root.load_from(path);
  } catch (const c10::Error& e) {
    throw IoError(path + ": truncated or corrupt checkpoint file (not a complete libtorch archive: " +
                  std::string(e.what_without_backtrace()).substr(0, 200) + ")");
  }
  return root;
}

CriticOptions ReadModelOptions(torch::serialize::InputArchive& root, const std::string& path) {
  CriticOptions options;
  ReadOptions(YAML::Load(ReadString(root, "critic_options_yaml", path)), path + ": critic_options_yaml:", &options);
  return options;
}

void CheckFits(const PatchGeometry& patch, const CriticOptions& model, const std::string& where) {
  if (patch.input_size != model.input_size || patch.render_size != model.RenderSize() ||
      patch.render_supersample != model.render_supersample) {
    throw IoError(
        fmt::format("{}: patch geometry (input {} px, render {} px x{}) does not fit the model options "
                    "(input {} px, render {} px x{})",
                    where, patch.input_size, patch.render_size, patch.render_supersample, model.input_size,
                    model.RenderSize(), model.render_supersample));
  }
}

// The `sample` section of the checkpoint's config_yaml (its training's SampleOptions) when it is a
// map, else a null node (no config, no section); a config that is not YAML gives a null node and,
// with `parse_error`, the parser's message there.
YAML::Node ReadConfigSample(torch::serialize::InputArchive& root, std::string* parse_error = nullptr) {
  c10::IValue config;
  if (!root.try_read("config_yaml", config) || !config.isString() || config.toStringRef().empty()) return {};
  try {
    const YAML::Node node = YAML::Load(config.toStringRef());
    const YAML::Node sample = node.IsMap() ? node["sample"] : YAML::Node();
    return sample && sample.IsMap() ? sample : YAML::Node();  // a missing key is an invalid node: test it first
  } catch (const YAML::Exception& e) {
    if (parse_error != nullptr) *parse_error = e.what();
    return {};
  }
}

// The checkpoint's patch geometry: its record, or for a checkpoint written before the record the
// geometry its config_yaml trained with (a warning); `zoom_scale` / `reference_size` replace both.
PatchGeometry ReadPatch(torch::serialize::InputArchive& root,
                        const std::string& path,
                        const CriticOptions& model,
                        std::optional<double> zoom_scale = std::nullopt,
                        std::optional<int> reference_size = std::nullopt) {
  c10::IValue record;
  PatchGeometry patch = model.Patches(1.2, 512);
  if (root.try_read("patch_geometry_yaml", record) && record.isString()) {
    ReadOptions(YAML::Load(record.toStringRef()), path + ": patch_geometry_yaml:", &patch);
    CheckFits(patch, model, path);
  } else {
    const YAML::Node sample = ReadConfigSample(root);
    const bool from_config = sample && sample["zoom_scale"] && sample["reference_patch"];
    if (!from_config && !(zoom_scale && reference_size)) {
      throw IoError(path +
                    ": checkpoint has no patch geometry record (written before it existed) and its config_yaml "
                    "has no sample.zoom_scale and sample.reference_patch, so the patches it was trained on are "
                    "unknown; convert it with `ppc_eval upgrade-critic --in " +
                    path + " --out NEW.pt --zoom-scale Z --reference-size N` (the values it was trained with)");
    }
    if (from_config) {
      patch.zoom_scale = sample["zoom_scale"].as<double>();
      patch.reference_size = sample["reference_patch"].as<int>();
    }
    if (!zoom_scale && !reference_size) {
      PPC_LOG_WARN(
          "{}: a checkpoint without the patch geometry record (written before it existed): its geometry is "
          "taken from its config_yaml (zoom scale {}, reference patch {} px, input {} px, render {} px x{}); "
          "`ppc_eval upgrade-critic --in {} --out NEW.pt` writes the record",
          path, patch.zoom_scale, patch.reference_size, patch.input_size, patch.render_size, patch.render_supersample,
          path);
    }
  }
  if (zoom_scale) patch.zoom_scale = *zoom_scale;
  if (reference_size) patch.reference_size = *reference_size;
  try {
    patch.Check();
  } catch (const std::invalid_argument& e) {
    throw IoError(path + ": patch geometry: " + e.what());
  }
  return patch;
}

// Loads one module's weights; Module::load adopts the stored shapes silently, so they are compared
// to the critic's own.
void LoadModule(torch::serialize::InputArchive& archive, const std::string& path, Critic& critic) {
  std::vector<std::vector<int64_t>> shapes;
  for (const auto& p : critic->named_parameters()) shapes.push_back(p.value().sizes().vec());
  critic->load(archive);
  size_t i = 0;
  for (const auto& p : critic->named_parameters()) {
    if (p.value().sizes().vec() != shapes[i++])
      throw IoError(path + ": checkpoint parameter " + p.key() +
                    " has another shape than this critic's; was it trained with other model options?");
  }
}

// libtorch's Optimizer::save keys the state by each parameter's tensor address, so that the same
// state gave other bytes in every process (the keys, and with them the order of the records). The
// Adam state is written under "optimizer_by_index" instead: the state of parameter j of group g as
// "state_g_j". Same state, same bytes; libtorch's "optimizer" record of checkpoints written before is
// still read. The options (lr, betas, ...) are the run's config's, as with libtorch's record.
constexpr const char* kAdamByIndex = "optimizer_by_index";

std::string StateKey(const torch::Tensor& param) { return c10::guts::to_string(param.unsafeGetTensorImpl()); }

void SaveAdamByIndex(const torch::optim::Adam& adam, torch::serialize::OutputArchive* out) {
  const auto& groups = adam.param_groups();
  out->write("groups", c10::IValue(static_cast<int64_t>(groups.size())));
  for (size_t g = 0; g < groups.size(); ++g) {
    const std::vector<torch::Tensor>& params = groups[g].params();
    for (size_t j = 0; j < params.size(); ++j) {
      const auto it = adam.state().find(StateKey(params[j]));
      if (it == adam.state().end()) continue;  // a parameter without a step yet
      torch::serialize::OutputArchive state;
      it->second->serialize(state);
      out->write(fmt::format("state_{}_{}", g, j), state);
    }
  }
}

void LoadAdamByIndex(torch::serialize::InputArchive& in, const std::string& path, torch::optim::Adam* adam) {
  auto& groups = adam->param_groups();
  c10::IValue count;
  if (!in.try_read("groups", count) || !count.isInt() || count.toInt() != static_cast<int64_t>(groups.size()))
    throw IoError(path + ": the optimiser state has another number of parameter groups than this run's");
  adam->state().clear();
  for (size_t g = 0; g < groups.size(); ++g) {
    const std::vector<torch::Tensor>& params = groups[g].params();
    for (size_t j = 0; j < params.size(); ++j) {
      torch::serialize::InputArchive archive;
      if (!in.try_read(fmt::format("state_{}_{}", g, j), archive)) continue;
      auto state = std::make_unique<torch::optim::AdamParamState>();
      state->serialize(archive);
      if (state->exp_avg().sizes() != params[j].sizes())
        throw IoError(fmt::format("{}: the optimiser state of parameter {} of group {} has another shape", path, j, g));
      adam->state()[StateKey(params[j])] = std::move(state);
    }
  }
}

bool HasOptimizerState(torch::serialize::InputArchive& root) {
  torch::serialize::InputArchive probe;
  return root.try_read(kAdamByIndex, probe) || root.try_read("optimizer", probe);
}

// Loads weights (and optionally the average and the optimiser) from the opened archive.
CheckpointState LoadState(torch::serialize::InputArchive& root,
                          const std::string& path,
                          Critic& critic,
                          torch::optim::Optimizer* optimizer,
                          Critic* averaged) {
  try {
    torch::serialize::InputArchive model_archive;
    root.read("model", model_archive);
    LoadModule(model_archive, path, critic);
    if (averaged) {
      torch::serialize::InputArchive averaged_archive;
      if (!root.try_read("model_average", averaged_archive))
        throw IoError(path + ": checkpoint has no 'model_average' (was it trained with train.weight_average = 0?)");
      (*averaged)->load(averaged_archive);
    }
    if (optimizer) {
      torch::serialize::InputArchive optimizer_archive;
      auto* adam = dynamic_cast<torch::optim::Adam*>(optimizer);
      if (adam && root.try_read(kAdamByIndex, optimizer_archive)) {
        LoadAdamByIndex(optimizer_archive, path, adam);
      } else {
        root.read("optimizer", optimizer_archive);  // libtorch's own record (checkpoints before)
        optimizer->load(optimizer_archive);
      }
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

}  // namespace

void SaveCheckpoint(const std::string& path,
                    Critic& critic,
                    torch::optim::Optimizer* optimizer,
                    const CheckpointState& state,
                    Critic* averaged) {
  state.patch.Check();
  CheckFits(state.patch, critic->options(), path + ": SaveCheckpoint");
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
    if (const auto* adam = dynamic_cast<const torch::optim::Adam*>(optimizer)) {
      SaveAdamByIndex(*adam, &optimizer_archive);
      root.write(kAdamByIndex, optimizer_archive);
    } else {
      optimizer->save(optimizer_archive);
      root.write("optimizer", optimizer_archive);
    }
  }
  root.write("epoch", c10::IValue(state.epoch));
  root.write("step", c10::IValue(state.step));
  root.write("rng_state", c10::IValue(state.rng_state));
  root.write("config_yaml", c10::IValue(state.config_yaml));
  root.write("critic_options_yaml", c10::IValue(YAML::Dump(OptionsToYaml(critic->options()))));
  root.write("patch_geometry_yaml", c10::IValue(YAML::Dump(OptionsToYaml(state.patch))));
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
  torch::serialize::InputArchive root = OpenArchive(path);
  CheckpointState state = LoadState(root, path, critic, optimizer, averaged);
  state.patch = ReadPatch(root, path, ReadModelOptions(root, path));  // as trained; the caller compares
  return state;
}

std::string ReadCheckpointConfig(const std::string& path) {
  torch::serialize::InputArchive root = OpenArchive(path);
  return ReadString(root, "config_yaml", path);
}

namespace {

// The contract of a checkpoint: model options, patch geometry and the colour matching it was
// trained with (sample.colour_match of config_yaml; "off" without one).
CriticContract ReadContract(torch::serialize::InputArchive& root, const std::string& path) {
  CriticContract contract;
  contract.model = ReadModelOptions(root, path);
  contract.patch = ReadPatch(root, path, contract.model);
  std::string parse_error;
  const YAML::Node sample = ReadConfigSample(root, &parse_error);
  if (!parse_error.empty()) throw IoError(path + ": config_yaml: " + parse_error);
  if (sample && sample["colour_match"]) {
    contract.colour_match = sample["colour_match"].as<std::string>();
    if (!IsColourMatchMode(contract.colour_match))
      throw IoError(path + ": config_yaml: sample.colour_match '" + contract.colour_match + "': off, gain or affine");
  }
  return contract;
}

}  // namespace

CriticContract ReadCriticContract(const std::string& path) {
  torch::serialize::InputArchive root = OpenArchive(path);
  return ReadContract(root, path);
}

namespace {

// The weights a checkpoint is used with (the moving average if it has one) into `critic`.
void LoadUsedWeights(torch::serialize::InputArchive& root, const std::string& path, Critic& critic) {
  try {
    torch::serialize::InputArchive weights;
    if (!root.try_read("model_average", weights)) root.read("model", weights);
    LoadModule(weights, path, critic);
  } catch (const c10::Error& e) {
    throw IoError(path + ": checkpoint does not fit this critic (" + e.what_without_backtrace() +
                  "); was it trained with other model options?");
  }
}

}  // namespace

CriticContract LoadCriticWeights(const std::string& path, Critic& critic) {
  torch::serialize::InputArchive root = OpenArchive(path);
  const CriticContract contract = ReadContract(root, path);
  LoadUsedWeights(root, path, critic);
  return contract;
}

Critic LoadCriticForInference(const std::string& path, CriticContract* contract_out) {
  torch::serialize::InputArchive root = OpenArchive(path);
  const CriticContract contract = ReadContract(root, path);
  Critic critic(contract.model);
  LoadUsedWeights(root, path, critic);
  critic->eval();
  if (contract_out) *contract_out = contract;
  return critic;
}

CriticContract UpgradeCheckpoint(const std::string& in,
                                 const std::string& out,
                                 std::optional<double> zoom_scale,
                                 std::optional<int> reference_size) {
  torch::serialize::InputArchive root = OpenArchive(in);
  if (HasOptimizerState(root)) {
    throw IoError(in +
                  ": holds an optimiser state (a last.pt); upgrade the run's critic.pt, or resume the run with "
                  "the current ppc_train, which rewrites last.pt with the patch geometry record");
  }
  CriticContract contract;
  contract.model = ReadModelOptions(root, in);
  contract.patch = ReadPatch(root, in, contract.model, zoom_scale, reference_size);
  Critic critic(contract.model);
  CheckpointState state = LoadState(root, in, critic, nullptr, nullptr);
  state.patch = contract.patch;
  SaveCheckpoint(out, critic, nullptr, state);
  return contract;
}

}  // namespace ppc

// Checkpoints written before the patch geometry record (tests/model/data/critic_v0.pt, made by the
// checkpoint code of main ac21b16: a tiny critic, input 64 px, render 16 px x2, trained config
// sample.zoom_scale 1.1 and sample.reference_patch 256) load with their geometry taken from the
// config and a warning; `UpgradeCheckpoint` adds the record; one without the config keys fails
// saying how to convert.
#include "core/model/checkpoint.h"
#include "core/util/config.h"
#include "core/util/errors.h"
#include "tests/support/log_capture.h"
#include "tests/support/temp_dir.h"

// glog (pulled in by libtorch) defines CHECK; Catch2's must win in tests.
#undef CHECK
#include <catch2/catch.hpp>

namespace ppc {
namespace {

std::string OldCheckpoint() { return testing::SourceDir() + "/tests/model/data/critic_v0.pt"; }

// The warnings logged while `f` runs.
template <typename F>
std::string Warnings(F&& f) {
  testing::LogCapture capture;
  f();
  return capture.text();
}

// The old critic's estimate on a fixed pair, as the code that wrote it computed it (10.0273771).
double Estimate(Critic& critic) {
  torch::NoGradGuard no_grad;
  const torch::Tensor x = torch::linspace(0, 1, 3 * 64 * 64).reshape({1, 3, 64, 64});
  return critic->EstimateError(x, x.flip({3})).item<double>();
}

void CheckOldGeometry(const CriticContract& c) {
  CHECK(c.model.input_size == 64);
  CHECK(c.model.width == 0.0625);
  CHECK(c.patch.zoom_scale == 1.1);
  CHECK(c.patch.reference_size == 256);
  CHECK(c.patch.input_size == 64);
  CHECK(c.patch.render_size == 16);
  CHECK(c.patch.render_supersample == 2);
}

TEST_CASE("CheckpointCompat.OldCheckpointLoadsWithItsConfigsGeometry", "[model]") {
  CriticContract contract;
  Critic critic{nullptr};
  const std::string warnings = Warnings([&] { critic = LoadCriticForInference(OldCheckpoint(), &contract); });
  CHECK_THAT(warnings, Catch::Contains("without the patch geometry record") && Catch::Contains("upgrade-critic"));
  CheckOldGeometry(contract);
  CHECK(Estimate(critic) == Approx(10.0273771).epsilon(1e-6));
}

TEST_CASE("CheckpointCompat.UpgradeWritesTheRecord", "[model]") {
  testing::TempDir dir;
  const CriticContract written = UpgradeCheckpoint(OldCheckpoint(), dir.File("critic.pt"));
  CheckOldGeometry(written);
  CriticContract contract;
  Critic critic{nullptr};
  const std::string warnings = Warnings([&] { critic = LoadCriticForInference(dir.File("critic.pt"), &contract); });
  CHECK(warnings.find("patch geometry record") == std::string::npos);
  CheckOldGeometry(contract);
  CHECK(Estimate(critic) == Approx(10.0273771).epsilon(1e-6));
  // The flags replace the config's values.
  const CriticContract other = UpgradeCheckpoint(OldCheckpoint(), dir.File("other.pt"), 1.3, 128);
  CHECK(other.patch.zoom_scale == 1.3);
  CHECK(ReadCriticContract(dir.File("other.pt")).patch.reference_size == 128);
  // A checkpoint with an optimiser state (a last.pt) is not rewritten.
  torch::optim::Adam adam(critic->parameters(), torch::optim::AdamOptions(1e-3));
  CheckpointState state;
  state.patch = contract.patch;
  SaveCheckpoint(dir.File("last.pt"), critic, &adam, state);
  REQUIRE_THROWS_WITH(UpgradeCheckpoint(dir.File("last.pt"), dir.File("x.pt")), Catch::Contains("optimiser state"));
}

TEST_CASE("CheckpointCompat.NoGeometryAnywhereSaysHowToConvert", "[model]") {
  testing::TempDir dir;
  CriticOptions o;
  o.input_size = 64;
  o.width = 0.0625;
  o.fc_hidden = 4;
  Critic critic(o);
  // The old layout, with a config that does not name the geometry.
  torch::serialize::OutputArchive root, model;
  critic->save(model);
  root.write("model", model);
  root.write("epoch", c10::IValue(int64_t{1}));
  root.write("step", c10::IValue(int64_t{1}));
  root.write("rng_state", c10::IValue(std::string()));
  root.write("config_yaml", c10::IValue(std::string("train: {epochs: 1}")));
  root.write("critic_options_yaml", c10::IValue(YAML::Dump(OptionsToYaml(o))));
  root.save_to(dir.File("bare.pt"));
  REQUIRE_THROWS_WITH(ReadCriticContract(dir.File("bare.pt")), Catch::Contains("bare.pt") &&
                                                                   Catch::Contains("ppc_eval upgrade-critic") &&
                                                                   Catch::Contains("--zoom-scale"));
  REQUIRE_THROWS_AS(LoadCriticForInference(dir.File("bare.pt")), IoError);
  // Given the geometry, it converts.
  const CriticContract c = UpgradeCheckpoint(dir.File("bare.pt"), dir.File("fixed.pt"), 1.2, 512);
  CHECK(ReadCriticContract(dir.File("fixed.pt")).patch == c.patch);
  CHECK(c.patch.render_size == 32);
}

TEST_CASE("CheckpointCompat.SaveRefusesAGeometryThatDoesNotFit", "[model]") {
  testing::TempDir dir;
  CriticOptions o;
  o.input_size = 64;
  o.width = 0.0625;
  o.fc_hidden = 4;
  Critic critic(o);
  CheckpointState state;  // the default geometry: 512 px input
  REQUIRE_THROWS_WITH(SaveCheckpoint(dir.File("c.pt"), critic, nullptr, state), Catch::Contains("does not fit"));
}

}  // namespace
}  // namespace ppc

#include "core/model/weights.h"

#include <cstdlib>
#include <filesystem>

#include "core/model/checkpoint.h"
#include "core/util/config.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "tests/support/temp_dir.h"

// glog (pulled in by libtorch) defines CHECK; Catch2's must win in tests.
#undef CHECK
#include <catch2/catch.hpp>

namespace ppc {
namespace {

CriticOptions WidthOneOptions() {
  CriticOptions o;
  o.input_size = 64;
  o.fc_hidden = 8;
  return o;
}

// A FlowNet2-S-shaped state dict: the encoder's own names and shapes, random values, plus the
// decoder levels the critic does not use.
NamedTensors FlowNet2SLikeTensors(Critic& critic) {
  NamedTensors t;
  for (const auto& item : critic->FlowNetParameters()) t.emplace_back(item.key(), torch::randn(item.value().sizes()));
  t.emplace_back("deconv3.0.weight", torch::randn({770, 128, 4, 4}));
  t.emplace_back("predict_flow2.weight", torch::randn({2, 194, 3, 3}));
  return t;
}

TEST_CASE("Weights.ImportNominal", "[model]") {
  torch::manual_seed(5);
  testing::TempDir dir;
  Critic critic(WidthOneOptions());
  const NamedTensors tensors = FlowNet2SLikeTensors(critic);
  WriteWeightFile(tensors, dir.File("w.ppcw"));
  const NamedTensors back = ReadWeightFile(dir.File("w.ppcw"));
  REQUIRE(back.size() == tensors.size());
  CHECK(back[3].first == tensors[3].first);
  CHECK(torch::equal(back[3].second, tensors[3].second));
  const WeightImportStats stats = ImportFlowNet2SWeights(dir.File("w.ppcw"), critic);
  CHECK(stats.loaded == 30);
  CHECK(stats.ignored.size() == 2);
  const auto p = critic->FlowNetParameters();
  for (const auto& [name, t] : tensors)
    if (p.contains(name)) CHECK(torch::equal(p[name], t));
}

TEST_CASE("Weights.ReportsMissingUnexpectedAndMismatched", "[model]") {
  torch::manual_seed(6);
  testing::TempDir dir;
  Critic critic(WidthOneOptions());
  const torch::Tensor before = critic->FlowNetParameters()["conv3.0.weight"].clone();
  NamedTensors t = FlowNet2SLikeTensors(critic);
  for (auto& [name, tensor] : t)
    if (name == "conv1.0.weight") tensor = torch::randn({64, 6, 5, 5});
  t.erase(std::find_if(t.begin(), t.end(), [](const auto& e) { return e.first == "conv2.0.bias"; }));
  t.emplace_back("fc_extra.weight", torch::randn({3}));
  WriteWeightFile(t, dir.File("bad.ppcw"));
  REQUIRE_THROWS_AS(ImportFlowNet2SWeights(dir.File("bad.ppcw"), critic), IoError);
  REQUIRE_THROWS_WITH(ImportFlowNet2SWeights(dir.File("bad.ppcw"), critic),
                      Catch::Contains("missing: conv2.0.bias;") && Catch::Contains("unexpected: fc_extra.weight;") &&
                          Catch::Contains("shape mismatch: conv1.0.weight (file [64, 6, 5, 5], model [64, 6, 7, 7])"));
  // Nothing was copied.
  CHECK(torch::equal(critic->FlowNetParameters()["conv3.0.weight"], before));
  // A narrow critic cannot take pretrained weights, and says why.
  CriticOptions narrow = WidthOneOptions();
  narrow.width = 0.5;
  Critic small(narrow);
  WriteWeightFile(FlowNet2SLikeTensors(critic), dir.File("good.ppcw"));
  REQUIRE_THROWS_WITH(ImportFlowNet2SWeights(dir.File("good.ppcw"), small),
                      Catch::Contains("pretrained weights need width 1.0"));
  WriteFileAtomic(dir.File("junk.ppcw"), "PPCW0001\x05");
  REQUIRE_THROWS_WITH(ReadWeightFile(dir.File("junk.ppcw")), Catch::Contains("truncated"));
}

TEST_CASE("Checkpoint.RoundTripWithOptimizer", "[model]") {
  torch::manual_seed(7);
  testing::TempDir dir;
  CriticOptions o;
  o.input_size = 64;
  o.width = 0.25;
  o.fc_hidden = 8;
  Critic a(o);
  torch::optim::Adam adam_a(a->parameters(), torch::optim::AdamOptions(1e-3).weight_decay(5e-4));
  const CriticOutput out = a->forward(torch::rand({2, 3, 64, 64}), torch::rand({2, 3, 64, 64}));
  out.error_px.sum().backward();
  adam_a.step();
  CheckpointState state{3, 42, "rng text", "train: {epochs: 3}\n", o.Patches(1.1, 256)};
  SaveCheckpoint(dir.File("ck/last.pt"), a, &adam_a, state);
  CHECK(std::distance(std::filesystem::directory_iterator(dir.File("ck")), {}) == 1);  // no temp left
  const torch::Tensor after_save = torch::rand({4});

  Critic b(o);
  torch::optim::Adam adam_b(b->parameters(), torch::optim::AdamOptions(1e-3).weight_decay(5e-4));
  const CheckpointState s = LoadCheckpoint(dir.File("ck/last.pt"), b, &adam_b);
  CHECK(s.epoch == 3);
  CHECK(s.step == 42);
  CHECK(s.rng_state == "rng text");
  CHECK(s.config_yaml == state.config_yaml);
  CHECK(torch::equal(torch::rand({4}), after_save));  // torch's generator restored
  const auto pa = a->named_parameters(), pb = b->named_parameters();
  for (const auto& item : pa) CHECK(torch::equal(item.value(), pb[item.key()]));
  // Equal optimiser state: one more identical step keeps the weights identical.
  for (auto* m : {&a, &b}) {
    (*m)->eval();
    (*m)->zero_grad();
    const CriticOutput o2 = (*m)->forward(torch::ones({2, 3, 64, 64}) * 0.5, torch::zeros({2, 3, 64, 64}));
    o2.error_px.sum().backward();
  }
  adam_a.step();
  adam_b.step();
  for (const auto& item : a->named_parameters())
    CHECK(torch::allclose(item.value(), b->named_parameters()[item.key()]));

  CHECK(s.patch == state.patch);
  CriticContract got;
  Critic c = LoadCriticForInference(dir.File("ck/last.pt"), &got);
  CHECK(got.model.width == 0.25);
  CHECK(got.patch.zoom_scale == 1.1);
  CHECK(got.patch.reference_size == 256);
  CHECK(got.patch.input_size == 64);
  CHECK(got.patch.render_size == 32);
  CHECK(ReadCriticContract(dir.File("ck/last.pt")).patch == state.patch);
  CHECK_FALSE(c->is_training());
  REQUIRE_THROWS_WITH(LoadCheckpoint(dir.File("nope.pt"), b, nullptr), Catch::Contains("no such checkpoint"));
  CriticOptions other = o;
  other.fc_hidden = 9;
  Critic d(other);
  REQUIRE_THROWS_AS(LoadCheckpoint(dir.File("ck/last.pt"), d, nullptr), IoError);
}

// Two runs that reach the same state write the same bytes (libtorch keyed the optimiser state by
// tensor address, so last.pt differed between two runs of one seed), and a checkpoint with
// libtorch's own optimiser record, as ppc wrote them before, still resumes.
TEST_CASE("Checkpoint.SameStateSameBytesAndTheOldOptimiserRecord", "[model]") {
  testing::TempDir dir;
  CriticOptions o;
  o.input_size = 64;
  o.width = 0.25;
  o.fc_hidden = 8;
  const CheckpointState state{1, 1, "rng", "train: {epochs: 1}\n", o.Patches(1.2, 512)};
  const auto train_and_save = [&](const std::string& path, Critic* critic) {
    torch::manual_seed(11);
    *critic = Critic(o);
    auto adam = std::make_unique<torch::optim::Adam>((*critic)->parameters(),
                                                     torch::optim::AdamOptions(1e-3).weight_decay(5e-4));
    const CriticOutput out = (*critic)->forward(torch::rand({2, 3, 64, 64}), torch::rand({2, 3, 64, 64}));
    out.error_px.sum().backward();
    adam->step();
    torch::manual_seed(12);  // the generator state saved with the checkpoint
    SaveCheckpoint(path, *critic, adam.get(), state);
    return adam;
  };
  Critic a(o), b(o);
  const auto adam_a_ptr = train_and_save(dir.File("a/last.pt"), &a);
  const auto adam_b_ptr = train_and_save(dir.File("b/last.pt"), &b);
  torch::optim::Adam& adam_a = *adam_a_ptr;
  CHECK(ReadFile(dir.File("a/last.pt")) == ReadFile(dir.File("b/last.pt")));

  // The old record: libtorch's Optimizer::save under "optimizer", beside the same fields.
  torch::serialize::OutputArchive root, model, optimizer;
  a->save(model);
  root.write("model", model);
  adam_a.save(optimizer);
  root.write("optimizer", optimizer);
  root.write("epoch", c10::IValue(int64_t{1}));
  root.write("step", c10::IValue(int64_t{1}));
  root.write("rng_state", c10::IValue(std::string("rng")));
  root.write("config_yaml", c10::IValue(state.config_yaml));
  root.write("critic_options_yaml", c10::IValue(YAML::Dump(OptionsToYaml(o))));
  root.write("patch_geometry_yaml", c10::IValue(YAML::Dump(OptionsToYaml(state.patch))));
  root.save_to(dir.File("old.pt"));
  for (const std::string name : {"a/last.pt", "old.pt"}) {
    Critic c(o);
    torch::optim::Adam adam_c(c->parameters(), torch::optim::AdamOptions(5.0));
    LoadCheckpoint(dir.File(name), c, &adam_c);
    INFO(name);
    // The options are the run's (its config's), not the checkpoint's: as libtorch's own record did.
    CHECK(static_cast<torch::optim::AdamOptions&>(adam_c.param_groups()[0].options()).lr() == 5.0);
    const auto pa = a->parameters(), pc = c->parameters();
    REQUIRE(adam_c.state().size() == adam_a.state().size());
    int with_state = 0;
    for (size_t i = 0; i < pa.size(); ++i) {  // the seg head has no gradient from error_px: no state
      const auto ia = adam_a.state().find(c10::guts::to_string(pa[i].unsafeGetTensorImpl()));
      const auto ic = adam_c.state().find(c10::guts::to_string(pc[i].unsafeGetTensorImpl()));
      REQUIRE((ia == adam_a.state().end()) == (ic == adam_c.state().end()));
      if (ia == adam_a.state().end()) continue;
      ++with_state;
      const auto& sa = static_cast<torch::optim::AdamParamState&>(*ia->second);
      const auto& sc = static_cast<torch::optim::AdamParamState&>(*ic->second);
      CHECK(sa.step() == sc.step());
      CHECK(torch::equal(sa.exp_avg(), sc.exp_avg()));
      CHECK(torch::equal(sa.exp_avg_sq(), sc.exp_avg_sq()));
    }
    CHECK(with_state > 10);
  }
  // A critic of other options is refused, naming the path.
  CriticOptions wider = o;
  wider.fc_hidden = 9;
  Critic w(wider);
  torch::optim::Adam adam_w(w->parameters());
  REQUIRE_THROWS_AS(LoadCheckpoint(dir.File("a/last.pt"), w, &adam_w), IoError);
}

TEST_CASE("Weights.PythonConverterOutputLoads", "[model]") {
  // tools/convert_flownet2s.py on a FlowNet2-S-shaped checkpoint it writes itself.
  testing::TempDir dir;
  const std::string tool = "/usr/bin/python3 " + testing::SourceDir() + "/tools/convert_flownet2s.py";
  REQUIRE(std::system((tool + " --synthetic-checkpoint " + dir.File("fn.pth")).c_str()) == 0);
  REQUIRE(std::system((tool + " " + dir.File("fn.pth") + " " + dir.File("fn.ppcw")).c_str()) == 0);
  Critic critic(WidthOneOptions());
  const WeightImportStats stats = ImportFlowNet2SWeights(dir.File("fn.ppcw"), critic);
  CHECK(stats.loaded == 30);
  CHECK(stats.ignored.size() == 12);  // deconv3, deconv2, predict_flow4/3/2, two upsamplings
  const NamedTensors file = ReadWeightFile(dir.File("fn.ppcw"));
  CHECK(file.size() == 42);
  for (const auto& [name, t] : file)
    if (name == "conv6_1.0.weight") CHECK(torch::equal(critic->FlowNetParameters()[name], t));
}

}  // namespace
}  // namespace ppc

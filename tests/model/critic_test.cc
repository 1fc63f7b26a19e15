#include "core/model/critic.h"

#include "core/util/config.h"
#include "tests/support/temp_dir.h"

// glog (pulled in by libtorch) defines CHECK; Catch2's must win in tests.
#undef CHECK
#include <catch2/catch.hpp>

namespace ppc {
namespace {

CriticOptions SmallOptions(Backbone backbone) {
  CriticOptions o;
  o.backbone = backbone;
  o.input_size = 128;
  o.width = 0.25;
  o.fc_hidden = 32;
  return o;
}

TEST_CASE("Critic.FlowNet2SNamesAndShapesAtWidthOne", "[model]") {
  CriticOptions o;
  o.input_size = 64;
  o.fc_hidden = 8;
  Critic critic(o);
  const auto p = critic->FlowNetParameters();
  CHECK(p.size() == 30);  // 10 convs x 2 + 2 deconvs x 2 + 2 predict_flow x 2 + 2 upsamplings
  CHECK(p["conv1.0.weight"].sizes() == at::IntArrayRef({64, 6, 7, 7}));
  CHECK(p["conv2.0.weight"].sizes() == at::IntArrayRef({128, 64, 5, 5}));
  CHECK(p["conv3_1.0.bias"].sizes() == at::IntArrayRef({256}));
  CHECK(p["conv6_1.0.weight"].sizes() == at::IntArrayRef({1024, 1024, 3, 3}));
  CHECK(p["deconv5.0.weight"].sizes() == at::IntArrayRef({1024, 512, 4, 4}));
  CHECK(p["deconv4.0.weight"].sizes() == at::IntArrayRef({1026, 256, 4, 4}));
  CHECK(p["predict_flow5.weight"].sizes() == at::IntArrayRef({2, 1026, 3, 3}));
  CHECK(p["upsampled_flow5_to_4.weight"].sizes() == at::IntArrayRef({2, 2, 4, 4}));
  CHECK_FALSE(p.contains("upsampled_flow5_to_4.bias"));
  // The segmentation head reads the 770-channel level-4 concatenation, beside predict_flow4.
  const auto all = critic->named_parameters();
  CHECK(all["seg_head.weight"].sizes() == at::IntArrayRef({1, 770, 3, 3}));
  CHECK(all["fc1.weight"].sizes() == at::IntArrayRef({8, 1024}));  // conv6_1 at 1x1 for S = 64
}

TEST_CASE("Critic.OutputShapesAndNonNegative", "[model]") {
  torch::manual_seed(1);
  for (const Backbone backbone : {Backbone::kFlowNetS, Backbone::kResNet18}) {
    Critic critic(SmallOptions(backbone));
    critic->eval();
    const torch::Tensor obs = torch::rand({3, 3, 128, 128});
    const torch::Tensor rend = torch::rand({3, 3, 128, 128});
    const CriticOutput out = critic->forward(obs, rend);
    CHECK(out.error_px.sizes() == at::IntArrayRef({3}));
    CHECK(out.seg_logits.sizes() == at::IntArrayRef({3, 1, 8, 8}));
    CHECK(out.error_px.min().item<float>() >= 0.0f);
    CHECK(torch::isfinite(out.error_px).all().item<bool>());
    CHECK((critic->EstimateError(obs, rend) - out.error_px).abs().max().item<float>() < 1e-5f);
  }
}

TEST_CASE("Critic.HeadLevelsAndMismatchHead", "[model]") {
  // head_level 4 / 5: the FC head reads conv4_1 (S/16) or conv5_1 (S/32); inference stops there and
  // gives what the full forward gives. The mismatch head sits beside the seg head.
  torch::manual_seed(2);
  const torch::Tensor obs = torch::rand({2, 3, 128, 128}), rend = torch::rand({2, 3, 128, 128});
  for (int level : {4, 5}) {
    CriticOptions o = SmallOptions(Backbone::kFlowNetS);
    o.head_level = level;
    o.mismatch_head = true;
    Critic critic(o);
    critic->eval();
    const int side = 128 >> level;
    const auto p = critic->named_parameters();
    CHECK(p["fc1.weight"].size(1) == ScaledChannels(512, o.width) * side * side);
    const CriticOutput out = critic->forward(obs, rend);
    CHECK(out.mismatch_logits.sizes() == at::IntArrayRef({2, 1, 8, 8}));
    CHECK((critic->EstimateError(obs, rend) - out.error_px).abs().max().item<float>() < 1e-5f);
  }
  CriticOptions bad = SmallOptions(Backbone::kResNet18);
  bad.head_level = 4;
  REQUIRE_THROWS_WITH(bad.Check(), Catch::Contains("flownets backbone"));
}

TEST_CASE("Critic.NormalisationRemovesThePairMean", "[model]") {
  const torch::Tensor obs = torch::rand({2, 3, 64, 64});
  const torch::Tensor rend = torch::rand({2, 3, 64, 64});
  const torch::Tensor x = NormalizeCriticInput(obs, rend);
  REQUIRE(x.sizes() == at::IntArrayRef({2, 6, 64, 64}));
  const torch::Tensor pair_mean = x.slice(1, 0, 3).mean({2, 3}) + x.slice(1, 3, 6).mean({2, 3});
  CHECK(pair_mean.abs().max().item<float>() < 1e-5f);
  // A global brightness offset of both patches does not change the input.
  const torch::Tensor shifted = NormalizeCriticInput(obs + 0.1, rend + 0.1);
  CHECK((shifted - x).abs().max().item<float>() < 1e-5f);
  CHECK((x.slice(1, 0, 3) - x.slice(1, 3, 6) - (obs - rend)).abs().max().item<float>() < 1e-5f);
}

TEST_CASE("Critic.RejectsBadShapesAndOptions", "[model]") {
  Critic critic(SmallOptions(Backbone::kFlowNetS));
  REQUIRE_THROWS_WITH(critic->forward(torch::rand({1, 3, 64, 64}), torch::rand({1, 3, 64, 64})),
                      Catch::Contains("must be 128 px square"));
  CriticOptions bad = SmallOptions(Backbone::kFlowNetS);
  bad.input_size = 100;
  REQUIRE_THROWS_WITH(bad.Check(), Catch::Contains("multiple of 64"));
}

TEST_CASE("Critic.OptionsFromYaml", "[model]") {
  CriticOptions o;
  ReadOptions(YAML::Load("{backbone: resnet18, input_size: 256, width: 0.5, fc_hidden: 64, dropout: 0.1}"),
              "test:", &o);
  CHECK(o.backbone == Backbone::kResNet18);
  CHECK(o.input_size == 256);
  CHECK(o.width == 0.5);
  REQUIRE_THROWS_WITH(ReadOptions(YAML::Load("{dropout: 1.5}"), "test:", &o), Catch::Contains("dropout"));
  // An unknown backbone: the key and the choices, as written back to resolved configs and checkpoints.
  REQUIRE_THROWS_AS(ReadOptions(YAML::Load("{backbone: vgg}"), "test:", &o), ConfigError);
  REQUIRE_THROWS_WITH(ReadOptions(YAML::Load("{backbone: vgg}"), "test:", &o),
                      Catch::Contains("test: backbone: expected one of flownets, resnet18, got 'vgg'"));
  CHECK(YAML::Dump(OptionsToYaml(o)).find("backbone: resnet18") != std::string::npos);
}

TEST_CASE("Critic.BothLossesReachEveryParameter", "[model]") {
  // The regression loss reaches the encoder and the FC head, the segmentation loss the encoder up
  // to level 4 and the seg head; together every parameter gets a gradient.
  torch::manual_seed(3);
  Critic critic(SmallOptions(Backbone::kFlowNetS));
  const torch::Tensor obs = torch::rand({4, 3, 128, 128}), rend = torch::rand({4, 3, 128, 128});
  const torch::Tensor seg_target = (torch::rand({4, 1, 8, 8}) > 0.5).to(torch::kFloat32);
  const CriticOutput out = critic->forward(obs, rend);
  const torch::Tensor loss = 0.01 * torch::l1_loss(out.error_px, torch::full({4}, 30.0f)) +
                             0.3 * torch::binary_cross_entropy_with_logits(out.seg_logits, seg_target);
  loss.backward();
  for (const auto& item : critic->named_parameters()) {
    INFO(item.key());
    REQUIRE(item.value().grad().defined());
    CHECK(item.value().grad().abs().sum().item<float>() > 0.0f);
  }
  // Only the seg loss: the FC head gets no gradient, the shared encoder does.
  critic->zero_grad();
  torch::binary_cross_entropy_with_logits(critic->forward(obs, rend).seg_logits, seg_target).backward();
  const auto p = critic->named_parameters();
  CHECK(p["fc1.weight"].grad().abs().sum().item<float>() == 0.0f);
  CHECK(p["encoder.conv4_1.0.weight"].grad().abs().sum().item<float>() > 0.0f);
}

TEST_CASE("Critic.SubPixelDeconvEqualsConvTranspose", "[model]") {
  torch::manual_seed(5);
  for (const bool with_bias : {true, false}) {
    torch::nn::ConvTranspose2d ct(torch::nn::ConvTranspose2dOptions(5, 3, 4).stride(2).padding(1).bias(with_bias));
    const torch::Tensor x = torch::randn({2, 5, 7, 6}, torch::requires_grad());
    const torch::Tensor want = ct(x);
    const torch::Tensor got = ConvTranspose4x4Stride2(x, ct->weight, with_bias ? ct->bias : torch::Tensor());
    REQUIRE(got.sizes() == want.sizes());
    CHECK((got - want).abs().max().item<float>() < 1e-5f);
    // The same gradient reaches the weights.
    const torch::Tensor gw = torch::autograd::grad({(got * got).sum()}, {ct->weight})[0];
    const torch::Tensor ww = torch::autograd::grad({(want * want).sum()}, {ct->weight})[0];
    CHECK((gw - ww).abs().max().item<float>() < 1e-3f * (1.0f + ww.abs().max().item<float>()));
  }
}

TEST_CASE("Critic.BatchNormOption", "[model]") {
  torch::manual_seed(7);
  CriticOptions o = SmallOptions(Backbone::kFlowNetS);
  o.batch_norm = true;
  Critic critic(o);
  const auto p = critic->FlowNetParameters();
  CHECK_FALSE(p.contains("conv1.0.bias"));  // conv without bias before BatchNorm, as flownet2-pytorch
  CHECK(p["conv1.1.weight"].sizes() == at::IntArrayRef({16}));
  CHECK(critic->named_buffers().contains("encoder.conv6_1.1.running_var"));
  // Training mode normalises by batch statistics; eval() by running ones, so a sample's output no
  // longer depends on the rest of the batch.
  const torch::Tensor obs = torch::rand({4, 3, 128, 128}), rend = torch::rand({4, 3, 128, 128});
  critic->train();
  critic->forward(obs, rend);
  critic->eval();
  const torch::Tensor all = critic->forward(obs, rend).error_px;
  const torch::Tensor first = critic->forward(obs.slice(0, 0, 1), rend.slice(0, 0, 1)).error_px;
  CHECK(std::abs(all[0].item<float>() - first[0].item<float>()) < 1e-4f);
  CriticOptions y;
  ReadOptions(YAML::Load("{batch_norm: true}"), "test:", &y);
  CHECK(y.batch_norm);
}

}  // namespace
}  // namespace ppc

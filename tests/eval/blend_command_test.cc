// `ppc_eval blend-critics` against its closed form: every weight of the written critic is
// W * A's + (1 - W) * B's, its contract is A's, and critics that do not fit each other are refused
// naming the file.
#include "eval/blend_command.h"

#include <filesystem>

#include "core/model/checkpoint.h"
#include "core/util/errors.h"
#include "tests/support/temp_dir.h"
#include "tests/support/untrained_critic.h"

// glog (pulled in by libtorch) defines CHECK; Catch2's must win in tests.
#undef CHECK
#include <catch2/catch.hpp>

namespace ppc {
namespace {

BlendCommandOptions Options(const std::string& a, const std::string& b, double weight, const std::string& out) {
  BlendCommandOptions o;
  o.in = {a, b};
  o.weight = weight;
  o.out = out;
  return o;
}

testing::UntrainedCritic Seeded(uint64_t seed) {
  testing::UntrainedCritic c;
  c.seed = seed;
  return c;
}

TEST_CASE("BlendCritics.WeightsAreTheWeightedSum", "[eval]") {
  testing::TempDir dir;
  const std::string a = testing::WriteUntrainedCritic(dir.File("a.pt"), Seeded(3));
  const std::string b = testing::WriteUntrainedCritic(dir.File("b.pt"), Seeded(5));
  REQUIRE(RunBlendCritics(Options(a, b, 0.25, dir.File("ab.pt"))) == 0);

  CriticContract ca, cab;
  Critic ca_net = LoadCriticForInference(a, &ca);
  Critic cb_net = LoadCriticForInference(b);
  Critic blended = LoadCriticForInference(dir.File("ab.pt"), &cab);
  CHECK(cab.patch == ca.patch);
  CHECK(cab.model.width == ca.model.width);
  const auto pa = ca_net->named_parameters();
  const auto pb = cb_net->named_parameters();
  int64_t differing = 0;
  for (const auto& p : blended->named_parameters()) {
    const torch::Tensor expected = 0.25 * pa[p.key()] + 0.75 * pb[p.key()];
    INFO(p.key());
    CHECK(torch::allclose(p.value(), expected, 1e-6, 1e-7));
    differing += (pa[p.key()] != pb[p.key()]).sum().item<int64_t>();
  }
  CHECK(differing > 1000);  // the two seeds gave different critics: the sum is not A or B

  // Weight 1 is A itself, bit for bit.
  REQUIRE(RunBlendCritics(Options(a, b, 1.0, dir.File("a_again.pt"))) == 0);
  Critic same = LoadCriticForInference(dir.File("a_again.pt"));
  for (const auto& p : same->named_parameters()) CHECK(torch::equal(p.value(), pa[p.key()]));
}

TEST_CASE("BlendCritics.RefusesCriticsThatDoNotFit", "[eval]") {
  testing::TempDir dir;
  const std::string a = testing::WriteUntrainedCritic(dir.File("a.pt"));
  testing::UntrainedCritic wider;
  wider.width = 0.25;
  const std::string w = testing::WriteUntrainedCritic(dir.File("wide.pt"), wider);
  REQUIRE_THROWS_AS(RunBlendCritics(Options(a, w, 0.5, dir.File("x.pt"))), IoError);
  REQUIRE_THROWS_WITH(RunBlendCritics(Options(a, w, 0.5, dir.File("x.pt"))),
                      Catch::Contains("wide.pt") && Catch::Contains("model options"));
  testing::UntrainedCritic zoomed;
  zoomed.zoom_scale = 1.5;
  const std::string z = testing::WriteUntrainedCritic(dir.File("zoom.pt"), zoomed);
  REQUIRE_THROWS_WITH(RunBlendCritics(Options(a, z, 0.5, dir.File("x.pt"))),
                      Catch::Contains("zoom.pt") && Catch::Contains("patch geometry"));
  REQUIRE_THROWS_WITH(RunBlendCritics(Options(a, dir.File("missing.pt"), 0.5, dir.File("x.pt"))),
                      Catch::Contains("missing.pt"));
  CHECK_FALSE(std::filesystem::exists(dir.File("x.pt")));  // nothing written on refusal

  CHECK_THROWS(Options(a, a, 1.5, dir.File("x.pt")).Check());
  CHECK_THROWS(Options(a, a, 0.5, a).Check());
  BlendCommandOptions one = Options(a, a, 0.5, dir.File("x.pt"));
  one.in.pop_back();
  CHECK_THROWS(one.Check());
}

}  // namespace
}  // namespace ppc

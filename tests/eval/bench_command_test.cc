// `ppc_eval bench` on tiny sizes: the JSON holds the documented figures of the sections that ran,
// every number positive (shares non-negative) and finite; bad input writes nothing.
#include "eval/bench_command.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/util/fs.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

// A tiny critic (64 px, width 1/8) so the refine section costs well under a second per iteration.
std::string WriteTinyTrainConfig(const std::string& path) {
  WriteFileAtomic(path,
                  "model: {backbone: flownets, input_size: 64, width: 0.125, fc_hidden: 16}\n"
                  "train: {device: cpu}\n");
  return path;
}

BenchCommandOptions TinyOptions(const testing::TempDir& dir) {
  BenchCommandOptions o;
  o.quick = true;
  o.dataset = testing::SourceDir() + "/tools/demo_assets";
  o.train_config = WriteTinyTrainConfig(dir.File("train.yaml"));
  o.iterations = 2;
  o.render_batch = 2;
  o.json = dir.File("bench.json");
  return o;
}

TEST_CASE("BenchCommand.RenderAndRefineFiguresArePositiveAndFinite", "[eval]") {
  testing::TempDir dir;
  BenchCommandOptions o = TinyOptions(dir);
  o.sections = {"render", "refine"};
  REQUIRE(RunBench(o) == 0);
  std::ifstream in(o.json);
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* key : {"render_per_s_5k", "render_per_s_50k", "refine_overhead_ratio", "refine_iteration_ms",
                          "critic_forward_batch_ms", "refine_single_overhead_ratio", "refine_single_iteration_ms"}) {
    INFO(key);
    REQUIRE(j.contains(key));
    CHECK(j[key].get<double>() > 0.0);
    CHECK(std::isfinite(j[key].get<double>()));
  }
  for (const auto& [key, value] : j.items()) {
    INFO(key);
    if (value.is_number()) CHECK(std::isfinite(value.get<double>()));
    if (value.is_number()) CHECK(value.get<double>() > 0.0);
  }
  // the refine batch is the 7-evaluation stencil (forward differences) of each of the 8 instances
  CHECK(j["refine_instances"].get<int>() == 8);
  CHECK(j["refine_batch_size"].get<int>() == 8 * 7);
  CHECK(j["render_triangles_50k"].get<int>() > j["render_triangles_5k"].get<int>());
  CHECK_FALSE(std::filesystem::exists(o.json + ".scratch"));
}

TEST_CASE("BenchCommand.UnknownSectionWritesNothing", "[eval]") {
  testing::TempDir dir;
  BenchCommandOptions o = TinyOptions(dir);
  o.sections = {"render", "nonsense"};
  CHECK_THROWS_WITH(RunBench(o), Catch::Contains("nonsense"));
  CHECK_FALSE(std::filesystem::exists(o.json));
}

}  // namespace
}  // namespace ppc

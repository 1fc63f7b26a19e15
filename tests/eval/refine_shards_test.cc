// Sharded refinement (eval/refine_shards.h): shards merged equal a one-process run except `time`,
// merge refuses incomplete or mixed shard sets, a complete shard is skipped on rerun, and score on
// a folder of shards equals score on the merged file.
#include "eval/refine_shards.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/geometry/so3.h"
#include "core/io/bop/models_info.h"
#include "core/io/bop/scene.h"
#include "core/io/image.h"
#include "core/render/primitive_meshes.h"
#include "core/util/fs.h"
#include "eval/merge_command.h"
#include "eval/refine_command.h"
#include "eval/score_command.h"
#include "tests/support/synthetic_bop.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

namespace fs = std::filesystem;
const Intrinsics kCam{572.4, 573.6, 325.3, 242.0};

// A one-object dataset (a 100 mm sphere) with scenes 1 and 2 of 4 and 3 black images, two instances
// each; writes proposals (perturbed ground truths) in an order that is not the frames' sorted
// order.
std::string MakeDatasetAndProposals(const std::string& root, Rng& rng) {
  testing::SyntheticBop bop(root);
  ObjectInfo info;
  info.diameter_mm = 100.0;
  bop.AddObject(1, MakeGeodesicSphere(3, 50.0, Eigen::Vector3f(-1, -1, -1)), info);
  std::vector<PoseEstimate> proposals;
  for (int scene_id : {2, 1}) {
    for (int im = scene_id == 1 ? 3 : 2; im >= 0; --im) {
      testing::SyntheticImage image(kCam, {}, testing::BlackImage());
      for (double u : {230.0, 410.0}) {
        const Rigid3d gt(RandomRotation(rng), kCam.Backproject({u, Uniform(rng, 180, 300)}, Uniform(rng, 700, 900)));
        image.gt.push_back(GtInstance{1, gt});
        PoseEstimate p{scene_id, im, 1, 1.0, gt, 0.25};
        p.cam_from_model.rotation = ExpSO3(Eigen::Vector3d(0.08, -0.06, 0.04)) * gt.rotation;
        p.cam_from_model.translation *= 1.04;
        proposals.push_back(p);
      }
      bop.AddImage("test", scene_id, im, image);
    }
  }
  bop.Write();
  WriteResultsCsv(proposals, root + "/proposals.csv");
  return root + "/proposals.csv";
}

RefineCommandOptions Options(const std::string& root, const std::string& out) {
  RefineCommandOptions o;
  o.dataset = root;
  o.proposals = root + "/proposals.csv";
  o.out = out;
  o.overrides = {"refine.iterations=8"};
  o.batch_frames = 2;  // batches of a shard differ from the one-process run's: seeds must not care
  return o;
}

// The file's lines with the last (time) column cut off.
std::vector<std::string> LinesWithoutTime(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line.substr(0, line.rfind(',')));
  return lines;
}

// Runs shards 0..n-1 of `o` into <dir>/shard_<i>.csv; returns their paths.
std::vector<std::string> RunShards(RefineCommandOptions o, const std::string& dir, int n) {
  std::vector<std::string> paths;
  for (int i = 0; i < n; ++i) {
    o.num_shards = n;
    o.shard_index = i;
    o.out = dir + "/shard_" + std::to_string(i) + ".csv";
    REQUIRE(RunRefine(o) == 0);
    paths.push_back(o.out);
  }
  return paths;
}

TEST_CASE("RefineShards.RoundRobinOverSortedFramesNeverSplitsAFrame", "[eval]") {
  std::vector<PoseEstimate> p;
  for (const auto& [scene, im] : std::vector<std::pair<int, int>>{{2, 0}, {1, 5}, {1, 2}, {2, 0}, {1, 5}, {3, 1}}) {
    PoseEstimate e;
    e.scene_id = scene;
    e.im_id = im;
    p.push_back(e);
  }
  // Sorted frames: (1,2) (1,5) (2,0) (3,1) -> shards 0 1 0 1.
  CHECK(ShardRows(p, 2, 0) == std::vector<size_t>{0, 2, 3});
  CHECK(ShardRows(p, 2, 1) == std::vector<size_t>{1, 4, 5});
  CHECK(ShardRows(p, 5, 4).empty());
  CHECK_THROWS_AS(ShardRows(p, 2, 2), std::invalid_argument);
}

TEST_CASE("RefineShards.TwoAndThreeShardsMergeToTheOneProcessRun", "[eval]") {
  testing::TempDir tmp;
  Rng rng = testing::SeededRng("RefineShards.TwoAndThreeShardsMergeToTheOneProcessRun");
  const std::string root = tmp.File("ds");
  MakeDatasetAndProposals(root, rng);
  REQUIRE(RunRefine(Options(root, tmp.File("one/refined.csv"))) == 0);
  const std::vector<std::string> one = LinesWithoutTime(ReadFile(tmp.File("one/refined.csv")));
  REQUIRE(one.size() == 15u);
  CHECK(one[1] != LinesWithoutTime(ReadFile(root + "/proposals.csv"))[1]);  // it did refine
  for (const int n : {2, 3}) {
    INFO(n << " shards");
    const std::string dir = tmp.File("shards" + std::to_string(n));
    const std::vector<std::string> shards = RunShards(Options(root, ""), dir, n);
    size_t rows = 0;
    for (const std::string& s : shards) {
      const ShardManifest m = ReadShardManifest(s);
      const std::vector<std::string> lines = LinesWithoutTime(ReadFile(s));
      REQUIRE(lines.size() == m.rows.size() + 1);
      for (size_t i = 0; i < m.rows.size(); ++i) CHECK(lines[i + 1] == one[m.rows[i] + 1]);
      rows += m.rows.size();
    }
    CHECK(rows == 14u);
    MergeCommandOptions mo{dir + "/merged.csv", shards};
    REQUIRE(RunMerge(mo) == 0);
    CHECK(LinesWithoutTime(ReadFile(mo.out)) == one);
  }
}

TEST_CASE("RefineShards.MergeRefusesMissingDuplicateAndForeignShards", "[eval]") {
  testing::TempDir tmp;
  Rng rng = testing::SeededRng("RefineShards.MergeRefusesMissingDuplicateAndForeignShards");
  const std::string root = tmp.File("ds");
  MakeDatasetAndProposals(root, rng);
  const std::vector<std::string> s = RunShards(Options(root, ""), tmp.File("a"), 3);
  MergeCommandOptions mo{tmp.File("merged.csv"), {s[0], s[2]}};
  REQUIRE_THROWS_WITH(RunMerge(mo), Catch::Contains("shard 1 of 3 is missing"));
  mo.shards = {s[0], s[1], s[2], s[1]};
  REQUIRE_THROWS_WITH(RunMerge(mo), Catch::Contains(s[1] + ": shard 1 of 3 given twice"));
  // The same run over other proposals (one row's score changed).
  std::vector<PoseEstimate> other = ReadResultsCsv(root + "/proposals.csv");
  other[3].score = 0.5;
  WriteResultsCsv(other, tmp.File("other.csv"));
  RefineCommandOptions o = Options(root, tmp.File("b/shard_1.csv"));
  o.proposals = tmp.File("other.csv");
  o.num_shards = 3;
  o.shard_index = 1;
  REQUIRE(RunRefine(o) == 0);
  mo.shards = {s[0], o.out, s[2]};
  REQUIRE_THROWS_WITH(RunMerge(mo), Catch::Contains(o.out + ": a foreign shard: field 'proposals_hash'"));
  // Another configuration of the same proposals.
  o = Options(root, tmp.File("c/shard_1.csv"));
  o.overrides = {"refine.iterations=9"};
  o.num_shards = 3;
  o.shard_index = 1;
  REQUIRE(RunRefine(o) == 0);
  mo.shards = {s[0], o.out, s[2]};
  REQUIRE_THROWS_WITH(RunMerge(mo), Catch::Contains(o.out + ": a foreign shard: field 'run_hash'"));
  // A CSV changed after refine wrote it, and a CSV without its sidecar.
  WriteFileAtomic(tmp.File("c/shard_1.csv"), ReadFile(s[1]) + ReadFile(s[1]).substr(ReadFile(s[1]).find('\n') + 1));
  REQUIRE_THROWS_WITH(RunMerge(mo), Catch::Contains("do not match field 'csv_hash'"));
  fs::remove(SidecarPath(o.out));
  REQUIRE_THROWS_WITH(RunMerge(mo), Catch::Contains(o.out + ": no shard sidecar"));
  CHECK_FALSE(fs::exists(mo.out));  // nothing written by a refused merge
  mo.shards = s;
  REQUIRE(RunMerge(mo) == 0);
}

TEST_CASE("RefineShards.CompleteShardIsSkippedOnRerun", "[eval]") {
  testing::TempDir tmp;
  Rng rng = testing::SeededRng("RefineShards.CompleteShardIsSkippedOnRerun");
  const std::string root = tmp.File("ds");
  MakeDatasetAndProposals(root, rng);
  RefineCommandOptions o = Options(root, tmp.File("s/shard_0.csv"));
  o.num_shards = 2;
  REQUIRE(RunRefine(o) == 0);
  const std::string csv = ReadFile(o.out);
  const std::string sidecar = ReadFile(SidecarPath(o.out));
  fs::remove(tmp.File("s/shard_0.summary.json"));
  REQUIRE(RunRefine(o) == 0);  // complete: skipped, nothing written
  CHECK_FALSE(fs::exists(tmp.File("s/shard_0.summary.json")));
  CHECK(ReadFile(o.out) == csv);
  // A truncated CSV is not complete: refined again, same rows (times aside), a fresh sidecar.
  WriteFileAtomic(o.out, csv.substr(0, csv.size() / 2));
  REQUIRE(RunRefine(o) == 0);
  CHECK(fs::exists(tmp.File("s/shard_0.summary.json")));
  CHECK(LinesWithoutTime(ReadFile(o.out)) == LinesWithoutTime(csv));
  CHECK(ReadShardManifest(o.out).csv_hash == ContentHash(ReadFile(o.out)));
  // Another configuration is not the same shard either.
  fs::remove(tmp.File("s/shard_0.summary.json"));
  o.overrides = {"refine.iterations=9"};
  REQUIRE(RunRefine(o) == 0);
  CHECK(fs::exists(tmp.File("s/shard_0.summary.json")));
}

TEST_CASE("RefineShards.ScoreOnAShardFolderEqualsScoreOnTheMergedFile", "[eval]") {
  testing::TempDir tmp;
  Rng rng = testing::SeededRng("RefineShards.ScoreOnAShardFolderEqualsScoreOnTheMergedFile");
  const std::string root = tmp.File("ds");
  MakeDatasetAndProposals(root, rng);
  const std::vector<std::string> s = RunShards(Options(root, ""), tmp.File("shards"), 2);
  REQUIRE(RunMerge(MergeCommandOptions{tmp.File("merged.csv"), s}) == 0);
  ScoreOptions so;
  so.dataset = root;
  so.split = "test";
  so.bop = BopMetricsMode::kOff;
  so.results = {tmp.File("shards")};
  so.json = tmp.File("shards.json");
  REQUIRE(RunScore(so) == 0);
  so.results = {tmp.File("merged.csv")};
  so.json = tmp.File("merged.json");
  REQUIRE(RunScore(so) == 0);
  const std::string a = ReadFile(tmp.File("shards.json")), b = ReadFile(tmp.File("merged.json"));
  CHECK(a == b);
  CHECK(a.find("add") != std::string::npos);
  fs::remove(SidecarPath(s[1]));  // a folder missing a shard is refused
  so.results = {tmp.File("shards")};
  REQUIRE_THROWS_WITH(RunScore(so), Catch::Contains("shard 1 of 2 is missing"));
}

}  // namespace
}  // namespace ppc

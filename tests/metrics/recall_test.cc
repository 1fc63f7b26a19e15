#include "core/metrics/recall.h"

#include <catch2/catch.hpp>

#include "core/geometry/so3.h"
#include "core/io/mesh.h"
#include "core/metrics/tables.h"
#include "core/util/errors.h"
#include "tests/support/synthetic_bop.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

using Catch::Matchers::Contains;

// Object 1: asymmetric box corners; object 2: the same, declared 180-deg symmetric about z.
// Scene 1, image 0: two instances of object 1 and one of object 2; image 1: one of object 1.
void MakeDataset(const std::string& root) {
  Mesh m;
  m.vertices.resize(3, 4);
  m.vertices << 50, -50, 0, 0,  //
      0, 0, 30, -30,            //
      10, 10, -10, -10;
  m.faces.resize(3, 2);
  m.faces << 0, 1, 1, 2, 3, 3;
  m.colors = Eigen::Matrix3Xf::Ones(3, 4);
  m.ComputeNormals();
  ObjectInfo info{1, 100.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), {}, {}};
  testing::SyntheticBop bop(root);
  bop.AddObject(1, m, info);
  info.symmetries_discrete = {Rigid3d(ExpSO3(Eigen::Vector3d(0, 0, M_PI)), Eigen::Vector3d::Zero())};
  bop.AddObject(2, m, info);
  const Intrinsics k{600, 600, 320, 240};
  const Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  bop.AddImage("test", 1, 0,
               testing::SyntheticImage(k, {GtInstance{1, Rigid3d(r, Eigen::Vector3d(-100, 0, 800))},
                                           GtInstance{1, Rigid3d(r, Eigen::Vector3d(100, 0, 800))},
                                           GtInstance{2, Rigid3d(r, Eigen::Vector3d(0, 100, 800))}}));
  bop.AddImage("test", 1, 1, testing::SyntheticImage(k, {GtInstance{1, Rigid3d(r, Eigen::Vector3d(0, 0, 600))}}));
  bop.Write();
}

PoseEstimate Est(int im_id, int obj_id, double score, const Eigen::Vector3d& t, double yaw_deg = 0) {
  return PoseEstimate{1, im_id, obj_id, score, Rigid3d(ExpSO3(Eigen::Vector3d(0, 0, DegToRad(yaw_deg))), t), -1};
}

struct Fixture {
  testing::TempDir dir;
  std::unique_ptr<BopDataset> ds;
  ScoringSet set;
  std::map<int, MetricObject> objects;
  Fixture() {
    MakeDataset(dir.path());
    ds = std::make_unique<BopDataset>(dir.path());
    set = BuildScoringSet(*ds, "test", nullptr, {});
    objects = LoadMetricObjects(*ds, set.obj_ids, std::nullopt, MetricOptions());
  }
  RecallTable Score(const std::vector<PoseEstimate>& e) {
    return ScoreEstimates(set, objects, ds->models_info(), e, MetricOptions(), "r.csv");
  }
};

TEST_CASE("Recall.MissingEstimatesFailAndScoreOrderMatters", "[metrics]") {
  Fixture f;
  REQUIRE(f.set.groups.size() == 3);
  CHECK(f.objects.at(2).symmetric);
  CHECK(f.objects.at(2).symmetries.size() == 2);
  // Image 0, object 1: three estimates for two instances; the lowest-scored one (exact) is dropped.
  // Image 1 has no estimate: its instance fails.
  const std::vector<PoseEstimate> e = {Est(0, 1, 0.9, {-100, 0, 801}), Est(0, 1, 0.1, {100, 0, 800}),
                                       Est(0, 1, 0.5, {100, 0, 900}), Est(0, 2, 0.3, {0, 100, 800}, 180)};
  const RecallTable t = f.Score(e);
  REQUIRE(t.objects.size() == 2);
  const ObjectRecall& o1 = t.objects[0];
  CHECK(o1.instances == 3);
  CHECK(o1.passed[static_cast<int>(Metric::kAdd)] == 1);  // only the 1 mm one; 100 mm depth error fails
  CHECK(o1.Recall(Metric::kAdd) == Approx(100.0 / 3));
  CHECK(t.used_estimates == 4);
  // Object 2 estimated as its 180-deg twin: ADD-S and the -s variants pass, the plain ones fail.
  const ObjectRecall& o2 = t.objects[1];
  CHECK(o2.instances == 1);
  CHECK(o2.Recall(Metric::kAddS) == 100.0);
  CHECK(o2.Recall(Metric::kAdd) == 0.0);
  CHECK(o2.Recall(Metric::kReprojS) == 100.0);
  CHECK(o2.Recall(Metric::kReproj) == 0.0);
  CHECK(o2.Recall(Metric::kCm5Deg5S) == 100.0);
  CHECK(o2.Recall(Metric::kCm5Deg5) == 0.0);
  CHECK(t.MeanRecall(Metric::kAdd) == Approx((100.0 / 3 + 0.0) / 2));
  CHECK(t.TotalInstances() == 4);
}

TEST_CASE("Recall.GreedyAssignmentToLowestError", "[metrics]") {
  Fixture f;
  // Two estimates, both nearest to instance 1 (x = +100); the higher-scored takes it, the other
  // is left with instance 0 and fails.
  const RecallTable t = f.Score({Est(0, 1, 0.8, {100, 0, 802}), Est(0, 1, 0.9, {100, 0, 801})});
  CHECK(t.objects[0].passed[static_cast<int>(Metric::kAdd)] == 1);
  CHECK(t.objects[0].passed[static_cast<int>(Metric::kCm5Deg5)] == 1);
}

TEST_CASE("Recall.RegressionsCountInstancesLostBetweenFiles", "[metrics]") {
  Fixture f;
  // Before: instance 0 of image 0 (x = -100) and image 1's instance pass ADD; after: image 1's
  // estimate moved 200 mm away (lost), image 0's second instance gained.
  const RecallTable before = f.Score({Est(0, 1, 0.9, {-100, 0, 801}), Est(1, 1, 0.9, {0, 0, 600})});
  const RecallTable after =
      f.Score({Est(0, 1, 0.9, {-100, 0, 801}), Est(0, 1, 0.8, {100, 0, 800}), Est(1, 1, 0.9, {0, 0, 800})});
  CHECK(before.instance_passed.size() == 4);
  CHECK(before.instance_passed.at({1, 0, 1, 0})[static_cast<int>(Metric::kAdd)]);
  CHECK_FALSE(before.instance_passed.at({1, 0, 1, 1})[static_cast<int>(Metric::kAdd)]);
  CHECK(after.instance_passed.at({1, 0, 1, 1})[static_cast<int>(Metric::kAdd)]);
  const Regressions r = CountRegressions(before, after, Metric::kAdd);
  CHECK(r.passed_before == 2);
  CHECK(r.failed_after == 1);
  CHECK(r.Share() == Approx(0.5));
  REQUIRE(r.lost.size() == 1u);
  CHECK(r.lost[0] == InstanceKey{1, 1, 1, 0});  // scene 1, image 1, object 1, its first instance
  const Regressions none = CountRegressions(after, after, Metric::kAdd);
  CHECK(none.passed_before == 2);
  CHECK(none.failed_after == 0);
  CHECK(none.lost.empty());
}

TEST_CASE("Recall.TargetsObjectsAndErrors", "[metrics]") {
  Fixture f;
  const std::vector<Target> targets = {{1, 1, 1, 1}};
  const ScoringSet only = BuildScoringSet(*f.ds, "test", &targets, {});
  CHECK(only.groups.size() == 1);
  CHECK(only.obj_ids == std::set<int>{1});
  CHECK(BuildScoringSet(*f.ds, "test", nullptr, {2}).groups.size() == 1);
  const std::vector<Target> bad_frame = {{1, 7, 1, 1}};
  REQUIRE_THROWS_WITH(BuildScoringSet(*f.ds, "test", &bad_frame, {}), Contains("scene 1, image 7, object 1"));
  const std::vector<Target> bad_obj = {{1, 1, 2, 1}};
  REQUIRE_THROWS_WITH(BuildScoringSet(*f.ds, "test", &bad_obj, {}), Contains("no ground-truth instance of the object"));
  REQUIRE_THROWS_WITH(BuildScoringSet(*f.ds, "test", nullptr, {5}), Contains("no object 5"));
  REQUIRE_THROWS_WITH(f.Score({Est(0, 9, 0.5, {0, 0, 500})}),
                      Contains("r.csv: scene 1, image 0: field 'obj_id': object 9 has no model"));
  // --symmetric override: object 1 scored with ADD-S, object 2 with ADD.
  const auto objs = LoadMetricObjects(*f.ds, f.set.obj_ids, std::set<int>{1}, MetricOptions());
  CHECK(objs.at(1).symmetric);
  CHECK_FALSE(objs.at(2).symmetric);
}

TEST_CASE("Tables.Layout", "[metrics]") {
  Fixture f;
  const RecallTable t = f.Score({Est(1, 1, 1.0, {0, 0, 600})});
  const std::string md = FormatTables({t, t}, {"proposals", "refined"}, TableFormat::kMarkdown);
  CHECK_THAT(md, Contains("### ADD(-S)-0.1d") && Contains("| Object | proposals | refined |") &&
                     Contains("| 2* | 0.0 | 0.0 |") && Contains("| **Mean** | **16.7** | **16.7** |"));
  const std::string tex = FormatTables({t}, {"my_run"}, TableFormat::kLatex);
  CHECK_THAT(tex, Contains("\\begin{tabular}{lr}") && Contains("Object & my\\_run") && Contains("2$^*$ & 0.0"));
  const std::string csv = FormatTables({t}, {"a,b"}, TableFormat::kCsv);
  CHECK_THAT(
      csv, Contains("metric,object,\"a,b\"\n") && Contains("add_0.1d,1,33.3\n") && Contains("cm5_deg5_s,Mean,16.7\n"));
  const nlohmann::json j = ScoresJson({t}, {"x"});
  CHECK(j["1"]["instances"] == 3);
  CHECK(j["mean"]["instances"] == 4);
  CHECK(j["1"]["add_0.1d"].get<double>() == Approx(100.0 / 3));
  CHECK(j["2"]["symmetric"] == true);
  for (const char* key : {"add_s_0.1d", "add_0.1d", "reproj_5px", "reproj_s_5px", "cm5_deg5", "cm5_deg5_s"}) {
    CHECK(j["mean"].contains(key));
  }
  CHECK(ScoresJson({t, t}, {"a", "b"}).contains("b"));
  REQUIRE_THROWS_WITH(EnumFromName<TableFormat>("html", "--table"),
                      Contains("--table: expected one of md, latex, csv"));
}

}  // namespace
}  // namespace ppc

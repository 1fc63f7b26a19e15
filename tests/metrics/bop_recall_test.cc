#include "core/metrics/bop_recall.h"

#include <catch2/catch.hpp>

namespace ppc {
namespace {

TEST_CASE("MatchBop.TwoEstimatesTwoInstances", "[metrics]") {
  const std::vector<bool> valid = {true, true};
  // Each estimate takes the unmatched instance with the lowest error below the threshold.
  CHECK(MatchBop({{0.3, 0.1}, {0.05, 0.2}}, valid, 0.25) == std::vector<int>{1, 0});
  CHECK(MatchBop({{0.3, 0.1}, {0.05, 0.2}}, valid, 0.08) == std::vector<int>{1, -1});
  // Greedy in score order, not an optimal assignment: estimate 0 takes instance 0, estimate 1 is
  // left with instance 1 above the threshold.
  CHECK(MatchBop({{0.1, 0.2}, {0.05, 0.9}}, valid, 0.5) == std::vector<int>{0, -1});
  // Strictly below the threshold; equal errors go to the lower GT index.
  CHECK(MatchBop({{0.5, 0.5}}, valid, 0.5) == std::vector<int>{-1, -1});
  CHECK(MatchBop({{0.2, 0.2}}, valid, 0.5) == std::vector<int>{0, -1});
  // Invalid instances are never matched.
  CHECK(MatchBop({{0.1, 0.2}}, {false, true}, 0.5) == std::vector<int>{-1, 0});
}

MetricObject CubeObject() {
  MetricObject o;
  o.obj_id = 1;
  o.diameter_mm = 100.0 * std::sqrt(3.0);
  o.points.resize(3, 8);
  for (int i = 0; i < 8; ++i) o.points.col(i) << (i & 1 ? 50 : -50), (i & 2 ? 50 : -50), (i & 4 ? 50 : -50);
  o.bop_symmetries = {Rigid3d()};
  return o;
}

TEST_CASE("ScoreBopGroup.VisibilityFilterAndInstCount", "[metrics]") {
  const MetricObject cube = CubeObject();
  BopGroupInput in;
  in.object = &cube;
  in.k = Intrinsics{600, 600, 320, 240};
  const Rigid3d g0(Eigen::Matrix3d::Identity(), Eigen::Vector3d(-200, 0, 1000));
  const Rigid3d g1(Eigen::Matrix3d::Identity(), Eigen::Vector3d(200, 0, 1000));
  in.gts = {g0, g1};
  in.valid = {true, false};  // instance 1 visible < 10 %
  in.inst_count = 1;
  // The top-scored estimate sits on the invalid instance: it may not take it and is 400 mm from the
  // valid one, so nothing matches; the exact estimate of instance 0 is beyond inst_count.
  in.ests = {g1, g0};
  BopOptions opt;
  opt.image_width = 640;
  BopGroupResult r = ScoreBopGroup(in, opt, nullptr);
  CHECK(r.targets == 1);
  CHECK(r.mssd_tp == std::vector<int>(10, 0));
  CHECK(r.errors[1][0].mssd_mm == Approx(0.0).margin(1e-9));  // errors are still there for the CSV
  CHECK(r.vsd_tp.empty());
  in.inst_count = 2;  // both estimates considered: the second matches instance 0 at every threshold
  r = ScoreBopGroup(in, opt, nullptr);
  CHECK(r.mssd_tp == std::vector<int>(10, 1));
  CHECK(r.mspd_tp == std::vector<int>(10, 1));
  CHECK(r.mssd_passed == std::vector<int>{10, 0});
}

TEST_CASE("ScoreBopGroup.MspdNormalisedByImageWidth", "[metrics]") {
  const MetricObject cube = CubeObject();
  BopGroupInput in;
  in.object = &cube;
  in.k = Intrinsics{600, 600, 320, 240};
  const Rigid3d gt(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 1000));
  in.gts = {gt};
  in.valid = {true};
  in.inst_count = 1;
  // MSPD = 600 * 19 / 950 = 12 px: passes 15..50 px at width 640 (8 of 10), at width 1280 it
  // counts as 6 px and passes 10..50 (9 of 10).
  in.ests = {Rigid3d(gt.rotation, gt.translation + Eigen::Vector3d(19, 0, 0))};
  BopOptions opt;
  opt.image_width = 640;
  CHECK(ScoreBopGroup(in, opt, nullptr).mspd_passed == std::vector<int>{8});
  opt.image_width = 1280;
  CHECK(ScoreBopGroup(in, opt, nullptr).mspd_passed == std::vector<int>{9});
}

TEST_CASE("BopCounts.AverageRecall", "[metrics]") {
  BopCounts c;
  CHECK_FALSE(c.ArMssd().has_value());
  BopGroupResult g;
  g.targets = 2;
  g.mssd_tp = {2, 1, 0};
  g.mspd_tp = {2, 2, 2};
  c.Add(g);
  CHECK(*c.ArMssd() == Approx(100.0 * 3 / 6));
  CHECK(*c.ArMspd() == Approx(100.0));
  CHECK_FALSE(c.ArVsd().has_value());  // VSD not computed
  CHECK_FALSE(c.Ar().has_value());
  BopCounts both;
  g.vsd_tp = {1, 0, 0, 1};  // 2 taus x 2 thresholds
  both.Add(g);
  both.Add(g);  // 4 targets
  CHECK(*both.ArMssd() == Approx(100.0 * 6 / 12));
  CHECK(*both.ArVsd() == Approx(100.0 * 4 / 16));
  CHECK(*both.Ar() == Approx((25.0 + 50.0 + 100.0) / 3));
  CHECK_FALSE(BopCounts().Ar().has_value());  // no valid instance: null, not 0
  // Pooling two objects weighs them by their instances (BOP's dataset figure), unlike the mean.
  BopCounts pooled = both;  // 4 targets, MSSD 6 of 12
  BopCounts small;
  BopGroupResult one;
  one.targets = 1;
  one.mssd_tp = {1, 1, 1};
  one.mspd_tp = {0, 0, 0};
  one.vsd_tp = {0, 0, 0, 0};
  small.Add(one);
  pooled.Merge(small);
  CHECK(pooled.targets == 5);
  CHECK(*pooled.ArMssd() == Approx(100.0 * 9 / 15));  // the object mean would be (50 + 100) / 2
}

}  // namespace
}  // namespace ppc

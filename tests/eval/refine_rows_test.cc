// The helpers of ppc_eval refine over its proposals rows (eval/refine_rows.h): frames in the order
// they first appear, the per-image time BOP expects, the nearest ground-truth instance.
#include "eval/refine_rows.h"

#include <catch2/catch.hpp>

namespace ppc {
namespace {

PoseEstimate Row(int scene, int im, int obj, double time_s, double x = 0) {
  PoseEstimate p;
  p.scene_id = scene;
  p.im_id = im;
  p.obj_id = obj;
  p.time_s = time_s;
  p.cam_from_model = Rigid3d(Eigen::Matrix3d::Identity(), Eigen::Vector3d(x, 0, 500));
  return p;
}

TEST_CASE("RefineRows.GroupedByFrameInOrderOfFirstAppearance", "[eval]") {
  const std::vector<PoseEstimate> p = {Row(2, 5, 1, 1.0), Row(1, 0, 1, 1.0), Row(2, 5, 3, 1.0), Row(1, 0, 2, 1.0),
                                       Row(2, 6, 1, 1.0)};
  const auto all = GroupRowsByFrame(p, {0, 1, 2, 3, 4});
  REQUIRE(all.size() == 3);
  CHECK(all[0].first == std::make_pair(2, 5));
  CHECK(all[0].second == std::vector<size_t>{0, 2});
  CHECK(all[1].first == std::make_pair(1, 0));
  CHECK(all[1].second == std::vector<size_t>{1, 3});
  CHECK(all[2].second == std::vector<size_t>{4});
  // A subset (a shard's rows) keeps only its own rows.
  const auto some = GroupRowsByFrame(p, {3, 4});
  REQUIRE(some.size() == 2);
  CHECK(some[0].first == std::make_pair(1, 0));
  CHECK(some[0].second == std::vector<size_t>{3});
}

TEST_CASE("RefineRows.ProposalTimeOfAFrame", "[eval]") {
  bool differ = false;
  const std::vector<PoseEstimate> same = {Row(1, 0, 1, 0.25), Row(1, 0, 2, 0.25)};
  CHECK(ProposalTime(same, {0, 1}, &differ) == 0.25);
  CHECK_FALSE(differ);
  const std::vector<PoseEstimate> mixed = {Row(1, 0, 1, 0.25), Row(1, 0, 2, 0.5)};
  CHECK(ProposalTime(mixed, {0, 1}, &differ) == 0.5);  // the largest, flagged
  CHECK(differ);
  const std::vector<PoseEstimate> unknown = {Row(1, 0, 1, 0.25), Row(1, 0, 2, -1)};
  CHECK(ProposalTime(unknown, {0, 1}, &differ) == -1.0);
}

TEST_CASE("RefineRows.NearestGroundTruthOfTheObject", "[eval]") {
  std::vector<GtInstance> gts(3);
  gts[0].obj_id = 1;
  gts[0].cam_from_model = Rigid3d(Eigen::Matrix3d::Identity(), Eigen::Vector3d(100, 0, 500));
  gts[1].obj_id = 2;
  gts[1].cam_from_model = Rigid3d(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 500));
  gts[2].obj_id = 1;
  gts[2].cam_from_model = Rigid3d(Eigen::Matrix3d::Identity(), Eigen::Vector3d(-40, 0, 500));
  CHECK(NearestGt(gts, 1, Row(1, 0, 1, 0, 0).cam_from_model) == 2);
  CHECK(NearestGt(gts, 1, Row(1, 0, 1, 0, 80).cam_from_model) == 0);
  CHECK(NearestGt(gts, 2, Row(1, 0, 2, 0, 80).cam_from_model) == 1);
  CHECK(NearestGt(gts, 7, Row(1, 0, 7, 0, 0).cam_from_model) == -1);
  CHECK(Mean({}) == 0.0);
  CHECK(Mean({1.0, 2.0, 6.0}) == 3.0);
}

}  // namespace
}  // namespace ppc

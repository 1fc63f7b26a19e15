#include "core/io/bop/scene.h"

#include <catch2/catch.hpp>

#include "core/geometry/so3.h"
#include "core/io/bop/targets.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

using Catch::Matchers::Contains;

Scene RandomScene(Rng& rng) {
  Scene scene;
  scene.scene_id = 3;
  for (int im_id : {0, 4, 17}) {
    scene.camera[im_id] = CameraInfo{Intrinsics{572.4, 573.5, 325.3, 242.0}, 0.1};
    for (int i = 0; i < 2; ++i) {
      GtInstance g;
      g.obj_id = 1 + i;
      g.cam_from_model = Rigid3d(RandomRotation(rng), Eigen::Vector3d(Uniform(rng, -100, 100), 10, 800));
      scene.gt[im_id].push_back(g);
      GtInfo info;
      info.bbox_obj = {{10, 20, 30, 40}};
      info.bbox_visib = {{12, 22, 28, 30}};
      info.px_count_all = 900;
      info.px_count_valid = 880;
      info.px_count_visib = 600;
      info.visib_fract = 600.0 / 900.0;
      scene.gt_info[im_id].push_back(info);
    }
  }
  return scene;
}

TEST_CASE("Scene.RoundTrip", "[io]") {
  Rng rng = testing::SeededRng("Scene.RoundTrip");
  testing::TempDir dir;
  const Scene scene = RandomScene(rng);
  WriteScene(scene, dir.path());
  const Scene back = ReadScene(dir.path(), 3);
  REQUIRE(back.camera.size() == 3);
  CHECK(back.camera.at(4).k.fx == 572.4);
  CHECK(back.camera.at(4).k.cy == 242.0);
  CHECK(back.camera.at(4).depth_scale == 0.1);
  REQUIRE(back.gt.at(17).size() == 2);
  for (const auto& [im_id, gts] : scene.gt) {
    for (size_t i = 0; i < gts.size(); ++i) {
      const GtInstance& b = back.gt.at(im_id)[i];
      CHECK(b.obj_id == gts[i].obj_id);
      CHECK(b.cam_from_model.rotation == gts[i].cam_from_model.rotation);  // JSON keeps 17 digits
      CHECK(b.cam_from_model.translation == gts[i].cam_from_model.translation);
      const GtInfo& bi = back.gt_info.at(im_id)[i];
      CHECK(bi.bbox_visib == scene.gt_info.at(im_id)[i].bbox_visib);
      CHECK(bi.px_count_visib == 600);
      CHECK(bi.visib_fract == scene.gt_info.at(im_id)[i].visib_fract);
    }
  }
}

TEST_CASE("Scene.Errors", "[io]") {
  testing::TempDir dir;
  const std::string gt = dir.File("scene_gt.json");
  const std::string cam = dir.File("scene_camera.json");
  WriteFileAtomic(gt, R"({"5": [{"obj_id": 1, "cam_R_m2c": [1,0,0,0,1,0,0,0], "cam_t_m2c": [0,0,500]}]})");
  REQUIRE_THROWS_WITH(ReadSceneGt(gt, 2), Contains(gt) && Contains("scene 2, image 5, instance 0") &&
                                              Contains("'cam_R_m2c': expected 9 numbers, got 8"));
  WriteFileAtomic(gt, R"({"5": [{"obj_id": 1, "cam_R_m2c": [1,0,0,0,1,0,0,0,1], "cam_t_m2c": [0,0]}]})");
  REQUIRE_THROWS_WITH(ReadSceneGt(gt, 2), Contains("'cam_t_m2c': expected 3 numbers, got 2"));
  WriteFileAtomic(gt, R"({"5": [{"obj_id": 1, "cam_R_m2c": [1,0,0,0,1,0,0,0,1], "cam_t_m2c": [0,0,"a"]}]})");
  REQUIRE_THROWS_WITH(ReadSceneGt(gt, 2), Contains("'cam_t_m2c': expected a number"));
  WriteFileAtomic(gt, R"({"5": [{"obj_id": 1, "cam_R_m2c": [1,0,0,0,1,0,0,0,1], "cam_t_m2c": [0,0,NaN]}]})");
  REQUIRE_THROWS_WITH(ReadSceneGt(gt, 2), Contains(gt) && Contains("invalid JSON"));
  WriteFileAtomic(gt, R"({"5": [{"obj_id": 1, "cam_R_m2c": [1,0,0,0,1,0,0,0,1], "cam_t_m2c": [0,0,1e999]}]})");
  REQUIRE_THROWS_WITH(ReadSceneGt(gt, 2), Contains(gt) && Contains("number overflow"));
  WriteFileAtomic(gt, R"({"5": [{"obj_id": 1, "cam_R_m2c": [1,0,0,0,2,0,0,0,1], "cam_t_m2c": [0,0,1]}]})");
  REQUIRE_THROWS_WITH(ReadSceneGt(gt, 2), Contains("'cam_R_m2c': not a rotation matrix"));
  WriteFileAtomic(gt, R"({"5": [{"cam_R_m2c": [1,0,0,0,1,0,0,0,1], "cam_t_m2c": [0,0,1]}]})");
  REQUIRE_THROWS_WITH(ReadSceneGt(gt, 2), Contains("'obj_id': missing"));
  WriteFileAtomic(gt, R"({"5": [{"obj_id": 1, "cam_R_m2c": [1,0,0,0,1,0,0,0,1], "cam_t_m)");
  REQUIRE_THROWS_WITH(ReadSceneGt(gt, 2), Contains(gt) && Contains("truncated or garbled"));

  WriteFileAtomic(cam, R"({"5": {"depth_scale": 1.0}})");
  REQUIRE_THROWS_WITH(ReadSceneCamera(cam, 2),
                      Contains(cam) && Contains("scene 2, image 5") && Contains("'cam_K': missing"));
  WriteFileAtomic(cam, R"({"5": {"cam_K": [500, 1, 320, 0, 500, 240, 0, 0, 1]}})");
  REQUIRE_THROWS_WITH(ReadSceneCamera(cam, 2), Contains("'cam_K': expected [fx, 0, cx"));
  // An image of scene_gt without a camera.
  WriteFileAtomic(cam, R"({"6": {"cam_K": [500, 0, 320, 0, 500, 240, 0, 0, 1]}})");
  WriteFileAtomic(gt, R"({"5": [{"obj_id": 1, "cam_R_m2c": [1,0,0,0,1,0,0,0,1], "cam_t_m2c": [0,0,1]}]})");
  REQUIRE_THROWS_WITH(ReadScene(dir.path(), 2), Contains(cam) && Contains("image 5") && Contains("'cam_K': missing"));
  // scene_gt_info listing a different number of instances.
  WriteFileAtomic(cam, R"({"5": {"cam_K": [500, 0, 320, 0, 500, 240, 0, 0, 1]}})");
  WriteFileAtomic(dir.File("scene_gt_info.json"), R"({"5": []})");
  REQUIRE_THROWS_WITH(ReadScene(dir.path(), 2), Contains("scene_gt_info.json") && Contains("lists 0 instances"));
  WriteFileAtomic(dir.File("scene_gt_info.json"), R"({"5": [{"bbox_obj": [1,2,3,4]}]})");
  REQUIRE_THROWS_WITH(ReadScene(dir.path(), 2), Contains("instance 0") && Contains("'bbox_visib': missing"));
}

TEST_CASE("Targets.RoundTripAndErrors", "[io]") {
  testing::TempDir dir;
  const std::vector<Target> targets = {{1, 3, 5, 2}, {2, 0, 1, 1}};
  WriteTargets(targets, dir.File("t.json"));
  const std::vector<Target> back = ReadTargets(dir.File("t.json"));
  REQUIRE(back.size() == 2);
  CHECK((back[0].scene_id == 1 && back[0].im_id == 3 && back[0].obj_id == 5 && back[0].inst_count == 2));
  CHECK((back[1].scene_id == 2 && back[1].im_id == 0 && back[1].obj_id == 1 && back[1].inst_count == 1));
  WriteFileAtomic(dir.File("t.json"), R"([{"scene_id": 1, "im_id": 3, "obj_id": 5, "inst_count": 2},
                                          {"scene_id": 1, "im_id": 3.5, "obj_id": 5, "inst_count": 2}])");
  REQUIRE_THROWS_WITH(ReadTargets(dir.File("t.json")),
                      Contains("target 1") && Contains("'im_id': expected an integer"));
  WriteFileAtomic(dir.File("t.json"), R"([{"scene_id": 1, "im_id": 3, "obj_id": 5}])");
  REQUIRE_THROWS_WITH(ReadTargets(dir.File("t.json")), Contains("target 0") && Contains("'inst_count': missing"));
  WriteFileAtomic(dir.File("t.json"), R"([{"scene_id": 1, "im_id": 3, "obj_id": 5, "inst_count": 2})");
  REQUIRE_THROWS_WITH(ReadTargets(dir.File("t.json")), Contains("invalid JSON"));
}

TEST_CASE("ImageList.RoundTripAndErrors", "[io]") {
  testing::TempDir dir;
  WriteImageList({{1, 2}, {3, 40}}, dir.File("list.txt"));
  const std::vector<FrameId> back = ReadImageList(dir.File("list.txt"));
  REQUIRE(back.size() == 2);
  CHECK((back[1] == FrameId{3, 40}));
  WriteFileAtomic(dir.File("list.txt"), "# comment\n1 2\n\n3\n");
  REQUIRE_THROWS_WITH(ReadImageList(dir.File("list.txt")), Contains("line 4") && Contains("'im_id'"));
  WriteFileAtomic(dir.File("list.txt"), "1 2 3\n");
  REQUIRE_THROWS_WITH(ReadImageList(dir.File("list.txt")), Contains("line 1") && Contains("exactly two integers"));
  WriteFileAtomic(dir.File("list.txt"), "a 2\n");
  REQUIRE_THROWS_WITH(ReadImageList(dir.File("list.txt")), Contains("'scene_id'"));
}

}  // namespace
}  // namespace ppc

#include "core/io/bop/dataset.h"

#include "core/io/bop/camera.h"
#include "core/io/bop/targets.h"

#include <catch2/catch.hpp>
#include <filesystem>

#include "core/util/errors.h"
#include "core/util/fs.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::EndsWith;

void MakeDataset(const std::string& root) {
  ModelsInfo info;
  info[1] = ObjectInfo{1, 100.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), {}, {}};
  info[2] = ObjectInfo{2, 50.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), {}, {}};
  WriteModelsInfo(info, root + "/models/models_info.json");
  for (int scene_id : {2, 11}) {
    Scene scene;
    scene.scene_id = scene_id;
    scene.camera[0] = CameraInfo{Intrinsics{500, 500, 320, 240}, 1.0};
    scene.gt[0] = {GtInstance{1, Rigid3d(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 500))}};
    const std::string dir = root + "/test/" + SixDigits(scene_id);
    WriteScene(scene, dir);
  }
  WriteFileAtomic(root + "/test/000002/rgb/000000.png", "not read");
  WriteFileAtomic(root + "/test/000011/gray/000000.jpg", "not read");
  EnsureDirectory(root + "/test/notascene");
  EnsureDirectory(root + "/test/12345");
}

TEST_CASE("BopDataset.Nominal", "[io]") {
  testing::TempDir dir;
  MakeDataset(dir.path());
  const BopDataset ds(dir.path());
  CHECK(ds.models_info().size() == 2);
  CHECK(ds.object_info(2).diameter_mm == 50.0);
  CHECK_THAT(ds.ModelPath(2), EndsWith("/models/obj_000002.ply"));
  CHECK(ds.SceneIds("test") == std::vector<int>{2, 11});
  const Scene& s = ds.LoadScene("test", 11);
  CHECK(s.scene_id == 11);
  CHECK(&ds.LoadScene("test", 11) == &s);  // cached
  CHECK(s.gt.at(0).at(0).cam_from_model.translation.z() == 500.0);
  CHECK_THAT(ds.RgbPath("test", 2, 0), EndsWith("test/000002/rgb/000000.png"));
  CHECK_THAT(ds.RgbPath("test", 11, 0), EndsWith("test/000011/gray/000000.jpg"));
  CHECK_THAT(ds.MaskPath("test", 2, 7, 3), EndsWith("test/000002/mask/000007_000003.png"));
  CHECK_THAT(ds.MaskVisibPath("test", 2, 7, 3), EndsWith("test/000002/mask_visib/000007_000003.png"));
}

TEST_CASE("BopDataset.Errors", "[io]") {
  testing::TempDir dir;
  REQUIRE_THROWS_WITH(BopDataset(dir.File("nothing")), Contains("is not a directory"));
  REQUIRE_THROWS_WITH(BopDataset(dir.path()), Contains("models_info.json"));
  MakeDataset(dir.path());
  const BopDataset ds(dir.path());
  REQUIRE_THROWS_WITH(ds.SceneIds("val"), Contains("no split folder") && Contains("--split"));
  REQUIRE_THROWS_WITH(ds.LoadScene("test", 3), Contains("no scene folder"));
  REQUIRE_THROWS_WITH(ds.ModelPath(9), Contains("models_info.json: no object 9"));
  REQUIRE_THROWS_WITH(ds.RgbPath("test", 2, 1), Contains("no image for scene 2, image 1"));
  // A GT obj_id with no model.
  Scene scene;
  scene.camera[4] = CameraInfo{Intrinsics{500, 500, 320, 240}, 1.0};
  scene.gt[4] = {GtInstance{1, Rigid3d()}, GtInstance{8, Rigid3d()}};
  WriteScene(scene, dir.path() + "/test/000005");
  REQUIRE_THROWS_WITH(ds.LoadScene("test", 5), Contains("scene_gt.json") && Contains("scene 5, image 4, instance 1") &&
                                                   Contains("'obj_id': object 8 has no model"));
  REQUIRE_THROWS_AS(ds.LoadScene("test", 5), IoError);  // not cached after a failure
}

TEST_CASE("BopDataset.RootFiles", "[io]") {
  testing::TempDir dir;
  MakeDataset(dir.path());
  const BopDataset ds(dir.path());
  CHECK_THAT(ds.DepthPath("test", 2, 7), EndsWith("test/000002/depth/000007.png"));
  CHECK(TargetsFileName("test") == "test_targets_bop19.json");
  CHECK(TargetsFileName("train_synth") == "train_synth_targets_bop19.json");
  REQUIRE_THROWS_WITH(ds.TargetsPath("test"), Contains(dir.File("test_targets_bop19.json")) &&
                                                  Contains(dir.File("test/test_targets_bop19.json")));
  // Splits ppc wrote before keep the file inside the split; it is still found.
  WriteTargets({{2, 0, 1, 1}}, dir.File("test/test_targets_bop19.json"));
  CHECK(ds.TargetsPath("test") == dir.File("test/test_targets_bop19.json"));
  // BOP's place, the dataset root, comes first.
  WriteTargets({{11, 0, 1, 1}, {2, 0, 1, 1}}, dir.File("test_targets_bop19.json"));
  CHECK(ds.TargetsPath("test") == dir.File("test_targets_bop19.json"));
  CHECK(ReadTargets(ds.TargetsPath("test")).size() == 2);

  DatasetCamera camera;
  camera.k = Intrinsics{572.4114, 573.57043, 325.2611, 242.04899};
  camera.width = 640;
  camera.height = 480;
  camera.depth_scale = 0.1;
  WriteDatasetCamera(camera, ds.CameraPath());
  CHECK(ReadFile(ds.CameraPath()).find("\"cx\": 325.2611") != std::string::npos);
  const DatasetCamera back = ReadDatasetCamera(ds.CameraPath());
  CHECK(SameIntrinsics(back, camera));
  CHECK(back.depth_scale == 0.1);
  camera.width = 641;
  CHECK_FALSE(SameIntrinsics(back, camera));
  WriteFileAtomic(ds.CameraPath(), R"({"cx": 1, "cy": 2, "fx": 3, "fy": 4, "width": 10})");
  REQUIRE_THROWS_WITH(ReadDatasetCamera(ds.CameraPath()), Contains("camera.json") && Contains("'height': missing"));
  WriteFileAtomic(ds.CameraPath(), R"({"cx": 1, "cy": 2, "fx": -3, "fy": 4, "width": 10, "height": 5})");
  REQUIRE_THROWS_WITH(ReadDatasetCamera(ds.CameraPath()), Contains("'fx': must be positive"));
}

}  // namespace
}  // namespace ppc

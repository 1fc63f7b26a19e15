#include "tests/support/synthetic_bop.h"

#include "core/io/bop/dataset.h"
#include "core/io/image.h"
#include "core/util/check.h"
#include "core/util/fs.h"

namespace ppc::testing {

cv::Mat BlackImage(int width, int height) { return cv::Mat(height, width, CV_8UC3, cv::Scalar::all(0)); }

Mesh CornerTetrahedron() {
  Mesh m;
  m.vertices.resize(3, 4);
  m.vertices << 0, 100, 0, 0, 0, 0, 100, 0, 0, 0, 0, 100;
  m.faces.resize(3, 4);
  m.faces << 0, 0, 0, 1, 1, 2, 3, 2, 2, 3, 1, 3;
  m.colors = Eigen::Matrix3Xf::Constant(3, 4, 0.5f);
  m.ComputeNormals();
  return m;
}

SyntheticBop& SyntheticBop::AddObject(int obj_id, const Mesh& mesh, ObjectInfo info) {
  info.obj_id = obj_id;
  if (info.diameter_mm == 0.0) info.diameter_mm = mesh.ComputeDiameter();
  meshes_[obj_id] = mesh;
  info_[obj_id] = info;
  return *this;
}

SyntheticBop& SyntheticBop::SetCamera(const DatasetCamera& camera) {
  has_camera_ = true;
  camera_ = camera;
  return *this;
}

SyntheticBop& SyntheticBop::AddImage(const std::string& split, int scene_id, int im_id, SyntheticImage image) {
  PPC_CHECK(image.gt_info.empty() || image.gt_info.size() == image.gt.size());
  PPC_CHECK(image.masks_visib.empty() || image.masks_visib.size() == image.gt.size());
  scenes_[{split, scene_id}].insert_or_assign(im_id, std::move(image));
  return *this;
}

const std::string& SyntheticBop::Write() const {
  PPC_CHECK(!meshes_.empty());
  EnsureDirectory(root_ + "/models");
  for (const auto& [obj_id, mesh] : meshes_) WritePly(mesh, root_ + "/models/obj_" + SixDigits(obj_id) + ".ply");
  WriteModelsInfo(info_, root_ + "/models/models_info.json");
  if (has_camera_) WriteDatasetCamera(camera_, root_ + "/camera.json");
  for (const auto& [key, images] : scenes_) {
    const std::string dir = root_ + "/" + key.first + "/" + SixDigits(key.second);
    Scene scene;
    scene.scene_id = key.second;
    for (const auto& [im_id, image] : images) {
      scene.camera[im_id] = CameraInfo{image.k, image.depth_scale};
      scene.gt[im_id] = image.gt;
      if (!image.gt_info.empty()) scene.gt_info[im_id] = image.gt_info;
      if (!image.rgb.empty()) WriteImage(image.rgb, dir + "/rgb/" + SixDigits(im_id) + ".png");
      for (size_t i = 0; i < image.masks_visib.size(); ++i) {
        WriteImage(image.masks_visib[i],
                   dir + "/mask_visib/" + SixDigits(im_id) + "_" + SixDigits(static_cast<int>(i)) + ".png");
      }
    }
    WriteScene(scene, dir);
  }
  return root_;
}

}  // namespace ppc::testing

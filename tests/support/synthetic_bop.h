// The one builder of small BOP datasets for the tests: models/ (PLY meshes and models_info.json),
// camera.json, and split scenes (scene_camera, scene_gt, scene_gt_info, rgb, mask_visib), written
// by ppc's own writers so that every reader test reads what ppc writes.
//
//   testing::SyntheticBop bop(dir.path());
//   bop.AddObject(1, MakeGeodesicSphere(3, 50.0, Eigen::Vector3f(-1, -1, -1)));
//   bop.AddImage("test", 1, 0, testing::SyntheticImage(kCam, {GtInstance{1, pose}}, testing::BlackImage()));
//   bop.Write();
#pragma once

#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry/intrinsics.h"
#include "core/io/bop/camera.h"
#include "core/io/bop/models_info.h"
#include "core/io/bop/scene.h"
#include "core/io/mesh.h"

namespace ppc::testing {

// One image of a scene. Empty `gt_info`, `rgb` or `masks_visib` are not written; otherwise
// gt_info and masks_visib hold one entry per instance of `gt`.
struct SyntheticImage {
  explicit SyntheticImage(const Intrinsics& k_in, std::vector<GtInstance> gt_in = {}, cv::Mat rgb_in = {})
      : k(k_in), gt(std::move(gt_in)), rgb(std::move(rgb_in)) {}
  Intrinsics k;
  std::vector<GtInstance> gt;
  std::vector<GtInfo> gt_info;
  cv::Mat rgb;                       // RGB CV_8UC3, written as rgb/IIIIII.png
  std::vector<cv::Mat> masks_visib;  // CV_8UC1, mask_visib/IIIIII_NNNNNN.png
  double depth_scale = 1.0;
};

// A black RGB image (the observed image of tests that do not look at it).
cv::Mat BlackImage(int width = 640, int height = 480);

// The regular tetrahedron-like test solid with corners at 0 and 100 mm on each axis, grey.
Mesh CornerTetrahedron();

class SyntheticBop {
 public:
  explicit SyntheticBop(std::string root) : root_(std::move(root)) {}

  // Object `obj_id` with `mesh`; `info.obj_id` is set, and a zero `info.diameter_mm` becomes the
  // mesh's diameter.
  SyntheticBop& AddObject(int obj_id, const Mesh& mesh, ObjectInfo info = {});
  // camera.json (not written unless set).
  SyntheticBop& SetCamera(const DatasetCamera& camera);
  SyntheticBop& AddImage(const std::string& split, int scene_id, int im_id, SyntheticImage image);

  // Writes everything under the root (precondition: at least one object) and returns the root.
  const std::string& Write() const;
  const ModelsInfo& models_info() const { return info_; }

 private:
  std::string root_;
  std::map<int, Mesh> meshes_;
  ModelsInfo info_;
  bool has_camera_ = false;
  DatasetCamera camera_;
  std::map<std::pair<std::string, int>, std::map<int, SyntheticImage>> scenes_;
};

}  // namespace ppc::testing

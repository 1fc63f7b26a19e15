// One BOP scene folder (<split>/<scene_id:06d>/): scene_camera.json (cam_K row-major 3x3,
// depth_scale), scene_gt.json (per image a list of {obj_id, cam_R_m2c row-major 3x3, cam_t_m2c mm})
// and scene_gt_info.json (per image and GT index: bboxes [x, y, w, h] and pixel counts).
// At this boundary BOP's cam_R_m2c / cam_t_m2c become `cam_from_model`.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "core/geometry/intrinsics.h"
#include "core/geometry/rigid3.h"

namespace ppc {

struct CameraInfo {
  Intrinsics k;              // from cam_K
  double depth_scale = 1.0;  // depth PNG value * depth_scale = depth in mm (optional in the file)
};

struct GtInstance {
  int obj_id = 0;
  Rigid3d cam_from_model;  // cam_R_m2c, cam_t_m2c (mm)
};

struct GtInfo {
  std::array<int, 4> bbox_obj{{-1, -1, -1, -1}};    // x, y, w, h of the full silhouette (px)
  std::array<int, 4> bbox_visib{{-1, -1, -1, -1}};  // x, y, w, h of the visible part (px)
  int px_count_all = 0;                             // silhouette pixels
  int px_count_valid = 0;                           // silhouette pixels with valid depth
  int px_count_visib = 0;                           // visible silhouette pixels
  double visib_fract = 0.0;
};

// The annotations of one scene, keyed by im_id. gt[im][i] and gt_info[im][i] describe the same
// instance i (the "GT index" of mask file names). gt_info may be empty (file absent).
struct Scene {
  int scene_id = 0;
  std::map<int, CameraInfo> camera;
  std::map<int, std::vector<GtInstance>> gt;
  std::map<int, std::vector<GtInfo>> gt_info;
};

// Readers: IoError naming the file, the record ("scene S, image I, instance N") and the field, e.g.
// a missing cam_K, an R with 8 numbers, a non-finite t, garbled JSON. `scene_id` is used only in
// messages (-1: not known).
std::map<int, CameraInfo> ReadSceneCamera(const std::string& path, int scene_id = -1);
std::map<int, std::vector<GtInstance>> ReadSceneGt(const std::string& path, int scene_id = -1);
std::map<int, std::vector<GtInfo>> ReadSceneGtInfo(const std::string& path, int scene_id = -1);

// Reads a scene folder: scene_camera.json and scene_gt.json are required, scene_gt_info.json is
// optional but must list the same instances when present. Every image of scene_gt must have a
// camera.
Scene ReadScene(const std::string& scene_dir, int scene_id);

// Writers in the BOP layout (atomic). Used by ppc_datagen --format bop.
void WriteSceneCamera(const Scene& scene, const std::string& path);
void WriteSceneGt(const Scene& scene, const std::string& path);
void WriteSceneGtInfo(const Scene& scene, const std::string& path);
// Writes the three files into `scene_dir` (scene_gt_info.json only if scene.gt_info is non-empty).
void WriteScene(const Scene& scene, const std::string& scene_dir);

}  // namespace ppc

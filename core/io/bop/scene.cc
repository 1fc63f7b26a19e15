#include "core/io/bop/scene.h"

#include <Eigen/LU>
#include <cmath>
#include <filesystem>

#include "core/geometry/symmetry.h"
#include "core/io/bop/bop_json.h"
#include "core/util/errors.h"

namespace ppc {

using bop_internal::GetInt;
using bop_internal::GetNumber;
using bop_internal::GetNumbers;
using bop_internal::ParseIdKey;
using bop_internal::ThrowFieldError;

namespace {

std::string Record(int scene_id, int im_id, int index = -1) {
  std::string r;
  if (scene_id >= 0) r = "scene " + std::to_string(scene_id) + ", ";
  r += "image " + std::to_string(im_id);
  if (index >= 0) r += ", instance " + std::to_string(index);
  return r;
}

const nlohmann::json& CheckTopObject(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object()) throw IoError(path + ": expected a JSON object keyed by im_id");
  return j;
}

Rigid3d ParsePose(const nlohmann::json& e, const std::string& path, const std::string& record) {
  const std::vector<double> r = GetNumbers(e, "cam_R_m2c", 9, path, record);
  const std::vector<double> t = GetNumbers(e, "cam_t_m2c", 3, path, record);
  Rigid3d pose;
  for (int i = 0; i < 9; ++i) pose.rotation(i / 3, i % 3) = r[i];
  pose.translation = Eigen::Vector3d(t[0], t[1], t[2]);
  double ortho = 0;
  if (!IsRotation(pose.rotation, &ortho)) {
    ThrowFieldError(path, record, "cam_R_m2c", "not a rotation matrix (|R R^T - I| = " + std::to_string(ortho) + ")");
  }
  return pose;
}

std::array<int, 4> ParseBox(const nlohmann::json& e,
                            const char* key,
                            const std::string& path,
                            const std::string& record) {
  const std::vector<double> b = GetNumbers(e, key, 4, path, record);
  std::array<int, 4> out{};
  for (int i = 0; i < 4; ++i) {
    if (b[i] != std::floor(b[i])) ThrowFieldError(path, record, key, "expected integers");
    out[i] = static_cast<int>(b[i]);
  }
  return out;
}

nlohmann::json PoseJson(const GtInstance& g) {
  std::vector<double> r(9), t(3);
  for (int i = 0; i < 9; ++i) r[i] = g.cam_from_model.rotation(i / 3, i % 3);
  for (int i = 0; i < 3; ++i) t[i] = g.cam_from_model.translation(i);
  return {{"cam_R_m2c", r}, {"cam_t_m2c", t}, {"obj_id", g.obj_id}};
}

}  // namespace

std::map<int, CameraInfo> ReadSceneCamera(const std::string& path, int scene_id) {
  const nlohmann::json j = bop_internal::ReadJsonFile(path, "is the scene folder complete?");
  std::map<int, CameraInfo> out;
  for (const auto& [key, e] : CheckTopObject(j, path).items()) {
    const int im_id = ParseIdKey(key, path, "im_id");
    const std::string record = Record(scene_id, im_id);
    const std::vector<double> k = GetNumbers(e, "cam_K", 9, path, record);
    if (k[1] != 0 || k[3] != 0 || k[6] != 0 || k[7] != 0 || k[8] != 1 || k[0] <= 0 || k[4] <= 0) {
      ThrowFieldError(path, record, "cam_K", "expected [fx, 0, cx, 0, fy, cy, 0, 0, 1] with fx, fy > 0 (no skew)");
    }
    CameraInfo cam;
    cam.k = Intrinsics{k[0], k[4], k[2], k[5]};
    if (e.contains("depth_scale")) {
      cam.depth_scale = GetNumber(e, "depth_scale", path, record);
      if (cam.depth_scale <= 0) ThrowFieldError(path, record, "depth_scale", "must be positive");
    }
    out[im_id] = cam;
  }
  return out;
}

namespace {

// The per-image instance lists of scene_gt.json / scene_gt_info.json: {"im_id": [record, ...]}.
// `parse(json, record_name)` turns one record into a T; errors name the file, image and index.
template <typename T, typename Parse>
std::map<int, std::vector<T>> ReadInstanceLists(const std::string& path, int scene_id, Parse parse) {
  const nlohmann::json j = bop_internal::ReadJsonFile(path, "is the scene folder complete?");
  std::map<int, std::vector<T>> out;
  for (const auto& [key, list] : CheckTopObject(j, path).items()) {
    const int im_id = ParseIdKey(key, path, "im_id");
    if (!list.is_array()) throw IoError(path + ": " + Record(scene_id, im_id) + ": expected a list of instances");
    std::vector<T>& items = out[im_id];
    for (size_t i = 0; i < list.size(); ++i) {
      items.push_back(parse(list[i], Record(scene_id, im_id, static_cast<int>(i))));
    }
  }
  return out;
}

}  // namespace

std::map<int, std::vector<GtInstance>> ReadSceneGt(const std::string& path, int scene_id) {
  return ReadInstanceLists<GtInstance>(path, scene_id, [&path](const nlohmann::json& e, const std::string& record) {
    GtInstance g;
    g.obj_id = GetInt(e, "obj_id", path, record);
    g.cam_from_model = ParsePose(e, path, record);
    return g;
  });
}

std::map<int, std::vector<GtInfo>> ReadSceneGtInfo(const std::string& path, int scene_id) {
  return ReadInstanceLists<GtInfo>(path, scene_id, [&path](const nlohmann::json& e, const std::string& record) {
    GtInfo g;
    g.bbox_obj = ParseBox(e, "bbox_obj", path, record);
    g.bbox_visib = ParseBox(e, "bbox_visib", path, record);
    g.px_count_all = GetInt(e, "px_count_all", path, record);
    g.px_count_valid = GetInt(e, "px_count_valid", path, record);
    g.px_count_visib = GetInt(e, "px_count_visib", path, record);
    g.visib_fract = GetNumber(e, "visib_fract", path, record);
    return g;
  });
}

Scene ReadScene(const std::string& scene_dir, int scene_id) {
  Scene scene;
  scene.scene_id = scene_id;
  const std::string camera_path = scene_dir + "/scene_camera.json";
  const std::string gt_path = scene_dir + "/scene_gt.json";
  const std::string info_path = scene_dir + "/scene_gt_info.json";
  scene.camera = ReadSceneCamera(camera_path, scene_id);
  scene.gt = ReadSceneGt(gt_path, scene_id);
  if (std::filesystem::exists(info_path)) scene.gt_info = ReadSceneGtInfo(info_path, scene_id);
  for (const auto& [im_id, gts] : scene.gt) {
    if (!scene.camera.count(im_id)) {
      throw IoError(camera_path + ": scene " + std::to_string(scene_id) + ", image " + std::to_string(im_id) +
                    ": field 'cam_K': missing (image listed in " + gt_path + ")");
    }
    if (!scene.gt_info.empty()) {
      const auto it = scene.gt_info.find(im_id);
      const size_t n = it == scene.gt_info.end() ? 0 : it->second.size();
      if (n != gts.size()) {
        throw IoError(info_path + ": scene " + std::to_string(scene_id) + ", image " + std::to_string(im_id) +
                      ": lists " + std::to_string(n) + " instances, scene_gt.json lists " + std::to_string(gts.size()));
      }
    }
  }
  return scene;
}

void WriteSceneCamera(const Scene& scene, const std::string& path) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [im_id, cam] : scene.camera) {
    const Intrinsics& k = cam.k;
    j[std::to_string(im_id)] = {{"cam_K", {k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0}},
                                {"depth_scale", cam.depth_scale}};
  }
  bop_internal::WriteJsonAtomic(j, path);
}

void WriteSceneGt(const Scene& scene, const std::string& path) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [im_id, gts] : scene.gt) {
    nlohmann::json list = nlohmann::json::array();
    for (const GtInstance& g : gts) list.push_back(PoseJson(g));
    j[std::to_string(im_id)] = list;
  }
  bop_internal::WriteJsonAtomic(j, path);
}

void WriteSceneGtInfo(const Scene& scene, const std::string& path) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [im_id, infos] : scene.gt_info) {
    nlohmann::json list = nlohmann::json::array();
    for (const GtInfo& g : infos) {
      list.push_back({{"bbox_obj", g.bbox_obj},
                      {"bbox_visib", g.bbox_visib},
                      {"px_count_all", g.px_count_all},
                      {"px_count_valid", g.px_count_valid},
                      {"px_count_visib", g.px_count_visib},
                      {"visib_fract", g.visib_fract}});
    }
    j[std::to_string(im_id)] = list;
  }
  bop_internal::WriteJsonAtomic(j, path);
}

void WriteScene(const Scene& scene, const std::string& scene_dir) {
  WriteSceneCamera(scene, scene_dir + "/scene_camera.json");
  WriteSceneGt(scene, scene_dir + "/scene_gt.json");
  if (!scene.gt_info.empty()) WriteSceneGtInfo(scene, scene_dir + "/scene_gt_info.json");
}

}  // namespace ppc

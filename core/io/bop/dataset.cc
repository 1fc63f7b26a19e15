#include "core/io/bop/dataset.h"

#include "core/io/bop/depth.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "core/util/errors.h"

namespace fs = std::filesystem;

namespace ppc {

std::string SixDigits(int id) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%06d", id);
  return buf;
}

BopDataset::BopDataset(const std::string& root, const std::string& models_subdir) : root_(root) {
  if (!fs::is_directory(root)) {
    throw IoError("BOP dataset root " + root + " is not a directory; is --dataset right?");
  }
  std::string sub = models_subdir;
  if (sub.empty())
    sub =
        fs::exists(root + "/models/models_info.json") || !fs::exists(root + "/models_eval") ? "models" : "models_eval";
  models_dir_ = root + "/" + sub;
  models_info_ = ReadModelsInfo(models_dir_ + "/models_info.json");
}

const ObjectInfo& BopDataset::object_info(int obj_id) const& {
  const auto it = models_info_.find(obj_id);
  if (it == models_info_.end()) {
    throw IoError(models_dir_ + "/models_info.json: no object " + std::to_string(obj_id) +
                  "; is the obj_id right for this dataset?");
  }
  return it->second;
}

std::string BopDataset::ModelPath(int obj_id) const {
  object_info(obj_id);
  return models_dir_ + "/obj_" + SixDigits(obj_id) + ".ply";
}

std::vector<int> BopDataset::SceneIds(const std::string& split) const { return ListSceneIds(root_ + "/" + split); }

std::vector<int> ListSceneIds(const std::string& dir) {
  if (!fs::is_directory(dir)) {
    throw IoError("no split folder " + dir + "; is --split one of the dataset's folders (test, train, ...)?");
  }
  std::vector<int> ids;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || name.size() != 6 ||
        !std::all_of(name.begin(), name.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      continue;
    }
    ids.push_back(std::stoi(name));
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::string BopDataset::SceneDir(const std::string& split, int scene_id) const {
  return root_ + "/" + split + "/" + SixDigits(scene_id);
}

const Scene& BopDataset::LoadScene(const std::string& split, int scene_id) const& {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& slot = cache_[{split, scene_id}];
  if (slot) return *slot;
  const std::string dir = SceneDir(split, scene_id);
  if (!fs::is_directory(dir)) {
    cache_.erase({split, scene_id});
    throw IoError("no scene folder " + dir + "; is scene " + std::to_string(scene_id) + " in split " + split + "?");
  }
  auto scene = std::make_unique<Scene>(ReadScene(dir, scene_id));
  for (const auto& [im_id, gts] : scene->gt) {
    for (size_t i = 0; i < gts.size(); ++i) {
      if (!models_info_.count(gts[i].obj_id)) {
        cache_.erase({split, scene_id});
        throw IoError(dir + "/scene_gt.json: scene " + std::to_string(scene_id) + ", image " + std::to_string(im_id) +
                      ", instance " + std::to_string(i) + ": field 'obj_id': object " + std::to_string(gts[i].obj_id) +
                      " has no model in " + models_dir_ + "/models_info.json");
      }
    }
  }
  slot = std::move(scene);
  return *slot;
}

std::string BopDataset::RgbPath(const std::string& split, int scene_id, int im_id) const {
  return FindImagePath(SceneDir(split, scene_id), scene_id, im_id);
}

std::string FindImagePath(const std::string& base, int scene_id, int im_id) {
  std::string tried;
  for (const char* folder : {"rgb", "gray"}) {
    for (const char* ext : {".png", ".jpg"}) {
      const std::string path = base + "/" + folder + "/" + SixDigits(im_id) + ext;
      if (fs::exists(path)) return path;
      tried += (tried.empty() ? "" : ", ") + path;
    }
  }
  throw IoError("no image for scene " + std::to_string(scene_id) + ", image " + std::to_string(im_id) + " (tried " +
                tried + ")");
}

std::string BopDataset::MaskPath(const std::string& split, int scene_id, int im_id, int gt_index) const {
  return SceneDir(split, scene_id) + "/mask/" + SixDigits(im_id) + "_" + SixDigits(gt_index) + ".png";
}

std::string BopDataset::MaskVisibPath(const std::string& split, int scene_id, int im_id, int gt_index) const {
  return SceneDir(split, scene_id) + "/mask_visib/" + SixDigits(im_id) + "_" + SixDigits(gt_index) + ".png";
}

std::string BopDataset::DepthPath(const std::string& split, int scene_id, int im_id) const {
  return ppc::DepthPath(SceneDir(split, scene_id), im_id);
}

std::string BopDataset::CameraPath() const { return root_ + "/camera.json"; }

std::string BopDataset::TargetsPath(const std::string& split) const {
  const std::string found = FindTargetsPath(root_, split);
  if (!found.empty()) return found;
  throw IoError("no targets file for split " + split + ": neither " + root_ + "/" + TargetsFileName(split) + " nor " +
                root_ + "/" + split +
                "/test_targets_bop19.json exists; is --split right, or pass the targets file itself?");
}

std::string FindTargetsPath(const std::string& root, const std::string& split) {
  for (const std::string& path :
       {root + "/" + TargetsFileName(split), root + "/" + split + "/test_targets_bop19.json"}) {
    if (fs::exists(path)) return path;
  }
  return "";
}

std::string TargetsFileName(const std::string& split) { return split + "_targets_bop19.json"; }

}  // namespace ppc

// A BOP dataset on disk: <root>/models/ (or models_eval/) with models_info.json and
// obj_XXXXXX.ply, and split folders named by the user (test, train, train_pbr, ...) holding
// six-digit scene folders with rgb/ or gray/ images (.png or .jpg), mask/ and mask_visib/
// ({im_id:06d}_{gt_index:06d}.png) and the scene JSON files (core/io/bop/scene.h).
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/io/bop/models_info.h"
#include "core/io/bop/scene.h"

namespace ppc {

class BopDataset {
 public:
  // Opens `root` and reads <root>/<models_subdir>/models_info.json. An empty `models_subdir`
  // picks "models", else "models_eval". IoError if the root or models_info.json is missing.
  explicit BopDataset(const std::string& root, const std::string& models_subdir = "");

  // The references below live as long as the dataset: on a temporary (`BopDataset(root).LoadScene(...)`)
  // they would dangle, so those calls do not compile (the deleted && overloads; found by ASan).
  const std::string& root() const& { return root_; }
  const ModelsInfo& models_info() const& { return models_info_; }
  // Info of one object; IoError naming models_info.json if obj_id is not listed there.
  const ObjectInfo& object_info(int obj_id) const&;
  const std::string& root() const&& = delete;
  const ModelsInfo& models_info() const&& = delete;
  const ObjectInfo& object_info(int obj_id) const&& = delete;
  // <root>/<models>/obj_{obj_id:06d}.ply; IoError if obj_id has no entry in models_info.json.
  std::string ModelPath(int obj_id) const;

  // Sorted ids of the six-digit scene folders in <root>/<split>; IoError if the split is missing.
  std::vector<int> SceneIds(const std::string& split) const;
  // Reads (once; later calls return the cache) a scene. IoError as ReadScene, and for a GT obj_id
  // that models_info.json does not list. Thread-safe; the reference stays valid.
  const Scene& LoadScene(const std::string& split, int scene_id) const&;
  const Scene& LoadScene(const std::string& split, int scene_id) const&& = delete;

  // <root>/<split>/<scene:06d>, no check.
  std::string SceneDir(const std::string& split, int scene_id) const;
  // The existing image among rgb/, gray/ x .png, .jpg; IoError listing the tried paths otherwise.
  std::string RgbPath(const std::string& split, int scene_id, int im_id) const;
  // mask/{im_id:06d}_{gt_index:06d}.png and mask_visib/...; paths only, existence not checked.
  std::string MaskPath(const std::string& split, int scene_id, int im_id, int gt_index) const;
  std::string MaskVisibPath(const std::string& split, int scene_id, int im_id, int gt_index) const;
  // depth/{im_id:06d}.png; path only.
  std::string DepthPath(const std::string& split, int scene_id, int im_id) const;

  // <root>/camera.json; path only.
  std::string CameraPath() const;
  // The targets file of `split`: <root>/TargetsFileName(split) as BOP keeps it, else
  // <root>/<split>/test_targets_bop19.json (where ppc_datagen wrote it before); IoError naming both
  // paths if neither exists.
  std::string TargetsPath(const std::string& split) const;

 private:
  std::string root_;
  std::string models_dir_;
  ModelsInfo models_info_;
  mutable std::mutex mutex_;
  mutable std::map<std::pair<std::string, int>, std::unique_ptr<Scene>> cache_;
};

// The root-level targets file name of a split: "test_targets_bop19.json" for "test" (BOP's name),
// "<split>_targets_bop19.json" for any other split (so a synthetic split never replaces the real
// test targets beside it).
std::string TargetsFileName(const std::string& split);

// Sorted ids of the six-digit scene folders in `split_dir`; IoError if it is not a directory.
std::vector<int> ListSceneIds(const std::string& split_dir);
// The existing image of `im_id` in `scene_dir` among rgb/, gray/ x .png, .jpg; IoError naming the
// scene, the image and the tried paths otherwise.
std::string FindImagePath(const std::string& scene_dir, int scene_id, int im_id);
// The targets file of <root>/<split> as BopDataset::TargetsPath looks for it; "" if there is none.
std::string FindTargetsPath(const std::string& root, const std::string& split);

// "000042" for 42 (BOP's six-digit ids).
std::string SixDigits(int id);

}  // namespace ppc

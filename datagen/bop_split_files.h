// The files of a BOP split that ppc_datagen writes (--format bop, and --like): the split folder
// and its dataset root, scene folders built under a temporary name and renamed when complete, the
// per-frame images and annotations, the root camera.json and the split's targets file.
#pragma once

#include <string>
#include <vector>

#include "core/io/bop/camera.h"
#include "core/io/bop/scene.h"
#include "core/io/bop/targets.h"
#include "core/synth/datagen_options.h"
#include "core/synth/frame_generator.h"

namespace ppc {

// ppc extension: the targets of one scene (scene_targets.json in its folder).
inline constexpr const char* kSceneTargetsFile = "scene_targets.json";

// The split folder OUT, its name and its dataset root (OUT's parent).
struct SplitLayout {
  std::string split_dir, split, root;
};
SplitLayout Layout(const std::string& out);

// A fresh temporary folder for scene `scene_id` in `out` (with rgb/, depth/, mask/, mask_visib/),
// after removing the leftovers of killed runs; finished by CommitScene.
std::string BeginScene(const std::string& out, int scene_id);
// Writes scene_camera/scene_gt/scene_gt_info.json and scene_targets.json into `dir` and renames it
// to `final_dir` (a scene folder that exists is complete). IoError naming both paths on failure.
void CommitScene(const Scene& scene,
                 const std::vector<Target>& targets,
                 const std::string& dir,
                 const std::string& final_dir);

// Writes the frame's rgb, depth and masks as image `im_id` into the scene folder `dir` and adds its
// camera, poses and gt_info (every object, in frame order: the GT indices) to `scene`.
void AddFrameFiles(const Frame& frame, int im_id, const std::string& dir, const OutputOptions& output, Scene* scene);

// ROOT/<split>_targets_bop19.json from the scene_targets.json of every finished scene; the copy
// that ppc wrote inside the split before is removed so that no stale list remains.
void WriteAllTargets(const SplitLayout& layout);

// ROOT/camera.json: written if absent; an existing one must have the same intrinsics and size (its
// depth_scale may differ: scene_camera.json gives each image's), else an IoError naming its fields.
// @param what  where `camera` comes from, for the message ("the configured camera (camera.*)")
void WriteRootCamera(const SplitLayout& layout, const DatasetCamera& camera, const std::string& what);

}  // namespace ppc

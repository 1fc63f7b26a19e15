// BOP-split output of ppc_datagen (see shard_plan.h): a scene is written into a temporary folder
// and renamed into place when complete, so a scene folder that exists is finished. OUT is the split;
// its parent is the dataset root, which gets camera.json and the split's targets file as BOP keeps
// them (test_targets_bop19.json for a split named "test").
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/io/bop/camera.h"
#include "core/io/bop/dataset.h"
#include "core/io/bop/gt_info.h"
#include "core/io/bop/scene.h"
#include "core/io/bop/targets.h"
#include "core/io/image.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "core/util/logging.h"
#include "datagen/shard_plan.h"

namespace ppc {
namespace fs = std::filesystem;
namespace {

constexpr const char* kSceneTargets = "scene_targets.json";  // ppc extension: which GT are targets

// The targets of frame f: targets_per_frame of the ids, starting at f mod n (each id equally often).
std::vector<int> TargetsOfFrame(const std::vector<int>& ids, int per_frame, int f) {
  const int n = static_cast<int>(ids.size()), k = std::min(per_frame, n);
  std::vector<int> out;
  for (int j = 0; j < k; ++j) out.push_back(ids[(f + j) % n]);
  return out;
}

void RemoveStaleSceneTemps(const std::string& out, const std::string& prefix) {
  if (!fs::is_directory(out)) return;
  for (const auto& entry : fs::directory_iterator(out)) {
    if (entry.path().filename().string().rfind(prefix, 0) == 0) fs::remove_all(entry.path());
  }
}

void AddFrame(const Frame& frame, int im_id, const std::string& dir, const OutputOptions& output, Scene* scene,
              std::vector<Target>* targets) {
  WriteImage(frame.rgb, dir + "/rgb/" + SixDigits(im_id) + output.rgb_format, output.jpeg_quality);
  WriteImage(frame.depth, dir + "/depth/" + SixDigits(im_id) + ".png");
  scene->camera[im_id].k = frame.k;
  scene->camera[im_id].depth_scale = frame.depth_scale;
  std::map<int, int> count;
  for (size_t i = 0; i < frame.objects.size(); ++i) {
    const FrameObject& o = frame.objects[i];
    const std::string name = SixDigits(im_id) + "_" + SixDigits(static_cast<int>(i)) + ".png";
    WriteImage(o.mask, dir + "/mask/" + name);
    WriteImage(o.mask_visib, dir + "/mask_visib/" + name);
    scene->gt[im_id].push_back({o.obj_id, o.cam_from_model});
    scene->gt_info[im_id].push_back(o.info);
    // A target instance that is hardly visible is no test target, as in BOP's targets files.
    if (static_cast<int>(i) < frame.num_targets && o.info.visib_fract >= kBopTargetMinVisibFract) ++count[o.obj_id];
  }
  for (const auto& [obj_id, n] : count) targets->push_back({scene->scene_id, im_id, obj_id, n});
}

// The split folder OUT, its name and its dataset root (OUT's parent).
struct SplitLayout {
  std::string split_dir, split, root;
};

SplitLayout Layout(const std::string& out) {
  fs::path p = fs::path(out).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();  // a trailing slash
  SplitLayout l;
  l.split_dir = p.string();
  l.split = p.filename().string();
  l.root = p.has_parent_path() ? p.parent_path().string() : ".";
  return l;
}

// ROOT/<split>_targets_bop19.json from the scene_targets.json of every finished scene; the copy
// that ppc wrote inside the split before is removed so that no stale list remains.
void WriteAllTargets(const SplitLayout& l) {
  std::vector<Target> all;
  std::vector<fs::path> scenes;
  for (const auto& entry : fs::directory_iterator(l.split_dir)) {
    if (fs::exists(entry.path() / kSceneTargets)) scenes.push_back(entry.path());
  }
  std::sort(scenes.begin(), scenes.end());
  for (const fs::path& scene : scenes) {
    const auto t = ReadTargets((scene / kSceneTargets).string());
    all.insert(all.end(), t.begin(), t.end());
  }
  WriteTargets(all, l.root + "/" + TargetsFileName(l.split));
  std::error_code ec;
  fs::remove(l.split_dir + "/test_targets_bop19.json", ec);
}

// ROOT/camera.json: written if absent; an existing one must have the same intrinsics and size (its
// depth_scale may differ: scene_camera.json gives each image's).
void WriteRootCamera(const SplitLayout& l, const DatagenOptions& options) {
  DatasetCamera camera;
  camera.k = options.camera.K();
  camera.width = options.camera.width;
  camera.height = options.camera.height;
  camera.depth_scale = options.output.depth_scale;
  const std::string path = l.root + "/camera.json";
  if (!fs::exists(path)) {
    WriteDatasetCamera(camera, path);
    return;
  }
  const DatasetCamera existing = ReadDatasetCamera(path);
  if (!SameIntrinsics(existing, camera)) {
    throw IoError(path + ": fields 'fx', 'fy', 'cx', 'cy', 'width', 'height' differ from the configured camera "
                  "(camera.*); a dataset has one camera: write the split into another dataset root or fix camera.*");
  }
  if (existing.depth_scale != camera.depth_scale) {
    PPC_LOG_INFO("{} keeps depth_scale {}; the split's scene_camera.json files give {}", path,
                 existing.depth_scale, camera.depth_scale);
  }
}

}  // namespace

OutputStats WriteBopSplit(const OutputContext& c) {
  OutputStats stats;
  EnsureDirectory(c.out);
  const SplitLayout layout = Layout(c.out);
  WriteRootCamera(layout, *c.options);
  const uint64_t stream = HashString("bop");
  for (int shard : c.shards) {
    const std::string final_dir = c.out + "/" + SixDigits(shard);
    if (fs::exists(final_dir + "/scene_gt.json")) {
      ++stats.shards_skipped;
      continue;
    }
    const std::string prefix = ".tmp_" + SixDigits(shard) + "_";
    RemoveStaleSceneTemps(c.out, prefix);
    const std::string dir = c.out + "/" + prefix + std::to_string(::getpid());
    for (const char* sub : {"rgb", "depth", "mask", "mask_visib"}) EnsureDirectory(dir + "/" + sub);
    Scene scene;
    scene.scene_id = shard;
    std::vector<Target> targets;
    for (int f = c.plan.Begin(shard); f < c.plan.End(shard); ++f) {
      const auto ids = TargetsOfFrame(c.obj_ids, c.options->output.targets_per_frame, f);
      const Frame frame = c.generator->Generate(ids, DeriveSeed(c.seed, stream, f));
      AddFrame(frame, f - c.plan.Begin(shard), dir, c.options->output, &scene, &targets);
      ++stats.frames;
      stats.occluded_frames += frame.occluded;
      c.progress->Add();
      if (c.on_frame) c.on_frame();
    }
    WriteScene(scene, dir);
    WriteTargets(targets, dir + "/" + kSceneTargets);
    std::error_code ec;
    fs::rename(dir, final_dir, ec);
    if (ec) throw IoError("cannot rename " + dir + " to " + final_dir + ": " + ec.message());
    ++stats.shards_built;
  }
  WriteAllTargets(layout);
  return stats;
}

}  // namespace ppc

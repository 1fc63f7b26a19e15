// BOP-split output of ppc_datagen (see shard_plan.h): a scene is written into a temporary folder
// and renamed into place when complete, so a scene folder that exists is finished.
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/io/bop/dataset.h"
#include "core/io/bop/scene.h"
#include "core/io/bop/targets.h"
#include "core/io/image.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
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

void AddFrame(const Frame& frame, int im_id, const std::string& dir, const std::string& ext, Scene* scene,
              std::vector<Target>* targets) {
  WriteImage(frame.rgb, dir + "/rgb/" + SixDigits(im_id) + ext);
  scene->camera[im_id].k = frame.k;
  std::map<int, int> count;
  for (size_t i = 0; i < frame.objects.size(); ++i) {
    const FrameObject& o = frame.objects[i];
    const std::string name = SixDigits(im_id) + "_" + SixDigits(static_cast<int>(i)) + ".png";
    WriteImage(o.mask, dir + "/mask/" + name);
    WriteImage(o.mask_visib, dir + "/mask_visib/" + name);
    scene->gt[im_id].push_back({o.obj_id, o.cam_from_model});
    GtInfo info;
    info.bbox_obj = o.bbox_obj;
    info.bbox_visib = o.bbox_visib;
    info.px_count_all = o.px_count_all;
    info.px_count_valid = o.px_count_all;  // rendered depth is valid on the whole silhouette
    info.px_count_visib = o.px_count_visib;
    info.visib_fract = o.visib_fract;
    scene->gt_info[im_id].push_back(info);
    if (static_cast<int>(i) < frame.num_targets) ++count[o.obj_id];
  }
  for (const auto& [obj_id, n] : count) targets->push_back({scene->scene_id, im_id, obj_id, n});
}

// OUT/test_targets_bop19.json from the scene_targets.json of every finished scene.
void WriteAllTargets(const std::string& out) {
  std::vector<Target> all;
  std::vector<fs::path> scenes;
  for (const auto& entry : fs::directory_iterator(out)) {
    if (fs::exists(entry.path() / kSceneTargets)) scenes.push_back(entry.path());
  }
  std::sort(scenes.begin(), scenes.end());
  for (const fs::path& scene : scenes) {
    const auto t = ReadTargets((scene / kSceneTargets).string());
    all.insert(all.end(), t.begin(), t.end());
  }
  WriteTargets(all, out + "/test_targets_bop19.json");
}

}  // namespace

OutputStats WriteBopSplit(const OutputContext& c) {
  OutputStats stats;
  EnsureDirectory(c.out);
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
    for (const char* sub : {"rgb", "mask", "mask_visib"}) EnsureDirectory(dir + "/" + sub);
    Scene scene;
    scene.scene_id = shard;
    std::vector<Target> targets;
    for (int f = c.plan.Begin(shard); f < c.plan.End(shard); ++f) {
      const auto ids = TargetsOfFrame(c.obj_ids, c.options->output.targets_per_frame, f);
      const Frame frame = c.generator->Generate(ids, DeriveSeed(c.seed, stream, f));
      AddFrame(frame, f - c.plan.Begin(shard), dir, c.options->output.rgb_format, &scene, &targets);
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
  WriteAllTargets(c.out);
  return stats;
}

}  // namespace ppc

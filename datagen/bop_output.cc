// BOP-split output of ppc_datagen (see shard_plan.h): a scene is written into a temporary folder
// and renamed into place when complete, so a scene folder that exists is finished. OUT is the
// split; its parent is the dataset root, which gets camera.json and the split's targets file as BOP
// keeps them (test_targets_bop19.json for a split named "test"). The files:
// datagen/bop_split_files.h.
#include <filesystem>

#include "core/io/bop/dataset.h"
#include "core/io/bop/gt_info.h"
#include "core/synth/shard_plan.h"
#include "core/util/fs.h"
#include "datagen/bop_output.h"
#include "datagen/bop_split_files.h"

namespace ppc {
namespace fs = std::filesystem;
namespace {

// The targets of frame f: targets_per_frame of the ids, starting at f mod n (each id equally
// often).
std::vector<int> TargetsOfFrame(const std::vector<int>& ids, int per_frame, int f) {
  const int n = static_cast<int>(ids.size()), k = std::min(per_frame, n);
  std::vector<int> out;
  for (int j = 0; j < k; ++j) out.push_back(ids[(f + j) % n]);
  return out;
}

// The targets entries of one written frame: its first num_targets objects that are at least 10 %
// visible, counted per obj_id.
void AddTargets(const Frame& frame, int scene_id, int im_id, std::vector<Target>* targets) {
  std::map<int, int> count;
  // A target instance that is hardly visible is no test target, as in BOP's targets files.
  for (int i = 0; i < frame.num_targets; ++i) {
    if (frame.objects[i].info.visib_fract >= kBopTargetMinVisibFract) ++count[frame.objects[i].obj_id];
  }
  for (const auto& [obj_id, n] : count) targets->push_back({scene_id, im_id, obj_id, n});
}

DatasetCamera ConfiguredCamera(const DatagenOptions& options) {
  DatasetCamera camera;
  camera.k = options.camera.K();
  camera.width = options.camera.width;
  camera.height = options.camera.height;
  camera.depth_scale = options.output.depth_scale;
  return camera;
}

}  // namespace

OutputStats WriteBopSplit(const OutputContext& c) {
  OutputStats stats;
  EnsureDirectory(c.out);
  const SplitLayout layout = Layout(c.out);
  WriteRootCamera(layout, ConfiguredCamera(*c.options), "the configured camera (camera.*)");
  const uint64_t stream = HashString("bop");
  for (int shard : c.shards) {
    const std::string final_dir = c.out + "/" + SixDigits(shard);
    if (fs::exists(final_dir + "/scene_gt.json")) {
      ++stats.shards_skipped;
      continue;
    }
    const std::string dir = BeginScene(c.out, shard);
    Scene scene;
    scene.scene_id = shard;
    std::vector<Target> targets;
    for (int f = c.plan.Begin(shard); f < c.plan.End(shard); ++f) {
      const auto ids = TargetsOfFrame(c.obj_ids, c.options->output.targets_per_frame, f);
      const Frame frame = c.generator->Generate(ids, DeriveSeed(c.seed, stream, f));
      const int im_id = f - c.plan.Begin(shard);
      AddFrameFiles(frame, im_id, dir, c.options->output, &scene);
      AddTargets(frame, shard, im_id, &targets);
      ++stats.frames;
      stats.occluded_frames += frame.occluded;
      c.progress->Add();
      if (c.on_frame) c.on_frame();
    }
    CommitScene(scene, targets, dir, final_dir);
    ++stats.shards_built;
  }
  WriteAllTargets(layout);
  return stats;
}

}  // namespace ppc

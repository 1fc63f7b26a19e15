// HDF5 output of ppc_datagen (see shard_plan.h).
#include <algorithm>
#include <filesystem>

#include "core/io/shards/manifest.h"
#include "core/io/shards/shard_reader.h"
#include "core/io/shards/shard_writer.h"
#include "core/synth/shard_plan.h"
#include "core/util/errors.h"
#include "core/util/logging.h"

namespace ppc {
namespace {

ShardSample ToSample(const Frame& frame) {
  const FrameObject& target = frame.objects.at(0);
  ShardSample s;
  s.rgb = frame.rgb;
  s.mask = target.mask;
  s.mask_visib = target.mask_visib;
  s.k = frame.k;
  s.obj_id = target.obj_id;
  s.cam_from_model = target.cam_from_model;
  for (size_t i = 1; i < frame.objects.size(); ++i) {
    s.occluder_ids.push_back(frame.objects[i].obj_id);
    s.occluder_poses.push_back(frame.objects[i].cam_from_model);
  }
  s.bbox_obj = target.info.bbox_obj;
  s.bbox_visib = target.info.bbox_visib;
  s.px_count_all = target.info.px_count_all;
  s.px_count_visib = target.info.px_count_visib;
  s.seed = frame.seed;
  return s;
}

// True if a finished shard is already at `path` (made with the same configuration).
bool AlreadyFinished(const std::string& path, const OutputContext& c) {
  if (!IsCompleteShard(path)) return false;
  const ShardReader reader(path);
  const std::string& hash = reader.header().config_hash;
  const bool known = hash == c.config_hash ||
                     std::find(c.accepted_hashes.begin(), c.accepted_hashes.end(), hash) != c.accepted_hashes.end();
  if (!known || reader.header().base_seed != c.seed) {
    throw IoError("shard " + path + " was made with another configuration or seed (config_hash " + hash + ", seed " +
                  std::to_string(reader.header().base_seed) + "; this run: " + c.config_hash + ", seed " +
                  std::to_string(c.seed) + "); finished shards are never rewritten: use another --out or delete it" +
                  (c.earlier_run_changes.empty()
                       ? std::string()
                       : "\nthe run files of " + c.out + " said (then -> now):" + c.earlier_run_changes));
  }
  return true;
}

}  // namespace

void CheckFinishedShards(const OutputContext& c) {
  for (int obj_id : c.obj_ids) {
    const std::string dir = ShardDirForObject(c.out, obj_id);
    for (int shard : c.shards) AlreadyFinished(dir + "/" + ShardFileName(shard), c);
  }
}

OutputStats WriteHdf5Shards(const OutputContext& c) {
  OutputStats stats;
  for (int obj_id : c.obj_ids) {
    const std::string dir = ShardDirForObject(c.out, obj_id);
    for (int shard : c.shards) {
      const std::string path = dir + "/" + ShardFileName(shard);
      const int count = c.plan.End(shard) - c.plan.Begin(shard);
      ManifestEntry entry{ShardFileName(shard), shard, count, obj_id, c.config_hash, c.seed};
      if (AlreadyFinished(path, c)) {
        entry.config_hash = ShardReader(path).header().config_hash;  // what the shard says it was made with
        AddToManifest(dir, entry);  // in case a run died between rename and manifest update
        ++stats.shards_skipped;
        continue;
      }
      ShardHeader header;
      header.shard_index = shard;
      header.base_seed = c.seed;
      header.config_hash = c.config_hash;
      header.rgb_format = c.options->output.rgb_format;
      header.jpeg_quality = c.options->output.jpeg_quality;
      ShardWriter writer(path, header);
      for (int f = c.plan.Begin(shard); f < c.plan.End(shard); ++f) {
        const Frame frame = c.generator->Generate({obj_id}, DeriveSeed(c.seed, obj_id, f));
        writer.Add(ToSample(frame));
        ++stats.frames;
        stats.occluded_frames += frame.occluded;
        c.progress->Add();
        if (c.on_frame) c.on_frame();
      }
      writer.Finish();
      AddToManifest(dir, entry);
      ++stats.shards_built;
    }
  }
  return stats;
}

ShardPlan MakeShardPlan(int frames, int frames_per_shard, int num_shards_override) {
  ShardPlan plan;
  plan.frames = frames;
  plan.num_shards = num_shards_override > 0 ? num_shards_override : (frames + frames_per_shard - 1) / frames_per_shard;
  if (plan.num_shards > frames) plan.num_shards = frames;
  return plan;
}

}  // namespace ppc

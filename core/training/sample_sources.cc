#include "core/training/sample_sources.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/io/bop/frame_images.h"
#include "core/io/bop/targets.h"
#include "core/io/image.h"
#include "core/io/shards/manifest.h"
#include "core/util/errors.h"

namespace ppc {

ShardSource::ShardSource(const std::string& dir, int obj_id, double begin_fraction, double end_fraction, bool cache) {
  const std::string folder =
      std::filesystem::exists(ShardDirForObject(dir, obj_id) + "/manifest.json") ? ShardDirForObject(dir, obj_id) : dir;
  std::vector<std::pair<int, int>> all;
  for (const std::string& path : ListCompleteShardsForObject(dir, obj_id)) {  // IoError for a bad shard
    readers_.push_back(std::make_unique<ShardReader>(path));
    const ShardReader& reader = *readers_.back();
    for (int i = 0; i < reader.size(); ++i) {
      const int sample_obj = reader.ReadMeta(i).obj_id;
      if (sample_obj != obj_id)
        throw IoError(path + ": sample " + std::to_string(i) + " is of object " + std::to_string(sample_obj) +
                      ", not " + std::to_string(obj_id) + " (a foreign shard under manifest.json)");
      all.emplace_back(static_cast<int>(readers_.size()) - 1, i);
    }
  }
  if (all.empty())
    throw IoError(folder + ": no shard sample of object " + std::to_string(obj_id) +
                  "; did ppc_datagen run with --obj " + std::to_string(obj_id) + "?");
  const auto n = static_cast<double>(all.size());
  const size_t begin = static_cast<size_t>(std::floor(begin_fraction * n));
  const size_t end = std::min(all.size(), static_cast<size_t>(std::floor(end_fraction * n)));
  index_.assign(all.begin() + static_cast<long>(begin), all.begin() + static_cast<long>(std::max(begin, end)));
  if (index_.empty())
    throw IoError(folder + ": only " + std::to_string(all.size()) + " samples of object " + std::to_string(obj_id) +
                  ", too few to split off validation; generate more frames");
  if (cache) {
    cached_.reserve(index_.size());
    for (const auto& [reader, sample] : index_) {
      ShardSample s = readers_[static_cast<size_t>(reader)]->Read(sample);
      cached_.push_back({s.rgb, s.mask_visib, s.k, s.cam_from_model});
    }
  }
}

Observation ShardSource::Get(int i) const {
  if (!cached_.empty()) return cached_.at(static_cast<size_t>(i));
  const auto [reader, sample] = index_.at(static_cast<size_t>(i));
  ShardSample s = readers_[static_cast<size_t>(reader)]->Read(sample);
  return {s.rgb, s.mask_visib, s.k, s.cam_from_model};
}

BopSource::BopSource(const BopDataset& dataset, const std::string& split, const std::string& list_path, int obj_id)
    : dataset_(dataset), split_(split), obj_id_(obj_id) {
  for (const FrameId& f : ReadImageList(list_path)) {
    const Scene& scene = dataset_.LoadScene(split_, f.scene_id);
    const auto gt = scene.gt.find(f.im_id);
    if (gt == scene.gt.end())
      throw IoError(list_path + ": scene " + std::to_string(f.scene_id) + " image " + std::to_string(f.im_id) +
                    " has no entry in scene_gt.json of split " + split_);
    for (size_t g = 0; g < gt->second.size(); ++g)
      if (gt->second[g].obj_id == obj_id_) items_.push_back({f.scene_id, f.im_id, static_cast<int>(g)});
  }
  if (items_.empty())
    throw IoError(list_path + ": no instance of object " + std::to_string(obj_id) + " in the listed frames of " +
                  split_);
  const std::optional<cv::Size> size = DatasetImageSize(dataset_.root());
  for (const Item& it : items_) {  // before training: images that do not fit their camera or each other
    CheckFrameFiles(dataset_.RgbPath(split_, it.scene_id, it.im_id),
                    {dataset_.MaskVisibPath(split_, it.scene_id, it.im_id, it.gt_index)},
                    dataset_.LoadScene(split_, it.scene_id).camera.at(it.im_id).k, size);
  }
}

Observation BopSource::Get(int i) const {
  const Item& it = items_.at(static_cast<size_t>(i));
  const Scene& scene = dataset_.LoadScene(split_, it.scene_id);
  Observation o;
  o.rgb = ReadImageRgb(dataset_.RgbPath(split_, it.scene_id, it.im_id));
  o.mask_visib = ReadImageGray(dataset_.MaskVisibPath(split_, it.scene_id, it.im_id, it.gt_index));
  o.k = scene.camera.at(it.im_id).k;
  o.cam_from_model = scene.gt.at(it.im_id)[static_cast<size_t>(it.gt_index)].cam_from_model;
  return o;
}

}  // namespace ppc

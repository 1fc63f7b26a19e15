// Writes one HDF5 shard (one file per shard, one writer per file). Samples are encoded as they are
// added and written by Finish() to a temporary sibling file, which gets the `complete` attribute last
// and is then renamed into place, so a file at `path` is always a finished shard.
// Layout (N samples, M = kMaxShardOccluders), all built-in filters only (gzip):
//   rgb, mask, mask_visib   N        vlen uint8   encoded JPEG/PNG, masks PNG
//   K                       N x 9    float64      row-major 3x3
//   cam_R_m2c, cam_t_m2c    N x 9, N x 3 float64  target pose (mm)
//   obj_id, occluder_count  N        int32
//   occluder_ids            N x M    int32        0 in unused slots
//   occluder_R, occluder_t  N x M x 9, N x M x 3 float64
//   bbox_obj, bbox_visib    N x 4    int32        x, y, w, h (BOP's: w = max - min)
//   px_count_all, px_count_visib N   int32
//   seed                    N        uint64
//   attributes: schema_version (kShardSchemaVersion), config_hash, shard_index, base_seed, count,
//               rgb_format, complete; strings are variable-length UTF-8 (h5py returns str)
// Object time tracking is disabled, so the same samples give byte-identical files.
#pragma once

#include <string>
#include <vector>

#include "core/io/shards/shard_sample.h"

namespace ppc {

class ShardWriter {
 public:
  // @param path    final file path, e.g. OUT/obj_000001/shard_00003.h5
  // @param header  shard attributes; rgb_format must be ".jpg" or ".png"
  ShardWriter(std::string path, ShardHeader header);

  // Encodes and keeps one sample. Precondition: rgb CV_8UC3, masks CV_8UC1 of the same size,
  // occluder_ids.size() == occluder_poses.size() <= kMaxShardOccluders.
  void Add(const ShardSample& sample);

  // Writes the temporary file, sets `complete`, renames it to `path`. IoError on failure (the
  // temporary file is removed). Call once.
  void Finish();

  int size() const { return static_cast<int>(samples_.size()); }

 private:
  struct Encoded {
    std::vector<unsigned char> rgb, mask, mask_visib;
    ShardSample meta;  // the sample without its images
  };
  void WriteFile(const std::string& tmp_path) const;

  std::string path_;
  ShardHeader header_;
  std::vector<Encoded> samples_;
  bool finished_ = false;
};

}  // namespace ppc

// One synthetic training observation as stored in an HDF5 shard (ARCHITECTURE.md "Formats worth
// keeping"): the RGB frame, the target's full and visible masks, the camera, the target's and the
// occluders' poses, the target's boxes and pixel counts, and the seed the frame was drawn from.
#pragma once

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry/intrinsics.h"
#include "core/geometry/rigid3.h"

namespace ppc {

// Shard schema version, stored as the `schema_version` attribute. 2: boxes by BOP's definition
// (w = max - min, h = max - min: bop_toolkit misc.calc_2d_bbox), mask_visib and px_count_visib by
// BOP's visibility test against the frame's depth (core/io/bop/gt_info.h), string attributes as
// variable-length UTF-8. 1: boxes one pixel wider and taller (w = max - min + 1), mask_visib by a
// strict depth test, fixed-length ASCII strings. Readers accept both and return version-2 boxes.
inline constexpr int kShardSchemaVersion = 2;
inline constexpr int kOldestShardSchemaVersion = 1;
// Occluder slots per sample in the fixed-shape occluder arrays (unused slots: id 0, identity pose).
inline constexpr int kMaxShardOccluders = 4;
// The most samples a shard may hold (output.frames_per_shard is at most this), a resource limit.
inline constexpr int64_t kMaxShardSamples = 1000000;

struct ShardSample {
  cv::Mat rgb;                                      // CV_8UC3, RGB order, the synthetic observation
  cv::Mat mask;                                     // CV_8UC1 0/255: the target's full silhouette (occluders ignored)
  cv::Mat mask_visib;                               // CV_8UC1 0/255: the target's visible pixels
  Intrinsics k;                                     // camera of `rgb`, pixels
  int obj_id = 0;                                   // BOP object id of the target
  Rigid3d cam_from_model;                           // target pose, mm, OpenCV camera
  std::vector<int> occluder_ids;                    // BOP ids of the objects drawn in front (<= kMaxShardOccluders)
  std::vector<Rigid3d> occluder_poses;              // their cam_from_model, one per id
  std::array<int, 4> bbox_obj{{-1, -1, -1, -1}};    // x, y, w, h of `mask` (BOP's: w = max - min)
  std::array<int, 4> bbox_visib{{-1, -1, -1, -1}};  // x, y, w, h of `mask_visib` (BOP's)
  int px_count_all = 0;                             // non-zero pixels of `mask`
  int px_count_visib = 0;                           // non-zero pixels of `mask_visib`
  uint64_t seed = 0;                                // the frame's own seed (DeriveSeed of the shard's base seed)
};

// The shard-level attributes.
struct ShardHeader {
  int shard_index = 0;              // position of the shard in its set
  uint64_t base_seed = 0;           // the run's --seed
  std::string config_hash;          // OptionsHash of the generating configuration
  std::string rgb_format = ".jpg";  // ".jpg" or ".png": how `rgb` is encoded
  int jpeg_quality = 95;            // JPEG quality when rgb_format is ".jpg"
};

}  // namespace ppc

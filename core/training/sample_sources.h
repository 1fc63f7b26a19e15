// Where training observations come from: synthetic HDF5 shards (ppc_datagen) and real BOP frames
// (--real-split with an image list). Both give the same Observation; the trainer mixes them by
// DataOptions::real_share. Thread-safe: Get() may be called from several worker threads.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry/intrinsics.h"
#include "core/geometry/rigid3.h"
#include "core/io/bop/dataset.h"
#include "core/io/shards/shard_reader.h"

namespace ppc {

// One observed frame of the target object.
struct Observation {
  cv::Mat rgb;             // CV_8UC3 RGB, full frame
  cv::Mat mask_visib;      // CV_8UC1 0/255, the target's visible pixels
  Intrinsics k;            // camera of rgb
  Rigid3d cam_from_model;  // ground truth, mm
};

class ObservationSource {
 public:
  virtual ~ObservationSource() = default;
  virtual int size() const = 0;
  // Observation i, 0 <= i < size().
  virtual Observation Get(int i) const = 0;
};

// The samples of object `obj_id` in the complete shards of a folder, restricted to a contiguous
// slice [begin_fraction, end_fraction) of them (the tail is held out for validation). With `cache`,
// every frame of the slice is decoded once here and kept in memory (about 1.2 MB per 640x480 frame):
// decoding a JPEG + PNG per sample through the serialised HDF5 reader otherwise dominates a CPU
// training step. Get() returns shallow copies of the cached images (callers must not write to them).
class ShardSource : public ObservationSource {
 public:
  // @param dir  a shard folder with manifest.json, or a ppc_datagen --out folder holding obj_XXXXXX
  ShardSource(const std::string& dir, int obj_id, double begin_fraction, double end_fraction, bool cache = false);
  int size() const override { return static_cast<int>(index_.size()); }
  Observation Get(int i) const override;

 private:
  std::vector<std::unique_ptr<ShardReader>> readers_;
  std::vector<std::pair<int, int>> index_;  // (reader, sample)
  std::vector<Observation> cached_;         // decoded frames of index_ when caching, else empty
};

// Every ground-truth instance of `obj_id` in the listed frames of a BOP split; the visible mask
// from mask_visib/.
class BopSource : public ObservationSource {
 public:
  BopSource(const BopDataset& dataset, const std::string& split, const std::string& list_path, int obj_id);
  int size() const override { return static_cast<int>(items_.size()); }
  Observation Get(int i) const override;

 private:
  struct Item {
    int scene_id, im_id, gt_index;
  };
  const BopDataset& dataset_;
  std::string split_;
  int obj_id_;
  std::vector<Item> items_;
};

}  // namespace ppc

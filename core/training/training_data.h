// The data side of a training run: the object (mesh, model points, diameter), the sample sources
// (training and held-out slices of the shards, optional real BOP frames) and the seeded recipe
// turning (seed, epoch, batch, index) into a TrainingSample.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/io/backgrounds.h"
#include "core/io/bop/dataset.h"
#include "core/io/mesh.h"
#include "core/io/object_bundle.h"
#include "core/render/renderer.h"
#include "core/synth/datagen_options.h"
#include "core/training/batch_loader.h"
#include "core/training/sample_builder.h"
#include "core/training/sample_sources.h"
#include "core/training/train_options.h"

namespace ppc {

class TrainingData {
 public:
  // Opens the dataset and the objects: one (paths.obj_id: its mesh, the shards, the real split if
  // given) or a pool (paths.objects: every sample draws its object among them and observes an online
  // frame; validation on paths.val_objects, which training never sees).
  TrainingData(const TrainOptions& options, const TrainPaths& paths);

  // A Renderer with the objects' meshes uploaded; call from the thread that will use it.
  std::unique_ptr<Renderer> MakeRenderer() const;
  // A worker's renderer and, with online frames, its frame generator; call from the thread that
  // will use them.
  std::unique_ptr<SampleWorker> MakeWorker() const;

  // Training batch `batch` of epoch `epoch`: sample i is seeded by (seed, epoch, batch, i), picks a
  // real frame with probability real_share (if a real split is given), an online frame with
  // probability online_share (one of the batch's online_frames_per_batch frames, each generated
  // from (seed, epoch, batch, frame) when first needed; in a pool each frame's object is drawn from
  // the training objects by the same seed), else a training shard sample. With data.group_size
  // G > 1 that choice is made once per group of G consecutive samples (seeded by seed, epoch,
  // batch, group) and the group's samples differ only in their proposals (TrainingSample::group
  // = i / G). Only samples [begin, end) are built (a rank's share of the global batch, train/distributed.h); end = -1:
  // the whole batch.
  std::vector<TrainingSample> TrainBatch(
      SampleWorker& worker, int64_t epoch, int64_t batch, int begin = 0, int end = -1) const;

  // The held-out validation set (data.val_samples proposals, fixed seed: on the shards' held-out
  // tail, or in a pool on online frames of the validation objects), built on worker threads, in
  // batches of `batch_size`.
  std::vector<std::vector<TrainingSample>> ValidationBatches(int batch_size) const;

  // The single object (objects()[0]) or the pool's objects, in ascending obj_id.
  const SampleObject& object() const { return objects_.front(); }
  const std::vector<SampleObject>& objects() const { return objects_; }
  const std::vector<int>& object_ids() const { return object_ids_; }
  bool is_pool() const { return pool_; }
  // One line naming the objects: "object 5" or "a pool of 1150 objects (ids 1-1150), validation on 50".
  std::string Describe() const;
  // The online frames' randomisation as resolved (every key, as a datagen YAML); "" when the run has
  // no online frames (data.online_share 0).
  std::string OnlineDatagenYaml() const;

 private:
  // A sample of a random observation of `source` / of `obs` (an observation of objects_[index]),
  // under a proposal drawn with `rng`.
  TrainingSample Make(Renderer& renderer, const ObservationSource& source, Rng& rng) const;
  TrainingSample MakeFrom(Renderer& renderer, const Observation& obs, int index, Rng& rng) const;
  // The online frame of objects_[index] drawn from DeriveSeed(base, key, attempt), attempt 0 first
  // (a failed placement moves to the next attempt).
  Observation OnlineFrame(SampleWorker& worker, int index, uint64_t base, uint64_t key) const;
  void LoadObject(int obj_id);

  TrainOptions options_;
  std::unique_ptr<BopDataset> dataset_;
  std::map<int, Mesh> meshes_;                // by obj_id (also handed to the workers' frame generators)
  std::vector<SampleObject> objects_;         // mesh_id = index
  std::vector<int> object_ids_;               // obj_id of objects_[i]
  std::vector<int> train_index_, val_index_;  // pool: indices into objects_
  bool pool_ = false;
  std::unique_ptr<ObservationSource> train_, val_, real_;
  std::unique_ptr<DatagenOptions> online_options_;  // set when data.online_share > 0
  std::unique_ptr<BackgroundSource> online_backgrounds_;
};

}  // namespace ppc

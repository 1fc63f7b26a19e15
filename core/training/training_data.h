// The data side of a training run: the object (mesh, model points, diameter), the sample sources
// (training and held-out slices of the shards, optional real BOP frames) and the seeded recipe
// turning (seed, epoch, batch, index) into a TrainingSample.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/io/bop/dataset.h"
#include "core/io/mesh.h"
#include "core/io/object_bundle.h"
#include "core/render/renderer.h"
#include "core/io/backgrounds.h"
#include "core/synth/datagen_options.h"
#include "core/training/batch_loader.h"
#include "core/training/sample_builder.h"
#include "core/training/sample_sources.h"
#include "core/training/train_options.h"

namespace ppc {

class TrainingData {
 public:
  // Opens the dataset (models_info, mesh of paths.obj_id), the shards and the real split if given.
  TrainingData(const TrainOptions& options, const TrainPaths& paths);

  // A Renderer with the object's mesh uploaded; call from the thread that will use it.
  std::unique_ptr<Renderer> MakeRenderer() const;
  // A worker's renderer and, with data.online_share > 0, its frame generator; call from the thread
  // that will use them.
  std::unique_ptr<SampleWorker> MakeWorker() const;

  // Training batch `batch` of epoch `epoch`: sample i is seeded by (seed, epoch, batch, i), picks a
  // real frame with probability real_share (if a real split is given), an online frame with
  // probability online_share (one of the batch's online_frames_per_batch frames, each generated
  // from (seed, epoch, batch, frame) when first needed), else a training shard sample.
  std::vector<TrainingSample> TrainBatch(SampleWorker& worker, int64_t epoch, int64_t batch) const;

  // The held-out validation set (data.val_samples proposals on the shards' held-out tail, fixed
  // seed), built on worker threads, in batches of `batch_size`.
  std::vector<std::vector<TrainingSample>> ValidationBatches(int batch_size) const;

  const SampleObject& object() const { return object_; }

 private:
  // A sample of a random observation of `source` / of `obs`, under a proposal drawn with `rng`.
  TrainingSample Make(Renderer& renderer, const ObservationSource& source, Rng& rng) const;
  TrainingSample MakeFrom(Renderer& renderer, const Observation& obs, Rng& rng) const;

  TrainOptions options_;
  std::unique_ptr<BopDataset> dataset_;
  ObjectBundle bundle_;  // the object the samples are of
  SampleObject object_;
  std::unique_ptr<ObservationSource> train_, val_, real_;
  int obj_id_ = 0;
  std::unique_ptr<DatagenOptions> online_options_;  // set when data.online_share > 0
  std::unique_ptr<BackgroundSource> online_backgrounds_;
};

}  // namespace ppc

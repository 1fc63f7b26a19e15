// The data side of a training run: the object (mesh, model points, diameter), the sample sources
// (training and held-out slices of the shards, optional real BOP frames) and the seeded recipe
// turning (seed, epoch, batch, index) into a TrainingSample.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/io/bop/dataset.h"
#include "core/io/mesh.h"
#include "core/render/renderer.h"
#include "train/sample_builder.h"
#include "train/sample_sources.h"
#include "train/train_options.h"

namespace ppc {

class TrainingData {
 public:
  // Opens the dataset (models_info, mesh of paths.obj_id), the shards and the real split if given.
  TrainingData(const TrainOptions& options, const TrainPaths& paths);

  // A Renderer with the object's mesh uploaded; call from the thread that will use it.
  std::unique_ptr<Renderer> MakeRenderer() const;

  // Training batch `batch` of epoch `epoch`: sample i is seeded by (seed, epoch, batch, i), picks a
  // real frame with probability real_share (if a real split is given), else a training shard sample.
  std::vector<TrainingSample> TrainBatch(Renderer& renderer, int64_t epoch, int64_t batch) const;

  // The held-out validation set (data.val_samples proposals on the shards' held-out tail, fixed
  // seed), built on worker threads, in batches of `batch_size`.
  std::vector<std::vector<TrainingSample>> ValidationBatches(int batch_size) const;

  const SampleObject& object() const { return object_; }

 private:
  TrainingSample Make(Renderer& renderer, const ObservationSource& source, Rng& rng) const;

  TrainOptions options_;
  std::unique_ptr<BopDataset> dataset_;
  Mesh mesh_;
  SampleObject object_;
  std::unique_ptr<ObservationSource> train_, val_, real_;
};

}  // namespace ppc

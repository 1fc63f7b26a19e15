#include "train/training_data.h"

#include "core/util/errors.h"
#include "core/util/logging.h"
#include "train/batch_loader.h"

namespace ppc {

TrainingData::TrainingData(const TrainOptions& options, const TrainPaths& paths) : options_(options) {
  dataset_ = std::make_unique<BopDataset>(paths.dataset);
  mesh_ = LoadMesh(dataset_->ModelPath(paths.obj_id));
  object_.diameter_mm = dataset_->object_info(paths.obj_id).diameter_mm;
  object_.points_in_model = SubsampleVertices(mesh_.vertices, options.sample.model_points);
  object_.mesh_id = 0;
  const double split = 1.0 - options.data.val_fraction;
  const bool cache = options.data.cache_frames;
  train_ = std::make_unique<ShardSource>(paths.shards, paths.obj_id, 0.0, split, cache);
  val_ = std::make_unique<ShardSource>(paths.shards, paths.obj_id, split, 1.0, cache);
  if (!paths.real_split.empty()) {
    if (paths.real_list.empty()) throw ConfigError("--real-split needs --real-list (\"scene_id im_id\" per line)");
    real_ = std::make_unique<BopSource>(*dataset_, paths.real_split, paths.real_list, paths.obj_id);
  } else if (options.data.real_share > 0) {
    PPC_LOG_WARN("data.real_share = {} but no --real-split: training on shards alone", options.data.real_share);
  }
  PPC_LOG_INFO("object {}: diameter {:.1f} mm, {} model points; {} training / {} held-out shard samples, {} real",
               paths.obj_id, object_.diameter_mm, object_.points_in_model.cols(), train_->size(), val_->size(),
               real_ ? real_->size() : 0);
}

std::unique_ptr<Renderer> TrainingData::MakeRenderer() const {
  RendererOptions ro;
  const int half = options_.model.input_size / 2;
  ro.max_width = ro.max_height = std::max(half, 64);
  ro.atlas_max_pixels = std::max(ro.atlas_max_pixels, ro.max_width * ro.max_height);
  auto renderer = std::make_unique<Renderer>(ro);
  renderer->AddMesh(mesh_);
  return renderer;
}

TrainingSample TrainingData::Make(Renderer& renderer, const ObservationSource& source, Rng& rng) const {
  const Observation obs = source.Get(UniformInt(rng, 0, source.size() - 1));
  const Proposal p = SampleProposal(obs.cam_from_model, object_.diameter_mm, options_.proposals, rng);
  return BuildSample(obs, p, object_, options_.sample, options_.model.input_size, renderer);
}

std::vector<TrainingSample> TrainingData::TrainBatch(Renderer& renderer, int64_t epoch, int64_t batch) const {
  std::vector<TrainingSample> out;
  for (int i = 0; i < options_.train.batch_size; ++i) {
    Rng rng(DeriveSeed(options_.train.seed, 100 + static_cast<uint64_t>(epoch), static_cast<uint64_t>(batch),
                       static_cast<uint64_t>(i)));
    const bool real = real_ && Bernoulli(rng, options_.data.real_share);
    out.push_back(Make(renderer, real ? *real_ : *train_, rng));
  }
  return out;
}

std::vector<std::vector<TrainingSample>> TrainingData::ValidationBatches(int batch_size) const {
  const int n = options_.data.val_samples;
  const int64_t count = (n + batch_size - 1) / batch_size;
  BatchLoader loader(count, options_.data.workers, options_.data.prefetch_batches, [this] { return MakeRenderer(); },
                     [this, n, batch_size](Renderer& r, int64_t seq) {
                       std::vector<TrainingSample> out;
                       for (int i = static_cast<int>(seq) * batch_size; i < std::min(n, static_cast<int>(seq + 1) * batch_size); ++i) {
                         Rng rng(DeriveSeed(options_.train.seed, 7777777, static_cast<uint64_t>(i)));
                         out.push_back(Make(r, *val_, rng));
                       }
                       return out;
                     });
  std::vector<std::vector<TrainingSample>> batches;
  for (int64_t b = 0; b < count; ++b) batches.push_back(loader.Next());
  return batches;
}

}  // namespace ppc

#include "core/training/training_data.h"

#include <fmt/format.h>
#include <algorithm>
#include <filesystem>
#include <map>

#include "core/io/bop/object_pool.h"
#include "core/synth/frame_generator.h"
#include "core/training/batch_loader.h"
#include "core/util/config.h"
#include "core/util/errors.h"
#include "core/util/logging.h"
#include "core/util/progress.h"

namespace ppc {
namespace {

// The datagen YAML of the online frames: data.online_datagen_config, else the resolved_config.yaml
// that ppc_datagen wrote beside the shards (the randomisation they were made with).
std::string OnlineConfigPath(const DataOptions& data, const std::string& shards) {
  namespace fs = std::filesystem;
  if (!data.online_datagen_config.empty()) return data.online_datagen_config;
  for (const fs::path& p :
       {fs::path(shards) / "resolved_config.yaml", fs::path(shards).parent_path() / "resolved_config.yaml"}) {
    if (fs::is_regular_file(p)) return p.string();
  }
  throw ConfigError("data.online_share > 0 needs the datagen randomisation: no resolved_config.yaml in " + shards +
                    " or its parent; set data.online_datagen_config to a datagen YAML (configs/datagen/*.yaml)");
}

}  // namespace

void TrainingData::LoadObject(int obj_id) {
  ObjectBundle bundle = LoadObjectBundle(*dataset_, obj_id, options_.sample.symmetry_step_deg);
  objects_.push_back(MakeSampleObject(bundle, options_.sample, static_cast<int>(objects_.size())));
  object_ids_.push_back(obj_id);
  meshes_[obj_id] = std::move(bundle.mesh);
}

TrainingData::TrainingData(const TrainOptions& options, const TrainPaths& paths) : options_(options) {
  dataset_ = std::make_unique<BopDataset>(paths.dataset);
  pool_ = paths.is_pool();
  if (pool_) {
    if (paths.obj_id != 0) throw UsageError("--obj and --objects exclude each other: one object or a pool");
    if (paths.val_objects.empty())
      throw UsageError("--objects needs --val-objects: a pool critic is validated on objects training never sees");
    if (!paths.shards.empty() || !paths.real_split.empty())
      throw UsageError("a pool (--objects) trains on online frames only: drop --shards / --real-split");
    if (options.data.online_share != 1.0)
      throw ConfigError(
          fmt::format("a pool (--objects) needs data.online_share = 1 (every sample observes a frame of "
                      "its own object, generated during training), not {}",
                      options.data.online_share));
    const std::string info_path = dataset_->root() + "/models/models_info.json";
    const std::vector<int> train_ids = ParseObjectPool(paths.objects, ObjectIds(dataset_->models_info()), info_path);
    const std::vector<int> val_ids = ParseObjectPool(paths.val_objects, ObjectIds(dataset_->models_info()), info_path);
    for (int id : val_ids)
      if (std::binary_search(train_ids.begin(), train_ids.end(), id))
        throw UsageError(
            fmt::format("object {} is in both --objects and --val-objects: validation objects must be "
                        "unseen in training",
                        id));
    std::vector<int> all = train_ids;
    all.insert(all.end(), val_ids.begin(), val_ids.end());
    std::sort(all.begin(), all.end());
    Progress progress("load objects", static_cast<int64_t>(all.size()));
    for (int id : all) {
      LoadObject(id);
      const int index = static_cast<int>(objects_.size()) - 1;
      (std::binary_search(val_ids.begin(), val_ids.end(), id) ? val_index_ : train_index_).push_back(index);
      progress.Add();
    }
    progress.Finish();
  } else {
    LoadObject(paths.obj_id);
    if (objects_[0].symmetries.size() > 1)
      PPC_LOG_INFO("object {}: symmetry-aware targets over {} equivalent poses", paths.obj_id,
                   objects_[0].symmetries.size());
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
  }
  if (options.data.online_share > 0) {
    const std::string path = OnlineConfigPath(options.data, paths.shards);
    YAML::Node node = LoadConfigYaml(path);
    if (node["run"]) {  // a shard folder of ppc before run.yaml: the run record sat in the config
      PPC_LOG_WARN(
          "{}: a `run` record inside the resolved config (ppc_datagen before run.yaml); ignored for the "
          "online frames' randomisation",
          path);
      node.remove("run");
    }
    online_options_ = std::make_unique<DatagenOptions>();
    ReadOptions(node, path + ":", online_options_.get());
    online_backgrounds_ = std::make_unique<BackgroundSource>(options.data.online_backgrounds);
    PPC_LOG_INFO(
        "online frames: {:.0f} % of training samples, {} new frames per batch, randomisation of {}, {} backgrounds",
        100.0 * options.data.online_share, options.data.online_frames_per_batch, path, online_backgrounds_->Describe());
  }
  if (pool_) {
    int symmetric = 0;
    for (const SampleObject& o : objects_) symmetric += o.symmetries.size() > 1;
    PPC_LOG_INFO("{}; {} with symmetry-aware targets", Describe(), symmetric);
  } else {
    PPC_LOG_INFO("object {}: diameter {:.1f} mm, {} model points; {} training / {} held-out shard samples, {} real",
                 paths.obj_id, objects_[0].diameter_mm, objects_[0].points_in_model.cols(), train_->size(),
                 val_->size(), real_ ? real_->size() : 0);
  }
}

std::string TrainingData::OnlineDatagenYaml() const {
  return online_options_ ? YAML::Dump(OptionsToYaml(*online_options_)) : std::string();
}

std::string TrainingData::Describe() const {
  if (!pool_) return fmt::format("object {}", object_ids_.front());
  return fmt::format("a pool of {} training objects (ids {}-{}), validation on {} others", train_index_.size(),
                     object_ids_[static_cast<size_t>(train_index_.front())],
                     object_ids_[static_cast<size_t>(train_index_.back())], val_index_.size());
}

std::unique_ptr<Renderer> TrainingData::MakeRenderer() const {
  RendererOptions ro;
  ro.max_width = ro.max_height =
      std::max({options_.model.RenderSize() * options_.model.render_supersample, options_.model.input_size, 64});
  ro.software_threads = options_.data.render_threads;  // before the process's first context opens
  ro.atlas_max_pixels = std::max(ro.atlas_max_pixels, ro.max_width * ro.max_height);
  auto renderer = std::make_unique<Renderer>(ro);
  for (int id : object_ids_) renderer->AddMesh(meshes_.at(id));  // mesh id = index in objects_
  return renderer;
}

std::unique_ptr<SampleWorker> TrainingData::MakeWorker() const {
  auto worker = std::make_unique<SampleWorker>();
  worker->renderer = MakeRenderer();
  if (online_options_) {
    worker->generator = std::make_unique<FrameGenerator>(*online_options_, *dataset_, object_ids_, *online_backgrounds_,
                                                         false, &meshes_);
  }
  return worker;
}

TrainingSample TrainingData::Make(Renderer& renderer, const ObservationSource& source, Rng& rng) const {
  return MakeFrom(renderer, source.Get(UniformInt(rng, 0, source.size() - 1)), 0, rng);
}

TrainingSample TrainingData::MakeFrom(Renderer& renderer, const Observation& obs, int index, Rng& rng) const {
  const SampleObject& object = objects_.at(static_cast<size_t>(index));
  const Proposal p = SampleProposal(obs.cam_from_model, object.diameter_mm, options_.proposals, rng);
  TrainingSample sample =
      BuildSample(obs, p, object, options_.sample, options_.Patches(), renderer, options_.model.mismatch_head);
  sample.object = index;
  return sample;
}

Observation TrainingData::OnlineFrame(SampleWorker& worker, int index, uint64_t base, uint64_t key) const {
  PPC_CHECK_MSG(worker.generator, "online frames need a worker made by MakeWorker()");
  for (uint64_t attempt = 0;; ++attempt) {
    try {
      const Frame frame =
          worker.generator->Generate({object_ids_.at(static_cast<size_t>(index))}, DeriveSeed(base, key, attempt));
      return Observation{frame.rgb, frame.objects.front().mask_visib, frame.k, frame.objects.front().cam_from_model};
    } catch (const PlacementError&) {  // another seed may place it; a render or I/O failure is fatal
      if (attempt >= 8) throw;
    }
  }
}

std::vector<TrainingSample> TrainingData::TrainBatch(
    SampleWorker& worker, int64_t epoch, int64_t batch, int begin, int end) const {
  const DataOptions& d = options_.data;
  if (end < 0) end = options_.train.batch_size;
  const uint64_t batch_seed =
      DeriveSeed(options_.train.seed, 555, static_cast<uint64_t>(epoch), static_cast<uint64_t>(batch));
  // Online frame f of this batch and the index of its object, generated on first use.
  std::vector<Observation> online(static_cast<size_t>(d.online_frames_per_batch));
  std::vector<int> online_index(online.size(), 0);
  auto online_frame = [&](int f) -> const Observation& {
    Observation& o = online[static_cast<size_t>(f)];
    if (o.rgb.empty()) {
      if (pool_) {
        Rng pick(
            DeriveSeed(DeriveSeed(options_.train.seed, 556, static_cast<uint64_t>(epoch), static_cast<uint64_t>(batch)),
                       static_cast<uint64_t>(f)));
        online_index[static_cast<size_t>(f)] =
            train_index_[static_cast<size_t>(UniformInt(pick, 0, static_cast<int>(train_index_.size()) - 1))];
      }
      o = OnlineFrame(worker, online_index[static_cast<size_t>(f)], batch_seed, static_cast<uint64_t>(f));
    }
    return o;
  };
  // A real frame with probability real_share, an online one with online_share, else a shard
  // frame, drawn from `r`; *index: its object.
  auto observation = [&](Rng& r, int* index) -> Observation {
    *index = 0;
    if (real_ && Bernoulli(r, d.real_share)) return real_->Get(UniformInt(r, 0, real_->size() - 1));
    if (online_options_ && Bernoulli(r, d.online_share / (1.0 - (real_ ? d.real_share : 0.0)))) {
      const int f = UniformInt(r, 0, d.online_frames_per_batch - 1);
      const Observation& o = online_frame(f);
      *index = online_index[static_cast<size_t>(f)];
      return o;
    }
    return train_->Get(UniformInt(r, 0, train_->size() - 1));
  };
  std::vector<TrainingSample> out;
  // With groups, group g = i / group_size draws its observation from (seed, 558, epoch, batch, g)
  // and each sample only its proposal, so a rank's share [begin, end) draws the same.
  int group = -1, index = 0;
  Observation obs;
  for (int i = begin; i < end; ++i) {
    Rng rng(DeriveSeed(options_.train.seed, 100 + static_cast<uint64_t>(epoch), static_cast<uint64_t>(batch),
                       static_cast<uint64_t>(i)));
    if (d.group_size <= 1) {
      obs = observation(rng, &index);
    } else if (i / d.group_size != group) {
      group = i / d.group_size;
      Rng pick(
          DeriveSeed(DeriveSeed(options_.train.seed, 558, static_cast<uint64_t>(epoch), static_cast<uint64_t>(batch)),
                     static_cast<uint64_t>(group)));
      obs = observation(pick, &index);
    }
    out.push_back(MakeFrom(*worker.renderer, obs, index, rng));
    out.back().group = d.group_size > 1 ? group : -1;
  }
  return out;
}

std::vector<std::vector<TrainingSample>> TrainingData::ValidationBatches(int batch_size) const {
  const int n = options_.data.val_samples;
  const int64_t count = (n + batch_size - 1) / batch_size;
  // A pool's validation: kSamplesPerFrame proposals on each online frame of a validation object,
  // the objects taken in turn.
  constexpr int kSamplesPerFrame = 4;
  BatchLoader loader(
      count, options_.data.workers, options_.data.prefetch_batches,
      [this] {
        if (pool_) return MakeWorker();
        auto w = std::make_unique<SampleWorker>();
        w->renderer = MakeRenderer();
        return w;
      },
      [this, n, batch_size](SampleWorker& w, int64_t seq) {
        std::vector<TrainingSample> out;
        std::map<int, Observation> frames;
        for (int i = static_cast<int>(seq) * batch_size; i < std::min(n, static_cast<int>(seq + 1) * batch_size); ++i) {
          Rng rng(DeriveSeed(options_.train.seed, 7777777, static_cast<uint64_t>(i)));
          if (!pool_) {
            const int g = options_.data.val_group_size;
            if (g <= 1) {
              out.push_back(Make(*w.renderer, *val_, rng));
              continue;
            }
            Rng pick(DeriveSeed(options_.train.seed, 7777779, static_cast<uint64_t>(i / g)));
            out.push_back(MakeFrom(*w.renderer, val_->Get(UniformInt(pick, 0, val_->size() - 1)), 0, rng));
            out.back().group = i / g;
            continue;
          }
          const int j = i / kSamplesPerFrame;
          const int index = val_index_[static_cast<size_t>(j) % val_index_.size()];
          if (!frames.count(j))
            frames[j] = OnlineFrame(w, index, DeriveSeed(options_.train.seed, 7777778), static_cast<uint64_t>(j));
          out.push_back(MakeFrom(*w.renderer, frames[j], index, rng));
          out.back().group = j;
        }
        return out;
      });
  std::vector<std::vector<TrainingSample>> batches;
  for (int64_t b = 0; b < count; ++b) batches.push_back(loader.Next());
  return batches;
}

}  // namespace ppc

#include "core/training/training_data.h"

#include <filesystem>

#include "core/util/config.h"
#include "core/util/errors.h"
#include "core/util/logging.h"
#include "core/synth/frame_generator.h"
#include "core/training/batch_loader.h"

namespace ppc {
namespace {

// The datagen YAML of the online frames: data.online_datagen_config, else the resolved_config.yaml
// that ppc_datagen wrote beside the shards (the randomisation they were made with).
std::string OnlineConfigPath(const DataOptions& data, const std::string& shards) {
  namespace fs = std::filesystem;
  if (!data.online_datagen_config.empty()) return data.online_datagen_config;
  for (const fs::path& p : {fs::path(shards) / "resolved_config.yaml", fs::path(shards).parent_path() / "resolved_config.yaml"}) {
    if (fs::is_regular_file(p)) return p.string();
  }
  throw ConfigError("data.online_share > 0 needs the datagen randomisation: no resolved_config.yaml in " + shards +
                    " or its parent; set data.online_datagen_config to a datagen YAML (configs/datagen/*.yaml)");
}

}  // namespace

TrainingData::TrainingData(const TrainOptions& options, const TrainPaths& paths) : options_(options) {
  dataset_ = std::make_unique<BopDataset>(paths.dataset);
  bundle_ = LoadObjectBundle(*dataset_, paths.obj_id, options.sample.symmetry_step_deg);
  object_ = MakeSampleObject(bundle_, options.sample, 0);
  if (object_.symmetries.size() > 1) {
    PPC_LOG_INFO("object {}: symmetry-aware targets over {} equivalent poses", paths.obj_id, object_.symmetries.size());
  }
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
  obj_id_ = paths.obj_id;
  if (options.data.online_share > 0) {
    const std::string path = OnlineConfigPath(options.data, paths.shards);
    YAML::Node node = LoadConfigYaml(path);
    if (node["run"]) {  // a shard folder of ppc before run.yaml: the run record sat in the config
      PPC_LOG_WARN("{}: a `run` record inside the resolved config (ppc_datagen before run.yaml); ignored for the "
                   "online frames' randomisation", path);
      node.remove("run");
    }
    online_options_ = std::make_unique<DatagenOptions>();
    ReadOptions(node, path + ":", online_options_.get());
    online_backgrounds_ = std::make_unique<BackgroundSource>(options.data.online_backgrounds);
    PPC_LOG_INFO("online frames: {:.0f} % of training samples, {} new frames per batch, randomisation of {}, {} backgrounds",
                 100.0 * options.data.online_share, options.data.online_frames_per_batch, path,
                 online_backgrounds_->Describe());
  }
  PPC_LOG_INFO("object {}: diameter {:.1f} mm, {} model points; {} training / {} held-out shard samples, {} real",
               paths.obj_id, object_.diameter_mm, object_.points_in_model.cols(), train_->size(), val_->size(),
               real_ ? real_->size() : 0);
}

std::unique_ptr<Renderer> TrainingData::MakeRenderer() const {
  RendererOptions ro;
  ro.max_width = ro.max_height =
      std::max({options_.model.RenderSize() * options_.model.render_supersample, options_.model.input_size, 64});
  ro.software_threads = options_.data.render_threads;  // before the process's first context opens
  ro.atlas_max_pixels = std::max(ro.atlas_max_pixels, ro.max_width * ro.max_height);
  auto renderer = std::make_unique<Renderer>(ro);
  renderer->AddMesh(bundle_.mesh);
  return renderer;
}

std::unique_ptr<SampleWorker> TrainingData::MakeWorker() const {
  auto worker = std::make_unique<SampleWorker>();
  worker->renderer = MakeRenderer();
  if (online_options_) {
    worker->generator = std::make_unique<FrameGenerator>(*online_options_, *dataset_, std::vector<int>{obj_id_},
                                                         *online_backgrounds_, false);
  }
  return worker;
}

TrainingSample TrainingData::Make(Renderer& renderer, const ObservationSource& source, Rng& rng) const {
  return MakeFrom(renderer, source.Get(UniformInt(rng, 0, source.size() - 1)), rng);
}

TrainingSample TrainingData::MakeFrom(Renderer& renderer, const Observation& obs, Rng& rng) const {
  const Proposal p = SampleProposal(obs.cam_from_model, object_.diameter_mm, options_.proposals, rng);
  return BuildSample(obs, p, object_, options_.sample, options_.Patches(), renderer,
                     options_.model.mismatch_head);
}

std::vector<TrainingSample> TrainingData::TrainBatch(SampleWorker& worker, int64_t epoch, int64_t batch) const {
  const DataOptions& d = options_.data;
  std::vector<Observation> online(static_cast<size_t>(d.online_frames_per_batch));
  // Online frame f of this batch, generated on first use (a failed placement moves to the next seed).
  auto online_frame = [&](int f) -> const Observation& {
    Observation& o = online[static_cast<size_t>(f)];
    if (o.rgb.empty()) {
      PPC_CHECK_MSG(worker.generator, "online frames need a worker made by MakeWorker()");
      for (uint64_t attempt = 0;; ++attempt) {
        const uint64_t seed = DeriveSeed(DeriveSeed(options_.train.seed, 555, static_cast<uint64_t>(epoch),
                                                    static_cast<uint64_t>(batch)),
                                         static_cast<uint64_t>(f), attempt);
        try {
          const Frame frame = worker.generator->Generate({obj_id_}, seed);
          o = Observation{frame.rgb, frame.objects.front().mask_visib, frame.k, frame.objects.front().cam_from_model};
          break;
        } catch (const std::runtime_error&) {
          if (attempt >= 8) throw;
        }
      }
    }
    return o;
  };
  std::vector<TrainingSample> out;
  for (int i = 0; i < options_.train.batch_size; ++i) {
    Rng rng(DeriveSeed(options_.train.seed, 100 + static_cast<uint64_t>(epoch), static_cast<uint64_t>(batch),
                       static_cast<uint64_t>(i)));
    const bool real = real_ && Bernoulli(rng, d.real_share);
    if (real) {
      out.push_back(Make(*worker.renderer, *real_, rng));
    } else if (online_options_ && Bernoulli(rng, d.online_share / (1.0 - (real_ ? d.real_share : 0.0)))) {
      const Observation& obs = online_frame(UniformInt(rng, 0, d.online_frames_per_batch - 1));
      out.push_back(MakeFrom(*worker.renderer, obs, rng));
    } else {
      out.push_back(Make(*worker.renderer, *train_, rng));
    }
  }
  return out;
}

std::vector<std::vector<TrainingSample>> TrainingData::ValidationBatches(int batch_size) const {
  const int n = options_.data.val_samples;
  const int64_t count = (n + batch_size - 1) / batch_size;
  BatchLoader loader(count, options_.data.workers, options_.data.prefetch_batches, [this] {
                       auto w = std::make_unique<SampleWorker>();
                       w->renderer = MakeRenderer();
                       return w;
                     },
                     [this, n, batch_size](SampleWorker& w, int64_t seq) {
                       std::vector<TrainingSample> out;
                       for (int i = static_cast<int>(seq) * batch_size; i < std::min(n, static_cast<int>(seq + 1) * batch_size); ++i) {
                         Rng rng(DeriveSeed(options_.train.seed, 7777777, static_cast<uint64_t>(i)));
                         out.push_back(Make(*w.renderer, *val_, rng));
                       }
                       return out;
                     });
  std::vector<std::vector<TrainingSample>> batches;
  for (int64_t b = 0; b < count; ++b) batches.push_back(loader.Next());
  return batches;
}

}  // namespace ppc

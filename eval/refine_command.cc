#include "eval/refine_command.h"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "core/cli/cli_app.h"
#include "core/io/bop/dataset.h"
#include "core/io/bop/frame_images.h"
#include "core/io/bop/results_csv.h"
#include "core/io/image.h"
#include "core/refine/oracle_error.h"
#include "core/util/check.h"
#include "core/util/config.h"
#include "core/util/fs.h"
#include "core/util/logging.h"
#include "core/util/progress.h"
#include "eval/eval_objects.h"
#include "eval/montage.h"
#include "eval/refine_checks.h"
#include "eval/refine_rows.h"
#include "eval/refine_shards.h"

namespace ppc {
namespace fs = std::filesystem;
namespace {

using FrameKey = std::pair<int, int>;  // scene_id, im_id

struct FrameData {
  FrameKey key;
  std::vector<size_t> rows;  // indices into the proposals
  cv::Mat rgb;
  CameraInfo camera;
};

struct RunTotals {
  std::map<std::string, int> status;
  int frames_without_proposal_time = 0, frames_with_differing_times = 0;
  std::vector<double> frame_times, initial_errors, final_errors;
  int iterations = 0, frames = 0, twins = 0, depth_corrected = 0;
  double error_time = 0.0, refine_time = 0.0;
};

// The problems of one batch of frames and where each came from.
struct BatchProblems {
  std::vector<std::unique_ptr<ErrorFunction>> fns;
  std::vector<RefineProblem> problems;
  std::vector<std::pair<size_t, size_t>> where;  // (frame, row) of each problem
  std::vector<Refiner::SeedKey> seed_keys;
};

class RefineRun {
 public:
  RefineRun(const RefineCommandOptions& args, const EvalConfig& config)
      : args_(args), config_(config), dataset_(args.dataset), refiner_(config.refine) {}

  int Run();

 private:
  void RefineFrames(std::vector<FrameData>& frames);
  BatchProblems MakeProblems(std::vector<FrameData>& frames);
  std::vector<FrameData> GroupFrames() const;
  ShardManifest ExpectedManifest(const std::string& proposals_bytes) const;
  bool SkipCompleteShard(const ShardManifest& expected) const;
  void WarnAboutTimes() const;
  void WriteOutputs(ShardManifest manifest, double t0) const;
  void MaybeWriteMontage(const FrameData& f, size_t row, const RefineResult& r);
  void WriteSummary(double wall_s) const;
  void AddTrace(const PoseEstimate& proposal, const RefineStats& stats);
  Renderer* renderer() {
    if (!renderer_) renderer_ = std::make_unique<Renderer>(config_.renderer);
    return renderer_.get();
  }
  // The mesh id of object `obj_id` in renderer() for montages and the edge check (uploaded once).
  int RendererMesh(int obj_id) {
    const auto it = overlay_mesh_.find(obj_id);
    if (it != overlay_mesh_.end()) return it->second;
    return overlay_mesh_[obj_id] = renderer()->AddMesh(objects_.at(obj_id).mesh);
  }

  const RefineCommandOptions& args_;
  const EvalConfig& config_;
  BopDataset dataset_;
  Refiner refiner_;
  std::unique_ptr<Renderer> renderer_;
  std::optional<cv::Size> image_size_;  // <dataset>/camera.json's, when it gives one
  std::map<int, EvalObject> objects_;
  std::map<int, int> overlay_mesh_;  // RendererMesh's
  std::vector<PoseEstimate> proposals_, refined_;
  std::vector<size_t> rows_;              // the proposals rows this run refines and writes (all, or the shard's)
  std::unique_ptr<RefineChecks> checks_;  // config.edge_check, config.second_opinion
  RunTotals totals_;
  int montages_written_ = 0;
  std::string trace_;  // --trace's lines, in the order the rows were refined
};

constexpr char kTraceHeader[] = "scene_id,im_id,obj_id,est_line,twin,iteration,estimated_error_px,R,t";

// --trace: one line per iterate of the kept run: iteration 0 is its start (the proposal, or its
// symmetric twin when twin is 1), the last the pose after the last step; the estimate is the
// objective's value there (the stencil's centre).
void RefineRun::AddTrace(const PoseEstimate& p, const RefineStats& stats) {
  for (size_t i = 0; i < stats.iterates.size(); ++i) {
    const double e = i < stats.errors.size() ? stats.errors[i] : stats.final_error;
    trace_ += fmt::format("{},{},{},{},{},{},{},{}\n", p.scene_id, p.im_id, p.obj_id, p.line_no,
                          stats.used_twin ? 1 : 0, i, e, FormatPoseFields(stats.iterates[i]));
  }
}

void RefineRun::MaybeWriteMontage(const FrameData& f, size_t row, const RefineResult& r) {
  if (args_.montage_dir.empty() || montages_written_ >= args_.montage_count) return;
  if (r.stats.status != RefineStatus::kOk || r.stats.iterates.empty()) return;
  const PoseEstimate& p = proposals_[row];
  const EvalObject& o = objects_.at(p.obj_id);
  // The patches the critic saw (its contract); the oracle sees none: the refiner's zoom at
  // montage_patch_size.
  PatchGeometry po;
  if (o.critic) {
    po = o.critic->patch();
  } else {
    po.zoom_scale = config_.refine.zoom_scale;
    po.reference_size = config_.refine.reference_patch_size;
    po.input_size = config_.montage_patch_size;
    po.render_size = std::max(1, po.input_size / 2);
  }
  const std::string path =
      fmt::format("{}/montage_{:06d}_{:06d}_{:06d}_{}.png", args_.montage_dir, p.scene_id, p.im_id, p.obj_id, row);
  WriteRefineMontage(*renderer(), RendererMesh(p.obj_id), o.model.diameter_mm, f.rgb, f.camera.k, r.stats, po, path);
  ++montages_written_;
}

// Loads the frames' images and cameras and builds one problem per row.
BatchProblems RefineRun::MakeProblems(std::vector<FrameData>& frames) {
  BatchProblems b;
  for (size_t fi = 0; fi < frames.size(); ++fi) {
    FrameData& f = frames[fi];
    const Scene& scene = dataset_.LoadScene(args_.split, f.key.first);
    f.camera = FrameCamera(scene, dataset_.SceneDir(args_.split, f.key.first), f.key.second);
    f.rgb = ReadFrameRgb(dataset_.RgbPath(args_.split, f.key.first, f.key.second), f.camera.k, image_size_);
    const auto gt_it = scene.gt.find(f.key.second);
    for (size_t ri = 0; ri < f.rows.size(); ++ri) {
      const size_t row = f.rows[ri];
      b.seed_keys.push_back(FrameSeedKey(f.key.first, f.key.second, ri));
      const PoseEstimate& p = proposals_[row];
      const EvalObject& o = objects_.at(p.obj_id);
      if (o.critic) {
        b.fns.push_back(MakeCriticError(o, f.rgb, f.camera.k, &p.cam_from_model));
      } else {
        const int gi = gt_it == scene.gt.end() ? -1 : NearestGt(gt_it->second, p.obj_id, p.cam_from_model);
        if (gi < 0)
          PPC_LOG_WARN("oracle: no ground truth of object {} in scene {} image {}", p.obj_id, f.key.first,
                       f.key.second);
        b.fns.push_back(gi < 0 ? nullptr
                               : std::make_unique<OracleErrorFunction>(
                                     f.camera.k, o.points, o.model.diameter_mm, gt_it->second[gi].cam_from_model,
                                     std::vector<Rigid3d>{},
                                     OracleErrorOptions{config_.refine.zoom_scale, config_.refine.reference_patch_size,
                                                        config_.oracle.max_points}));
      }
      b.problems.push_back(
          RefineProblem{p.cam_from_model, f.camera.k, f.rgb.cols, f.rgb.rows, o.model, b.fns.back().get()});
      b.where.emplace_back(fi, row);
    }
  }
  return b;
}

void RefineRun::RefineFrames(std::vector<FrameData>& frames) {
  const BatchProblems b = MakeProblems(frames);
  const std::vector<std::pair<size_t, size_t>>& where = b.where;
  const std::vector<RefineResult> results = refiner_.RefineMany(b.problems, b.seed_keys);
  const double t = results.empty() ? 0.0 : results.front().stats.time_s;
  const double frame_refine_s = t / std::max<size_t>(1, frames.size());
  totals_.frame_times.push_back(frame_refine_s);
  totals_.frames += static_cast<int>(frames.size());
  std::vector<double> frame_time(frames.size(), frame_refine_s);
  if (args_.time_mode == RefineTimeMode::kTotal) {
    for (size_t fi = 0; fi < frames.size(); ++fi) {
      bool differ = false;
      const double proposal_s = ProposalTime(proposals_, frames[fi].rows, &differ);
      totals_.frames_with_differing_times += differ;
      if (proposal_s < 0)
        ++totals_.frames_without_proposal_time;
      else
        frame_time[fi] += proposal_s;
    }
  }
  for (size_t i = 0; i < results.size(); ++i) {
    const RefineResult& r = results[i];
    PoseEstimate& out = refined_[where[i].second];
    out.cam_from_model = r.cam_from_model;
    out.time_s = frame_time[where[i].first];
    ++totals_.status[RefineStatusName(r.stats.status)];
    if (r.stats.status != RefineStatus::kOk) continue;
    totals_.iterations = std::max(totals_.iterations, r.stats.iterations);
    totals_.twins += r.stats.used_twin;
    totals_.depth_corrected += r.stats.depth_corrected;
    totals_.initial_errors.push_back(r.stats.initial_error);
    totals_.final_errors.push_back(r.stats.final_error);
    const FrameData& f = frames[where[i].first];
    const PoseEstimate& p = proposals_[where[i].second];
    if (!args_.trace.empty()) AddTrace(p, r.stats);
    if (checks_->enabled() && !checks_->Keep(f.rgb, f.camera.k, p.obj_id, p.cam_from_model, out.cam_from_model))
      out.cam_from_model = p.cam_from_model;
    MaybeWriteMontage(frames[where[i].first], where[i].second, r);
  }
  if (!results.empty()) totals_.error_time += results.front().stats.error_time_s;
  totals_.refine_time += t;
}

void RefineRun::WriteSummary(double wall_s) const {
  nlohmann::json j;
  j["rows"] = rows_.size();
  if (args_.num_shards > 0) {
    j["num_shards"] = args_.num_shards;
    j["shard_index"] = args_.shard_index;
  }
  j["frames"] = totals_.frames;
  j["critics"] = args_.critics;
  if (!args_.fallback.empty()) j["fallback"] = args_.fallback;
  j["status"] = totals_.status;
  j["iterations"] = totals_.iterations;
  j["wall_s"] = wall_s;
  j["mean_frame_s"] = Mean(totals_.frame_times);
  j["mean_iteration_s"] = totals_.iterations > 0 ? Mean(totals_.frame_times) / totals_.iterations : 0.0;
  j["refine_s"] = totals_.refine_time;
  j["share_in_error_function"] = totals_.refine_time > 0 ? totals_.error_time / totals_.refine_time : 0.0;
  j["symmetric_twin_kept"] = totals_.twins;
  j["depth_corrected"] = totals_.depth_corrected;
  checks_->Summarise(&j);
  j["mean_initial_estimated_error_px"] = Mean(totals_.initial_errors);
  j["mean_final_estimated_error_px"] = Mean(totals_.final_errors);
  const std::string path = (fs::path(args_.out).replace_extension("").string()) + ".summary.json";
  WriteFileAtomic(path, j.dump(2) + "\n");
  std::cout << fmt::format(
                   "ppc_eval refine: {} rows, {} frames, {:.3f} s/frame, {:.4f} s/iteration, est. error "
                   "{:.2f} -> {:.2f} px; {} and {}",
                   rows_.size(), totals_.frames, j["mean_frame_s"].get<double>(), j["mean_iteration_s"].get<double>(),
                   Mean(totals_.initial_errors), Mean(totals_.final_errors), args_.out, path)
            << std::endl;
}

std::vector<FrameData> RefineRun::GroupFrames() const {
  std::vector<FrameData> frames;
  for (auto& [key, rows] : GroupRowsByFrame(proposals_, rows_))
    frames.push_back(FrameData{key, std::move(rows), {}, {}});
  return frames;
}

ShardManifest RefineRun::ExpectedManifest(const std::string& proposals_bytes) const {
  ShardManifest m;
  m.num_shards = args_.num_shards;
  m.shard_index = args_.shard_index;
  m.proposals = args_.proposals;
  m.proposals_hash = ContentHash(proposals_bytes);
  m.proposals_rows = proposals_.size();
  m.run_hash =
      ContentHash(fmt::format("{}|critics={}{}|split={}|batch_frames={}|time={}", OptionsHash(config_), args_.critics,
                              args_.fallback.empty() ? "" : "|fallback=" + args_.fallback, args_.split,
                              args_.batch_frames, args_.time_mode == RefineTimeMode::kRefine ? "refine" : "total"));
  m.rows = rows_;
  return m;
}

// True (info line + summary) if an earlier run of this shard is complete; else drops a stale sidecar.
bool RefineRun::SkipCompleteShard(const ShardManifest& expected) const {
  std::string why;
  if (ShardComplete(args_.out, expected, &why)) {
    PPC_LOG_INFO("shard {} of {}: {} and its sidecar are complete for these proposals; skipped", args_.shard_index,
                 args_.num_shards, args_.out);
    std::cout << fmt::format("ppc_eval refine: shard {} of {} already complete ({} rows in {}); skipped",
                             args_.shard_index, args_.num_shards, rows_.size(), args_.out)
              << std::endl;
    return true;
  }
  if (fs::exists(SidecarPath(args_.out))) {
    PPC_LOG_INFO("shard {} of {}: refining again: {}", args_.shard_index, args_.num_shards, why);
    fs::remove(SidecarPath(args_.out));
  }
  return false;
}

void RefineRun::WarnAboutTimes() const {
  if (totals_.frames_without_proposal_time > 0) {
    PPC_LOG_WARN(
        "{} of {} frames have proposals with time -1 (unknown) in {}: their refined time is the "
        "refinement's alone, not the whole method's",
        totals_.frames_without_proposal_time, totals_.frames, args_.proposals);
  }
  if (totals_.frames_with_differing_times > 0) {
    PPC_LOG_WARN(
        "{} frames of {} have rows with different times (BOP expects one per image): the largest was "
        "added to the refinement time",
        totals_.frames_with_differing_times, args_.proposals);
  }
}

// The CSV (this run's rows, in the proposals' order), then for a shard its sidecar, then the summary.
void RefineRun::WriteOutputs(ShardManifest manifest, double t0) const {
  std::vector<PoseEstimate> rows;
  for (const size_t i : rows_) rows.push_back(refined_[i]);
  WriteResultsCsv(rows, args_.out);
  if (!args_.trace.empty()) WriteFileAtomic(args_.trace, std::string(kTraceHeader) + "\n" + trace_);
  if (args_.num_shards > 0) {
    manifest.csv_hash = ContentHash(ReadFile(args_.out));
    WriteShardManifest(manifest, args_.out);
  }
  WriteSummary(NowSeconds() - t0);
}

int RefineRun::Run() {
  const double t0 = NowSeconds();
  const std::string proposals_bytes = ReadFile(args_.proposals);
  proposals_ = ReadResultsCsv(args_.proposals);
  refined_ = proposals_;
  if (args_.num_shards > 0) {
    rows_ = ShardRows(proposals_, args_.num_shards, args_.shard_index);
  } else {
    for (size_t i = 0; i < proposals_.size(); ++i) rows_.push_back(i);
  }
  const ShardManifest manifest = args_.num_shards > 0 ? ExpectedManifest(proposals_bytes) : ShardManifest{};
  if (args_.num_shards > 0 && SkipCompleteShard(manifest)) return 0;
  if (args_.num_shards > 0 && rows_.empty()) {
    PPC_LOG_WARN("shard {} of {} has no frames (fewer frames than shards in {}): a header-only CSV", args_.shard_index,
                 args_.num_shards, args_.proposals);
  }
  std::vector<PoseEstimate> rows;
  for (const size_t i : rows_) rows.push_back(proposals_[i]);
  CheckEstimatesInSplit(dataset_, args_.split, rows, args_.proposals);  // before any work
  image_size_ = DatasetImageSize(dataset_.root());
  std::vector<FrameData> frames = GroupFrames();
  std::set<int> ids;
  for (const size_t i : rows_) ids.insert(proposals_[i].obj_id);
  Renderer* r = args_.critics == "oracle" ? nullptr : renderer();
  objects_ =
      LoadEvalObjects(dataset_, std::vector<int>(ids.begin(), ids.end()), args_.critics, config_, r, args_.fallback);
  checks_ = std::make_unique<RefineChecks>(
      config_, objects_, [this] { return renderer(); }, [this](int obj_id) { return RendererMesh(obj_id); });
  if (!args_.montage_dir.empty()) EnsureDirectory(args_.montage_dir);
  Progress progress("refine frames", static_cast<int64_t>(frames.size()));
  for (size_t b = 0; b < frames.size(); b += args_.batch_frames) {
    std::vector<FrameData> batch(frames.begin() + b, frames.begin() + std::min(frames.size(), b + args_.batch_frames));
    RefineFrames(batch);
    progress.Add(static_cast<int64_t>(batch.size()));
  }
  progress.Finish();
  WarnAboutTimes();
  WriteOutputs(manifest, t0);
  return 0;
}

}  // namespace

void RefineCommandOptions::Check() const {
  PPC_CHECK_MSG(!dataset.empty(), "--dataset is required");
  PPC_CHECK_MSG(!proposals.empty(), "--proposals is required");
  PPC_CHECK_MSG(!out.empty(), "--out is required");
  PPC_CHECK_MSG(!IsStdout(out),
                "--out -: refine writes OUT.summary.json and resolved_config.yaml beside its CSV, "
                "so it needs a file name");
  PPC_CHECK_MSG(!critics.empty(), "--critics is required (a folder, 'generic', a checkpoint or 'oracle')");
  PPC_CHECK_MSG(fallback.empty() || critics != "oracle", "--fallback needs --critics DIR: the oracle needs no critic");
  PPC_CHECK_GE(montage_count, 0);
  PPC_CHECK_GE(batch_frames, 1);
  PPC_CHECK_GE(num_shards, 0);
  PPC_CHECK_MSG(num_shards > 0 || shard_index == 0, "--shard-index needs --num-shards");
  PPC_CHECK_MSG(shard_index >= 0 && (num_shards == 0 || shard_index < num_shards),
                fmt::format("--shard-index {} is not in [0, --num-shards {})", shard_index, num_shards));
}

int RunRefine(const RefineCommandOptions& options) {
  options.Check();
  const EvalConfig config = LoadOptions<EvalConfig>(options.config, options.overrides);
  WriteResolvedConfig(config, (fs::path(options.out).parent_path() / "resolved_config.yaml").string());
  return RefineRun(options, config).Run();
}

void SetupRefine(CLI::App& app) {
  auto opt = std::make_shared<RefineCommandOptions>();
  CLI::App* sub = app.add_subcommand("refine", "refine BOP results CSV proposals with the critic or the oracle");
  sub->add_option("--config", opt->config, "YAML config (configs/eval/*.yaml)");
  sub->add_option("--set", opt->overrides, "config override key.path=value (repeatable)");
  sub->add_option("--dataset", opt->dataset, "BOP dataset root")->required();
  sub->add_option("--split", opt->split, "split folder, e.g. test");
  sub->add_option("--proposals", opt->proposals, "proposals, BOP results CSV")->required();
  sub->add_option("--critics", opt->critics,
                  "folder of obj_XXXXXX/ ppc_train outputs, 'generic' (the shipped object-agnostic critic for every "
                  "object), a checkpoint file (for every object), or 'oracle'")
      ->required();
  sub->add_option("--fallback", opt->fallback,
                  "critic of the objects the --critics folder has no obj_XXXXXX/ for: 'generic', a checkpoint or a "
                  "run folder (without it such an object is an error)");
  sub->add_option("--out", opt->out, "refined poses, BOP results CSV")->required();
  sub->add_option("--montage-dir", opt->montage_dir, "write iterate montages (PNG) here");
  sub->add_option("--trace", opt->trace,
                  "write every iterate of every refinement here (CSV: scene_id, im_id, obj_id, est_line, twin, "
                  "iteration, estimated_error_px, R, t)");
  sub->add_option("--montage-count", opt->montage_count, "number of montages")->check(IntInRange(0, 100000));
  sub->add_option("--batch-frames", opt->batch_frames, "frames refined jointly (batched)")->check(IntInRange(1, 4096));
  sub->add_option("--num-shards", opt->num_shards,
                  "refine only shard --shard-index of this many (frame k of the sorted (scene, image) list goes to "
                  "shard k mod N) and write <out>.shard.json; 0: all rows, no sidecar")
      ->check(IntInRange(0, 100000));
  sub->add_option("--shard-index", opt->shard_index, "this run's shard, 0 .. --num-shards - 1")
      ->check(IntInRange(0, 99999));
  AddEnumOption(sub, "--time", &opt->time_mode,
                "the output's time column: total (proposal + refinement per image, BOP) or refine");
  sub->callback([opt]() {
    CheckCommandLine(*opt);
    RunRefine(*opt);
  });
}

}  // namespace ppc

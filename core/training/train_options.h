// Options of ppc_train (configs/train/*.yaml), one struct per section; paper values as defaults
// (ARCHITECTURE.md "Defaults", paper appendix A.2-A.3).
#pragma once

#include <cstdint>
#include <string>

#include "core/model/critic_options.h"
#include "core/util/check.h"
#include "core/util/device_choice.h"

namespace ppc {

// Proposal sampling from the ground truth (appendix A.3): one perturbation kind per proposal. Not in
// the paper: with probability joint_share a proposal instead perturbs rotation, lateral position and
// depth together, each with its joint_* sigma times one common factor ~ U(0, 1), so that small
// errors of every kind at once (what refinement starts from and converges through) are well covered;
// the paper's scheme then fills the remaining 1 - joint_share in its 30/30/40 proportions.
struct ProposalOptions {
  double rotation_share = 0.3;       // probability of a rotation about a random axis through the centre
  double lateral_share = 0.3;        // probability of a lateral translation (the rest: depth)
  double rotation_sigma_deg = 45.0;  // angle ~ N(0, sigma), degrees
  double lateral_sigma_diam = 0.1;   // lateral offset (x, y) ~ N(0, sigma * diameter), mm
  double depth_log_sigma = 0.05;     // t scaled by exp(N(0, sigma)) (log-normal depth)
  double joint_share = 0.0;          // probability of a joint small perturbation (paper: 0)
  double joint_rotation_sigma_deg = 10.0;
  double joint_lateral_sigma_diam = 0.04;
  double joint_depth_log_sigma = 0.06;
  // > 0: the joint factor is log-uniform on [joint_log_min, 1) instead of U(0, 1), so that every
  // scale of error down to joint_log_min of the joint sigmas gets the same share of samples.
  double joint_log_min = 0.0;
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("rotation_share", rotation_share);
    v("lateral_share", lateral_share);
    v("rotation_sigma_deg", rotation_sigma_deg);
    v("lateral_sigma_diam", lateral_sigma_diam);
    v("depth_log_sigma", depth_log_sigma);
    v("joint_share", joint_share);
    v("joint_rotation_sigma_deg", joint_rotation_sigma_deg);
    v("joint_lateral_sigma_diam", joint_lateral_sigma_diam);
    v("joint_depth_log_sigma", joint_depth_log_sigma);
    v("joint_log_min", joint_log_min);
  }
};

// How one training sample is built (sec. 3 Part I and II).
struct SampleOptions {
  double zoom_scale = 1.2;           // patch side / projected diameter
  int reference_patch = 512;         // eq. (1) is measured in pixels of this patch size
  double target_saturation_px = 50;  // the regression target is min(error, this)
  int model_points = 1000;           // model vertices used for eq. (1) (evenly subsampled)
  // Not in the paper (which trains on plain eq. (1)): for an object with symmetries in
  // models_info.json, the target is the smallest eq. (1) error over the ground truth's symmetric
  // equivalents (continuous symmetries sampled every symmetry_step_deg). A truly symmetric object
  // looks the same under all of them, so the plain error gives one image pair several targets.
  bool symmetric_target = false;
  double symmetry_step_deg = 5.0;
  // Not in the paper: the observed patch of each sample is taken from its frame with the colours
  // mapped at the sample's proposal as refinement's critic.colour_match maps them (off, gain,
  // affine; core/refine/patches.h MatchFrameColours), so that a critic refined with that mapping
  // was trained on what it then sees.
  std::string colour_match = "off";
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("zoom_scale", zoom_scale);
    v("reference_patch", reference_patch);
    v("target_saturation_px", target_saturation_px);
    v("model_points", model_points);
    v("symmetric_target", symmetric_target);
    v("symmetry_step_deg", symmetry_step_deg);
    v("colour_match", colour_match);
  }
};

// Where samples come from and how they are produced.
struct DataOptions {
  double real_share = 0.0;    // share of samples from --real-split frames (0 = shards only)
  double val_fraction = 0.1;  // held-out tail of the shard samples used for validation
  int val_samples = 200;      // validation proposals (fixed seed, drawn once)
  int workers = 2;            // batch-building threads, each with its own Renderer/EGL context
  int prefetch_batches = 4;   // batches built ahead of the trainer
  bool cache_frames = true;   // decode every shard frame once and keep it in memory
  int render_threads = 1;     // LP_NUM_THREADS for llvmpipe (software GL) unless set; 0 = leave it
  // Not in the paper: a share of the training samples observe frames generated during training, with
  // ppc_datagen's randomisation (core/synth/frame_generator.h), so that a CPU run of many epochs sees
  // thousands of frames instead of overfitting the few hundred of its shards. Each batch generates
  // up to online_frames_per_batch new frames (seeded by seed, epoch, batch) and draws its online
  // samples among them; validation stays on the shards' held-out tail.
  double online_share = 0.0;          // share of training samples from online frames (0 = none)
  int online_frames_per_batch = 2;    // new frames per batch (their cost is the render worker's)
  std::string online_datagen_config;  // datagen YAML of the randomisation; "" = SHARDS/resolved_config.yaml
  std::string online_backgrounds;     // photo folder (VOC) for online frames; "" = procedural
  // Not in the paper: training samples come in groups of this many proposals on ONE observation
  // (the same shard, online or real frame; each proposal drawn on its own), so that
  // train.pair_weight can compare the critic's estimates where refinement does: between poses of one
  // frame. 1 = every sample draws its own frame (the paper's sampling).
  int group_size = 1;
  // Validation in groups of this many proposals on one held-out frame (a pool's validation has
  // groups of 4 whatever this is), scored within each frame as well (FrameRanking: what refinement
  // compares). 1 = independent samples, the validation set of every earlier run.
  int val_group_size = 1;
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("real_share", real_share);
    v("val_fraction", val_fraction);
    v("val_samples", val_samples);
    v("workers", workers);
    v("prefetch_batches", prefetch_batches);
    v("cache_frames", cache_frames);
    v("render_threads", render_threads);
    v("online_share", online_share);
    v("online_frames_per_batch", online_frames_per_batch);
    v("online_datagen_config", online_datagen_config);
    v("online_backgrounds", online_backgrounds);
    v("group_size", group_size);
    v("val_group_size", val_group_size);
  }
};

// Optimisation schedule and loss (appendix A.2).
struct ScheduleOptions {
  int epochs = 75;
  int batches_per_epoch = 42;
  int batch_size = 12;
  double lr = 5e-5;       // Adam learning rate
  double lr_gamma = 0.3;  // lr multiplied by this every lr_step_epochs
  int lr_step_epochs = 10;
  double weight_decay = 5e-4;   // L2 regularisation (Adam weight_decay)
  double reproj_weight = 0.01;  // weight of the L1 reprojection loss
  // Not in the paper: > 0 takes the L1 loss between log(e + offset) of prediction and target instead
  // of between e, so a 1 px miss at 3 px weighs as much as a 10 px miss at 40 px (relative accuracy,
  // what ranking small errors needs). 0 = the paper's plain L1.
  double reproj_log_offset_px = 0.0;
  double seg_weight = 0.3;  // weight of the per-pixel BCE segmentation loss
  // Not in the paper: weight of the per-cell BCE loss of the silhouette-mismatch head
  // (model.mismatch_head, which needs this > 0).
  double mismatch_weight = 0.0;
  // Not in the paper: weight of the pairwise loss over the samples of one group (data.group_size):
  // mean over pairs i < j of one observation of |(e_i - e_j) - (t_i - t_j)| (estimates e, saturated
  // targets t, px). It trains the differences between poses of one frame, which the optimiser's
  // finite differences read, free of a per-frame offset. Needs data.group_size > 1. 0 = off.
  double pair_weight = 0.0;
  uint64_t seed = 1;       // every random choice derives from it
  std::string pretrained;  // PPCW file of FlowNet2-S weights ("" = random init)
  // A ppc critic to start from (ppc_train --init): "generic" (the shipped object-agnostic critic,
  // configs/critics/generic/), a checkpoint file or a ppc_train output folder; its weights (its
  // moving average when it has one) replace the random init. Its model options (dropout aside)
  // and patch geometry must be this run's. "" = none. Excludes `pretrained`.
  std::string init;
  DeviceChoice device = DeviceChoice::kAuto;  // auto (CUDA when available) | cpu | cuda
  int intra_op_threads = 0;                   // torch CPU threads (0 = torch's default)
  int stop_after_epochs = 0;                  // > 0: stop (as if killed) after this many epochs; for tests
  // Not in the paper: > 0 keeps an exponential moving average of the weights (and BatchNorm
  // statistics) with this decay per step (warmed up as min(decay, (1 + step) / (10 + step))); the
  // average is what validation scores and critic.pt holds. Smooths the epoch-to-epoch swings of
  // small-batch training. 0: off (critic.pt = the last weights).
  double weight_average = 0.0;
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("epochs", epochs);
    v("batches_per_epoch", batches_per_epoch);
    v("batch_size", batch_size);
    v("lr", lr);
    v("lr_gamma", lr_gamma);
    v("lr_step_epochs", lr_step_epochs);
    v("weight_decay", weight_decay);
    v("reproj_weight", reproj_weight);
    v("reproj_log_offset_px", reproj_log_offset_px);
    v("seg_weight", seg_weight);
    v("mismatch_weight", mismatch_weight);
    v("pair_weight", pair_weight);
    v("seed", seed);
    v("pretrained", pretrained);
    v("init", init);
    v("device", device);
    v("intra_op_threads", intra_op_threads);
    v("stop_after_epochs", stop_after_epochs);
    v("weight_average", weight_average);
  }
};

struct TrainOptions {
  CriticOptions model;
  ProposalOptions proposals;
  SampleOptions sample;
  DataOptions data;
  ScheduleOptions train;
  void Check() const;
  // The critic's contract for these options (core/geometry/patch_geometry.h): the model's input and
  // render sizes and supersampling, the sample's zoom scale and reference patch. Made here only.
  PatchGeometry Patches() const { return model.Patches(sample.zoom_scale, sample.reference_patch); }
  template <class V>
  void VisitFields(V& v) {
    v("model", model);
    v("proposals", proposals);
    v("sample", sample);
    v("data", data);
    v("train", train);
  }
};

// The command line's paths and ids.
struct TrainPaths {
  std::string dataset;      // BOP root (models/, models_info.json, real splits)
  int obj_id = 0;           // the object of a per-object critic (0 with a pool)
  std::string objects;      // a pool (core/io/bop/object_pool.h syntax: "1-1150", "all"); "" = obj_id alone
  std::string val_objects;  // the pool's validation objects, disjoint from `objects`
  std::string shards;       // shard folder (with manifest.json) or ppc_datagen --out (obj_XXXXXX inside)
  std::string out;          // output folder
  std::string real_split;   // "" = shards only
  std::string real_list;    // "scene_id im_id" per line
  bool resume = false;
  // > 0: stop cleanly after the first epoch that ends this many minutes after the start (a long
  // run split over sessions: the checkpoint of that epoch is written, --resume continues).
  double stop_after_minutes = 0;
  bool resume_changed_config = false;  // --resume-changed-config: resume although the config changed
  // One critic over a pool of objects (--objects), trained and validated on online frames only.
  bool is_pool() const { return !objects.empty(); }
};

}  // namespace ppc

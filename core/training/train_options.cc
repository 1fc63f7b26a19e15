#include "core/training/train_options.h"

#include "core/geometry/patch_geometry.h"  // IsColourMatchMode

namespace ppc {

void ProposalOptions::Check() const {
  PPC_CHECK_GE(rotation_share, 0.0);
  PPC_CHECK_GE(lateral_share, 0.0);
  PPC_CHECK_LE(rotation_share + lateral_share, 1.0);
  PPC_CHECK_GE(rotation_sigma_deg, 0.0);
  PPC_CHECK_GE(lateral_sigma_diam, 0.0);
  PPC_CHECK_GE(depth_log_sigma, 0.0);
  PPC_CHECK_GE(joint_share, 0.0);
  PPC_CHECK_LT(joint_share, 1.0);
  PPC_CHECK_GE(joint_rotation_sigma_deg, 0.0);
  PPC_CHECK_GE(joint_lateral_sigma_diam, 0.0);
  PPC_CHECK_GE(joint_depth_log_sigma, 0.0);
  PPC_CHECK_GE(joint_log_min, 0.0);
  PPC_CHECK_LT(joint_log_min, 1.0);
}

void SampleOptions::Check() const {
  PPC_CHECK_GT(zoom_scale, 0.0);
  PPC_CHECK_GT(reference_patch, 0);
  PPC_CHECK_GT(target_saturation_px, 0.0);
  PPC_CHECK_GE(model_points, 1);
  PPC_CHECK_LE(model_points, 10000000);
  PPC_CHECK_LE(reference_patch, 4096);
  PPC_CHECK_GT(symmetry_step_deg, 0.0);
  PPC_CHECK_MSG(IsColourMatchMode(colour_match), "sample.colour_match '" << colour_match << "': off, gain or affine");
}

void DataOptions::Check() const {
  PPC_CHECK_GE(real_share, 0.0);
  PPC_CHECK_LE(real_share, 1.0);
  PPC_CHECK_GT(val_fraction, 0.0);
  PPC_CHECK_LT(val_fraction, 1.0);
  PPC_CHECK_GE(val_samples, 2);
  PPC_CHECK_LE(val_samples, 1000000);
  PPC_CHECK_GE(workers, 1);
  PPC_CHECK_LE(workers, 256);
  PPC_CHECK_GE(prefetch_batches, 1);
  PPC_CHECK_LE(prefetch_batches, 256);
  PPC_CHECK_GE(render_threads, 0);
  PPC_CHECK_GE(online_share, 0.0);
  PPC_CHECK_LE(real_share + online_share, 1.0);
  PPC_CHECK_GE(online_frames_per_batch, 1);
  PPC_CHECK_GE(group_size, 1);
  PPC_CHECK_LE(group_size, 65536);
  PPC_CHECK_GE(val_group_size, 1);
  PPC_CHECK_LE(val_group_size, 65536);
}

void ScheduleOptions::Check() const {
  PPC_CHECK_MSG(pretrained.empty() || init.empty(),
                "train.pretrained (FlowNet2-S weights) and train.init (a ppc critic) exclude each other");
  PPC_CHECK_GE(epochs, 1);
  PPC_CHECK_LE(epochs, 1000000);
  PPC_CHECK_GE(batches_per_epoch, 1);
  PPC_CHECK_LE(batches_per_epoch, 100000000);
  PPC_CHECK_GE(batch_size, 1);
  PPC_CHECK_LE(batch_size, 65536);  // resource limit: checked before a batch is allocated
  PPC_CHECK_GT(lr, 0.0);
  PPC_CHECK_GT(lr_gamma, 0.0);
  PPC_CHECK_GE(lr_step_epochs, 1);
  PPC_CHECK_GE(weight_decay, 0.0);
  PPC_CHECK_GE(intra_op_threads, 0);
  PPC_CHECK_GE(stop_after_epochs, 0);
  PPC_CHECK_GE(reproj_log_offset_px, 0.0);
  PPC_CHECK_GE(mismatch_weight, 0.0);
  PPC_CHECK_GE(pair_weight, 0.0);
  PPC_CHECK_GE(weight_average, 0.0);
  PPC_CHECK_LT(weight_average, 1.0);
}

void TrainOptions::Check() const {
  model.Check();
  proposals.Check();
  sample.Check();
  data.Check();
  train.Check();
  PPC_CHECK_MSG(model.mismatch_head == (train.mismatch_weight > 0),
                "model.mismatch_head and train.mismatch_weight > 0 go together (got " << model.mismatch_head << ", "
                                                                                      << train.mismatch_weight << ")");
  PPC_CHECK_MSG(train.pair_weight == 0 || data.group_size > 1,
                "train.pair_weight > 0 compares the samples of one group: set data.group_size > 1");
}

}  // namespace ppc

# Phase 2 of the generic critic (issue 13), from session 13: configs/train/generic.yaml's run
# continued from its end state (epoch 250, 1 million samples at render size 64) for 100 more epochs
# with the proposal rendered at 128 px (model.render_size), the size every fine-tune of the demo
# renders at (docs/training.md: the fine near range lives in the detail that S/2 drops). The
# learning rate goes on by generic.yaml's steps (9e-5 to epoch 300, 2.7e-5 after). Everything else
# is generic.yaml's. Run by
#   PPC_GENERIC_CONFIG=configs/train/generic_128.yaml tools/pretrain_generic.sh MINUTES
# (its first run passes --resume-changed-config, recorded in the log: render_size 0 -> 128,
# epochs 250 -> 350); configs/critics/generic/critic.pt is replaced when epoch 350 is done.
model: {backbone: flownets, input_size: 128, width: 0.25, fc_hidden: 256, dropout: 0.3, batch_norm: true, render_size: 128}
proposals: {rotation_share: 0.3, lateral_share: 0.3, rotation_sigma_deg: 45, lateral_sigma_diam: 0.1, depth_log_sigma: 0.05,
            joint_share: 0.5, joint_rotation_sigma_deg: 10, joint_lateral_sigma_diam: 0.04, joint_depth_log_sigma: 0.06}
sample: {zoom_scale: 1.2, reference_patch: 512, target_saturation_px: 50, model_points: 500, symmetric_target: true}
data: {val_samples: 1200, workers: 1, prefetch_batches: 4, render_threads: 1,
       online_share: 1.0, online_frames_per_batch: 4, online_datagen_config: configs/datagen/generic.yaml}
train:
  epochs: 350
  batches_per_epoch: 250
  batch_size: 16
  lr: 1.0e-3
  lr_gamma: 0.3
  lr_step_epochs: 100
  weight_decay: 5.0e-4
  reproj_weight: 0.01
  seg_weight: 0.3
  seed: 1
  pretrained: ""
  device: auto
  intra_op_threads: 1
  weight_average: 0.999

# Phase 4 of the generic critic (issue 13, session 22): phase 2's end state (epoch 350, render size
# 128, the shipped critic) continues for 100 more epochs (400,000 samples, epochs 351-450) on online
# frames of configs/datagen/generic_photo.yaml, the colour and tone randomisation widened towards the
# photorealistic splits, where the epoch-350 critic loses 6 of 80 reproj-s-5px passes zero-shot on
# seed 13 (docs/photoreal.md). Proposals are phase 2's (joint_share 0.5), the learning rate goes on
# by generic.yaml's steps (2.7e-5 to epoch 400, 8.1e-6 after). Everything else is generic_128.yaml's.
# The validation set of this config is drawn from its own randomisation; the figures comparable
# with phases 1-3 come from
#   ppc_train --config configs/train/generic_128.yaml --dataset generic_pool --objects 1-1150 \
#             --val-objects 1151-1200 --out OUT --validate CRITIC
# Run by  PPC_GENERIC_CONFIG=configs/train/generic_photo.yaml tools/pretrain_generic.sh MINUTES
# (its first run with PPC_GENERIC_RESUME_CHANGED=1; the changes are logged). Measured in session 22
# after epoch 394 (docs/training.md, "Phase 4"): level with the epoch-350 critic within the noise
# (photoreal seeds 12-14 pooled 39.8 / 87.1 / 44.9 against 40.0 / 86.7 / 45.1), so neither its state
# nor a critic of it is shipped; configs/critics/generic/ stays phase 2's.
model: {backbone: flownets, input_size: 128, width: 0.25, fc_hidden: 256, dropout: 0.3, batch_norm: true, render_size: 128}
proposals: {rotation_share: 0.3, lateral_share: 0.3, rotation_sigma_deg: 45, lateral_sigma_diam: 0.1, depth_log_sigma: 0.05,
            joint_share: 0.5, joint_rotation_sigma_deg: 10, joint_lateral_sigma_diam: 0.04, joint_depth_log_sigma: 0.06}
sample: {zoom_scale: 1.2, reference_patch: 512, target_saturation_px: 50, model_points: 500, symmetric_target: true}
data: {val_samples: 1200, workers: 1, prefetch_batches: 4, render_threads: 1,
       online_share: 1.0, online_frames_per_batch: 4, online_datagen_config: configs/datagen/generic_photo.yaml}
train:
  epochs: 450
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

# Phase 3 of the generic critic (issue 13), from session 18: the fine end of a coarse-to-fine
# curriculum. Refinement spends nearly all its iterations within a few pixels of eq. (1), where the
# epoch-350 critic ranks poorly (pool validation near-range Spearman 0.164 against 0.612 overall)
# and the ADD(-S) it leaves is bounded by depth errors of ~3 % that it cannot see. So phase 2's end
# state (epoch 350, render size 128) continues for 70 more epochs (280,000 samples) with
# proposals.joint_share 0.8 (phase 2: 0.5): four in five proposals are small joint errors (rotation
# 10 deg, lateral 0.04 d, depth 0.06 log, times one U(0,1) factor), the rest the paper's 30/30/40
# scheme, so the coarse errors stay in view. The learning rate goes on by generic.yaml's steps
# (2.7e-5 to epoch 400, 8.1e-6 after). Everything else is generic_128.yaml's. (Tried first and
# dropped: the rate restarted at 9e-5 with two online frames per batch instead of four; after 11
# epochs the pool validation below had fallen from 0.612 / near 0.164 to 0.557 / 0.143.)
# The validation set of this config is drawn from its own proposal mixture; the figures
# comparable with phases 1-2 come from
#   ppc_train --config configs/train/generic_128.yaml --dataset generic_pool --objects 1-1150 \
#             --val-objects 1151-1200 --out OUT --validate CRITIC
# Run by  PPC_GENERIC_CONFIG=configs/train/generic_fine.yaml tools/pretrain_generic.sh MINUTES
# (its first run with PPC_GENERIC_RESUME_CHANGED=1; the changes are logged). Measured in session 18
# (docs/training.md, "Phase 3"): mixed against the epoch-350 critic (kettle +6 ADD(-S), photoreal
# -4), so it is not the shipped critic; a completed run of it replaces critic.pt, as phase 2 did.
model: {backbone: flownets, input_size: 128, width: 0.25, fc_hidden: 256, dropout: 0.3, batch_norm: true, render_size: 128}
proposals: {rotation_share: 0.3, lateral_share: 0.3, rotation_sigma_deg: 45, lateral_sigma_diam: 0.1, depth_log_sigma: 0.05,
            joint_share: 0.8, joint_rotation_sigma_deg: 10, joint_lateral_sigma_diam: 0.04, joint_depth_log_sigma: 0.06}
sample: {zoom_scale: 1.2, reference_patch: 512, target_saturation_px: 50, model_points: 500, symmetric_target: true}
data: {val_samples: 1200, workers: 1, prefetch_batches: 4, render_threads: 1,
       online_share: 1.0, online_frames_per_batch: 4, online_datagen_config: configs/datagen/generic.yaml}
train:
  epochs: 420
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

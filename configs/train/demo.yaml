# CPU profile for the demo objects (2 cores, ~2.7 minutes per object): a narrow FlowNetS at 128 px
# (width 0.25: FlowNet2-S weights cannot load, so it trains from scratch with a higher lr) with
# BatchNorm (flownet2-pytorch's batchNorm=True; converges much faster from scratch), the paper's
# loss and targets (eq. 1 in 512-reference-patch px, saturated at 50), and half of the proposals
# drawn as joint small perturbations (proposals.joint_share; refinement works on small errors).
# One torch thread + one render worker (LP_NUM_THREADS=1) use the 2 cores without thread fights.
# Half of the training samples observe frames generated during training (data.online_share, the
# shards' randomisation: the worker has spare time, so they cost ~nothing) and validation and
# critic.pt use a moving average of the weights (train.weight_average): without it the last
# epochs swung by up to 0.25 in val Spearman and one demo critic ended at 0.16. For objects with
# symmetries in models_info.json the target is the symmetry-aware eq. (1) (sample.symmetric_target).
# Measured numbers: docs/training.md.
# ppc_train --config configs/train/demo.yaml --dataset tools/demo_assets --obj 1 --shards SHARDS --out OUT/obj_000001
model: {backbone: flownets, input_size: 128, width: 0.25, fc_hidden: 256, dropout: 0.3, batch_norm: true}
proposals: {rotation_share: 0.3, lateral_share: 0.3, rotation_sigma_deg: 45, lateral_sigma_diam: 0.1, depth_log_sigma: 0.05,
            joint_share: 0.5, joint_rotation_sigma_deg: 10, joint_lateral_sigma_diam: 0.04, joint_depth_log_sigma: 0.06}
sample: {zoom_scale: 1.2, reference_patch: 512, target_saturation_px: 50, model_points: 500, symmetric_target: true}
data: {real_share: 0.0, val_fraction: 0.1, val_samples: 400, workers: 1, prefetch_batches: 4, cache_frames: true, render_threads: 1,
       online_share: 0.5, online_frames_per_batch: 2}
train:
  epochs: 12
  batches_per_epoch: 60
  batch_size: 16
  lr: 1.0e-3
  lr_gamma: 0.3
  lr_step_epochs: 5
  weight_decay: 5.0e-4
  reproj_weight: 0.01
  seg_weight: 0.3
  seed: 1
  pretrained: ""
  device: cpu
  intra_op_threads: 1
  weight_average: 0.99

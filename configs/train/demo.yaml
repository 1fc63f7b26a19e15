# CPU profile for the demo objects (2 cores, a few minutes per object): a narrow FlowNetS at 128 px
# (width 0.25: FlowNet2-S weights cannot load, so it trains from scratch with a higher lr), the
# paper's proposal scheme, loss and targets (eq. 1 in 512-reference-patch px, saturated at 50).
# ppc_train --config configs/train/demo.yaml --dataset tools/demo_assets --obj 1 --shards SHARDS --out OUT/obj_000001
model: {backbone: flownets, input_size: 128, width: 0.25, fc_hidden: 256, dropout: 0.3}
proposals: {rotation_share: 0.3, lateral_share: 0.3, rotation_sigma_deg: 45, lateral_sigma_diam: 0.1, depth_log_sigma: 0.05}
sample: {zoom_scale: 1.2, reference_patch: 512, target_saturation_px: 50, model_points: 500}
data: {real_share: 0.0, val_fraction: 0.1, val_samples: 200, workers: 1, prefetch_batches: 4}
train:
  epochs: 12
  batches_per_epoch: 25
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
  intra_op_threads: 2

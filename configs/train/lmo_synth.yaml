# LM-O critic trained on synthetic shards only (paper profile, GPU); no real split.
# ppc_train --config configs/train/lmo_synth.yaml --dataset DATA/lmo --obj 1 --shards SHARDS/lmo_synth --out OUT/obj_000001
model: {backbone: flownets, input_size: 512, width: 1.0, fc_hidden: 1024, dropout: 0.3}
proposals: {rotation_share: 0.3, lateral_share: 0.3, rotation_sigma_deg: 45, lateral_sigma_diam: 0.1, depth_log_sigma: 0.05}
sample: {zoom_scale: 1.2, reference_patch: 512, target_saturation_px: 50, model_points: 1000}
data: {real_share: 0.0, val_fraction: 0.05, val_samples: 300, workers: 6, prefetch_batches: 8}
train:
  epochs: 75
  batches_per_epoch: 42
  batch_size: 12
  lr: 5.0e-5
  lr_gamma: 0.3
  lr_step_epochs: 10
  weight_decay: 5.0e-4
  reproj_weight: 0.01
  seg_weight: 0.3
  seed: 1
  pretrained: flownet2s.ppcw   # tools/convert_flownet2s.py FlowNet2-S_checkpoint.pth.tar flownet2s.ppcw
  device: auto

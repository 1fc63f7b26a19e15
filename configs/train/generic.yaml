# The generic critic (issue 13): one critic over a pool of procedural objects (ppc_datagen objects
# --count 1200 --seed 7: ids 1-1150 train, 1151-1200 validate), pretrained once by this project on
# CPUs and shipped, then used zero-shot (ppc_eval refine --critics generic) or fine-tuned per object
# (ppc_train --init generic). The model is the demo profile's (configs/train/demo.yaml: a FlowNetS of
# width 0.25 at 128 px with BatchNorm) so that a demo-length fine-tune starts from it as it is.
# Every sample observes an online frame of its own object (data.online_share 1; four frames, so four
# objects, per batch of 16), rendered with configs/datagen/generic.yaml. 250 epochs of 4,000
# samples = 1 million samples; the learning rate falls by 0.3 after 400k and 800k samples. The run
# spans several sessions: tools/pretrain_generic.sh stops it cleanly (--stop-after-minutes) and
# resumes it bit for bit (--resume). Validation: 1,200 proposals on 300 frames of the 50 held-out
# objects, the same samples every epoch and every run.
model: {backbone: flownets, input_size: 128, width: 0.25, fc_hidden: 256, dropout: 0.3, batch_norm: true}
proposals: {rotation_share: 0.3, lateral_share: 0.3, rotation_sigma_deg: 45, lateral_sigma_diam: 0.1, depth_log_sigma: 0.05,
            joint_share: 0.5, joint_rotation_sigma_deg: 10, joint_lateral_sigma_diam: 0.04, joint_depth_log_sigma: 0.06}
sample: {zoom_scale: 1.2, reference_patch: 512, target_saturation_px: 50, model_points: 500, symmetric_target: true}
data: {val_samples: 1200, workers: 1, prefetch_batches: 4, render_threads: 1,
       online_share: 1.0, online_frames_per_batch: 4, online_datagen_config: configs/datagen/generic.yaml}
train:
  epochs: 250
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

# LM-O (Occlusion LINEMOD) refinement, the paper's settings (sec. 3 Part III; ARCHITECTURE.md "Defaults").
# Step sizes and schedules are those of the authors' public code (the paper's figure is missing).
refine:
  iterations: 100
  gradient: forward_random_sign   # 7 critic evaluations per iteration; "central": 13
  fd_step_rotation: 0.01          # rad
  fd_step_lateral_px: 1.0         # px of the 512 reference patch
  fd_step_log_depth: 0.005
  rotation:                       # Adam
    step: 0.13
    beta1: 0.6
    beta2: 0.9
    epsilon: 1.0e-8
    schedule: {iterations: [0, 50], multipliers: [1.0, 0.03]}
  lateral:                        # SGD with momentum
    step: 1.0
    momentum: 0.5
    schedule: {iterations: [0], multipliers: [1.0]}
  depth:                          # Adam on log depth
    step: 0.03
    beta1: 0.4
    beta2: 0.9
    epsilon: 1.0e-8
    schedule: {iterations: [0, 50, 100], multipliers: [0.5, 0.5, 0.01]}
  result: last                    # the paper returns the last iterate; "best" also available
  zoom_scale: 1.2
  reference_patch_size: 512
  symmetric_twin: true            # eggbox / glue: refine the twin too, keep the lower estimate
  correct_negative_depth: true
  seed: 0
critic:                           # zoom, input and render sizes: the checkpoint's contract
  render_size: 0                  # 0: the checkpoint's (S/2 = 256 for the 512 px critic)
  max_batch: 64
  device: auto
renderer:
  require_gpu: true
  max_width: 1024
  max_height: 1024
oracle:
  max_points: 1000
montage_patch_size: 256

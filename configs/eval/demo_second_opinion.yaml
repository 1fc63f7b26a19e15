# configs/eval/demo.yaml with the second opinion of the shipped generic critic (eval/refine_checks.h):
# a refined pose is given the proposal back when the generic critic estimates it worse than the
# proposal by more than tolerance_px (issue 12 part 4; measured in docs/photoreal.md).
refine:
  iterations: 40
  gradient: forward_random_sign
  rotation:
    step: 0.13
    beta1: 0.6
    beta2: 0.9
    schedule: {iterations: [0, 20], multipliers: [1.0, 0.03]}
  lateral:
    step: 1.0
    momentum: 0.5
  depth:
    step: 0.03
    beta1: 0.4
    beta2: 0.9
    schedule: {iterations: [0, 20, 40], multipliers: [0.5, 0.5, 0.01]}
  result: last
critic:
  render_size: 0
  max_batch: 32
  device: cpu
renderer:
  require_gpu: false
  max_width: 512
  max_height: 512
  software_threads: 1   # llvmpipe: one rasteriser thread, the other core runs the critic
  cull_back_faces: true # closed, outward-wound meshes only (checked per mesh): same images, ~40 % less patch time
oracle:
  max_points: 500
montage_patch_size: 128
second_opinion:
  critics: generic
  tolerance_px: 1.0

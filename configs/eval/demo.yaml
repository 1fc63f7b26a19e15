# CPU profile (2-core machine, llvmpipe): the paper's optimiser, fewer iterations, larger
# finite-difference steps, a smaller rotation step and the critic averaged over turned views, for
# the noisier CPU critics (all chosen on tools/refine_tune.sh's split); the critic's input size and
# render size come from its checkpoint.
refine:
  iterations: 40
  gradient: forward_random_sign
  # finite-difference steps 3x the paper's (0.01 rad, 1 px, 0.005): the CPU critics see a 128-px
  # input, where the paper's 1 px of the 512 reference patch is a quarter pixel and a learned
  # critic's response to it is mostly its own roughness. Chosen on a tuning split of the demo
  # objects (seeds 2002/5, not the demo's); measured in docs/demo.md.
  fd_step_rotation: 0.03     # rad
  fd_step_lateral_px: 3.0    # px of the 512 reference patch
  fd_step_log_depth: 0.015
  # Adam's rotation step 0.02 rad, not the paper's 0.13: a noisy critic's gradient walks the
  # rotation by about the step each iteration, and these critics are noisy (session 15, chosen on
  # the same tuning split; docs/demo.md). It suits proposals within ~10 degrees, as the demo's are;
  # larger initial errors need the paper's step (configs/eval/lm.yaml).
  rotation:
    step: 0.02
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
  # each estimate the mean over the four quarter turns of the patch pair (session 16, chosen on
  # the tuning split: the CPU critics' noise differs between turns, the true error does not);
  # 2.1-2.5x the refinement time of one view. docs/demo.md "Test views".
  test_views: 4
# tools/demo.sh refines on the mean of two critics per object (--set ensemble.critics=...: the
# generic critic beside each fine-tune since session 19, or a second fine-tune): each on 2 views
# (as is, turned 180 degrees), the same 4 forward passes per candidate as one critic on 4; both on
# 4 made the demo 21.6 min instead of 19.1 (docs/demo.md "Test views")
ensemble:
  test_views: 2
# A refined pose is given the proposal back when its critics, on the views they did not average
# (the pair: the quarter turns 90 and 270 degrees; a single critic on 4 views: the mirror images),
# estimate it worse than the proposal (session 17; 1 of 88 / 154 / 120 reverted on the demo, tuning
# and kettle splits, the demo's one lost ADD(-S) pass among them; docs/demo.md "The view check").
view_check:
  enabled: true
renderer:
  require_gpu: false
  max_width: 512
  max_height: 512
  software_threads: 1   # llvmpipe: one rasteriser thread, the other core runs the critic
  cull_back_faces: true # closed, outward-wound meshes only (checked per mesh): same images, ~40 % less patch time
oracle:
  max_points: 500
montage_patch_size: 128

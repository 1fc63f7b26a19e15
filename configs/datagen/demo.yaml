# ppc_datagen, CPU demo profile (tools/demo_assets objects, procedural backgrounds, 2 cores):
# the LM-O randomisation (50 % occluded, 2 occluders, >= 200 px visible, 50 % transparent) at the
# LINEMOD camera, with HSV noise since the demo trains on synthetic data only. Few frames per object;
# the occluded BOP test split is made with --format bop --frames N (output.targets_per_frame 1).
camera: {width: 640, height: 480, fx: 572.4114, fy: 573.57043, cx: 325.2611, cy: 242.04899}
placement:
  rotation: uniform
  depth_min_mm: 400
  depth_max_mm: 750
  max_outside_fraction: 0.0
occlusion:
  share: 0.5
  count: 2
  min_visible_px: 200
  transparent_share: 0.5
hsv_noise:
  enabled: true
output:
  frames: 300
  frames_per_shard: 100
  rgb_format: .jpg
  jpeg_quality: 92

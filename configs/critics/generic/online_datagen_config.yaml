camera:
  width: 640
  height: 480
  fx: 572.41139999999996
  fy: 573.57042999999999
  cx: 325.2611
  cy: 242.04899
placement:
  rotation: uniform
  rotation_split: train
  depth_min_mm: 600
  depth_max_mm: 1200
  depth_min_diam: 2.5
  depth_max_diam: 8
  max_outside_fraction: 0
  max_tries: 50
shading:
  ambient_min: 0.20000000000000001
  ambient_max: 1
  specular_min: 0
  specular_max: 1
  whiteness_min: 0
  whiteness_max: 0.5
  shininess_min: 1
  shininess_max: 64
  light_offset_mm: 1000
  extra_lights_max: 2
  extra_light_min: 0.20000000000000001
  extra_light_max: 0.80000000000000004
  soft_light_mm: 300
  light_colour_sigma: 0.10000000000000001
  ambient_background_max: 0.5
occlusion:
  share: 0.5
  count: 2
  min_visible_px: 200
  transparent_share: 0.5
  depth_factor_min: 0.59999999999999998
  depth_factor_max: 0.90000000000000002
  offset_factor: 1
  max_tries: 30
blur:
  border_sigma_px: 1
  object_sigma_min: 0.20000000000000001
  object_sigma_max: 0.5
  object_reference_px: 100
hsv_noise:
  enabled: true
  hue_sigma_deg: 4
  saturation_sigma: 0.10000000000000001
  value_sigma: 0.10000000000000001
  pixel_sigma: 3
sensor:
  blur_share: 0.29999999999999999
  blur_sigma_min_px: 0.5
  blur_sigma_max_px: 1.5
  motion_share: 0.5
  motion_min_px: 3
  motion_max_px: 9
  white_balance_sigma: 0.080000000000000002
  read_noise_max: 4
  shot_noise_max: 1
  gamma_min: 0.80000000000000004
  gamma_max: 1.25
  contrast_max: 0.29999999999999999
  jpeg_share: 0.29999999999999999
  jpeg_quality_min: 40
  jpeg_quality_max: 90
output:
  frames: 1000
  frames_per_shard: 250
  rgb_format: .jpg
  jpeg_quality: 95
  targets_per_frame: 1
  depth_scale: 0.10000000000000001
  background_image_set: ""
renderer:
  require_gpu: false
  max_width: 1024
  max_height: 1024
  atlas_max_pixels: 1048576
  software_threads: 0
  cull_back_faces: false
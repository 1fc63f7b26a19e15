# ppc_datagen, the demo profile with the wider randomisation of issue 12 part 3: configs/datagen/demo.yaml
# (objects, camera, placement, occlusion, HSV noise, frames) plus the shading and sensor ranges of
# configs/datagen/generic.yaml (ambient 0.2-1, up to two further lights, a soft primary, tinted lights,
# an ambient from the background; blur, white balance, shot and read noise, gamma, contrast, JPEG).
# tools/domain_gap_critics.sh trains demo critics on shards of both profiles to measure what the
# wider randomisation buys on the photorealistic split (docs/photoreal.md).
camera: {width: 640, height: 480, fx: 572.4114, fy: 573.57043, cx: 325.2611, cy: 242.04899}
placement:
  rotation: uniform
  depth_min_mm: 400
  depth_max_mm: 750
  max_outside_fraction: 0.0
shading:
  ambient_min: 0.2
  ambient_max: 1.0
  shininess_max: 64
  extra_lights_max: 2
  extra_light_min: 0.2
  extra_light_max: 0.8
  soft_light_mm: 300
  light_colour_sigma: 0.1
  ambient_background_max: 0.5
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
sensor:
  blur_share: 0.3
  blur_sigma_min_px: 0.5
  blur_sigma_max_px: 1.5
  motion_share: 0.5
  motion_min_px: 3
  motion_max_px: 9
  white_balance_sigma: 0.08
  read_noise_max: 4
  shot_noise_max: 1
  gamma_min: 0.8
  gamma_max: 1.25
  contrast_max: 0.3
  jpeg_share: 0.3
  jpeg_quality_min: 40
  jpeg_quality_max: 90

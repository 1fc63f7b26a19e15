# ppc_datagen randomisation of phase 4 of the generic critic's pretraining (issue 13, session 22;
# configs/train/generic_photo.yaml): configs/datagen/generic.yaml with the colour and tone ranges
# widened towards what the photorealistic splits show and the epoch-350 critic is fooled by
# (docs/photoreal.md: seed 13's rooms tint the objects green or magenta from the floor and lift the
# blacks; test-time affine colour matching gains the zero-shot critic 4-9 points there). Changed
# from generic.yaml: lights' colours sigma 0.1 -> 0.25 and up to 3 further lights (2), so the tint
# varies over the object as a coloured bounce does; the ambient takes the background's colour by
# up to 0.8 (0.5); a softer primary light (300 -> 500 mm); white balance sigma 0.08 -> 0.12; tone
# gamma 0.8-1.25 -> 0.7-1.4 and contrast +-0.3 -> +-0.4; blur in 40 % of frames (30 %). Every other
# range is generic.yaml's.
camera: {width: 640, height: 480, fx: 572.4114, fy: 573.57043, cx: 325.2611, cy: 242.04899}
placement:
  rotation: uniform
  depth_min_diam: 2.5
  depth_max_diam: 8.0
  max_outside_fraction: 0.0
shading:
  ambient_min: 0.2
  ambient_max: 1.0
  shininess_max: 64
  extra_lights_max: 3
  extra_light_min: 0.2
  extra_light_max: 0.8
  soft_light_mm: 500
  light_colour_sigma: 0.25
  ambient_background_max: 0.8
occlusion:
  share: 0.5
  count: 2
  min_visible_px: 200
  transparent_share: 0.5
hsv_noise:
  enabled: true
sensor:
  blur_share: 0.4
  blur_sigma_min_px: 0.5
  blur_sigma_max_px: 1.5
  motion_share: 0.5
  motion_min_px: 3
  motion_max_px: 9
  white_balance_sigma: 0.12
  read_noise_max: 4
  shot_noise_max: 1
  gamma_min: 0.7
  gamma_max: 1.4
  contrast_max: 0.4
  jpeg_share: 0.3
  jpeg_quality_min: 40
  jpeg_quality_max: 90

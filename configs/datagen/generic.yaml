# ppc_datagen randomisation of the generic critic's pretraining (issue 13): online frames of a pool
# of procedural objects (ppc_datagen objects) at the LINEMOD camera. Objects of 40-400 mm are placed
# at 2.5-8 diameters (placement.depth_*_diam), so every one covers about 70-230 px; half the frames
# occluded by two other pool objects (50 % of those transparent), HSV noise, procedural backgrounds
# unless ppc_train's data.online_backgrounds names a photo folder. Used by configs/train/generic.yaml
# through data.online_datagen_config; tools/pretrain_generic.sh runs it.
# The wider randomisation of issue 12 part 3 (docs/configuration.md gives every range): deeper
# shading (ambient 0.2-1), up to two further lights and a soft (area-like) primary light, tinted
# lights and an ambient that takes the background's colour, and a camera: defocus or motion blur,
# white balance, shot and read noise, gamma and contrast, JPEG artefacts.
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

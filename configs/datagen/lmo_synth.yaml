# ppc_datagen, LM-O trained on synthetic data only (paper sec. 4.1, "LM-O synthetic"): as lmo.yaml
# with HSV noise on the observed images (paper appendix) and all 37800 samples synthetic.
camera: {width: 640, height: 480, fx: 572.4114, fy: 573.57043, cx: 325.2611, cy: 242.04899}
placement:
  rotation: uniform
  depth_min_mm: 600
  depth_max_mm: 1200
  max_outside_fraction: 0.0
shading:
  ambient_min: 0.5
  ambient_max: 1.0
  specular_min: 0.0
  specular_max: 1.0
  whiteness_min: 0.0
  whiteness_max: 0.5
  shininess_min: 1.0
  shininess_max: 32.0
  light_offset_mm: 1000
occlusion:
  share: 0.5
  count: 2
  min_visible_px: 200
  transparent_share: 0.5
blur:
  border_sigma_px: 1.0
  object_sigma_min: 0.2
  object_sigma_max: 0.5
hsv_noise:
  enabled: true
output:
  frames: 40000
  frames_per_shard: 1000
  rgb_format: .jpg
  jpeg_quality: 95
  background_image_set: trainval

# ppc_datagen, LINEMOD-Occluded (LM-O) paper setting (sec. 4.1 and appendix): 50 % of the synthetic
# frames with 2 occluders (other LM objects: pass the LM dataset root so all 15 models are
# candidates), >= 200 visible target pixels, occluders replaced by background in 50 % of those,
# VOC backgrounds, no HSV noise (33 % real LM frames are mixed in). 67 % of 37800 samples synthetic.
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
  enabled: false
output:
  frames: 30000
  frames_per_shard: 1000
  rgb_format: .jpg
  jpeg_quality: 95
  background_image_set: trainval

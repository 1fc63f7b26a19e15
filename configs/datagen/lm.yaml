# ppc_datagen, LINEMOD (LM) paper setting: synthetic observations without occluders (paper sec. 4.1:
# "50 % real, 50 % synthetic, but without any occluders"), VOC backgrounds (--backgrounds VOCdevkit),
# no HSV noise (real images are mixed in). 75 epochs x 42 batches x 12 = 37800 samples, half synthetic.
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
  share: 0.0
blur:
  border_sigma_px: 1.0
  object_sigma_min: 0.2
  object_sigma_max: 0.5
hsv_noise:
  enabled: false
output:
  frames: 20000
  frames_per_shard: 1000
  rgb_format: .jpg
  jpeg_quality: 95
  background_image_set: trainval

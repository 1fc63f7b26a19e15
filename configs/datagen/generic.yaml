# ppc_datagen randomisation of the generic critic's pretraining (issue 13): online frames of a pool
# of procedural objects (ppc_datagen objects) at the LINEMOD camera. Objects of 40-400 mm are placed
# at 2.5-8 diameters (placement.depth_*_diam), so every one covers about 70-230 px; half the frames
# occluded by two other pool objects (50 % of those transparent), HSV noise, procedural backgrounds
# unless ppc_train's data.online_backgrounds names a photo folder. Used by configs/train/generic.yaml
# through data.online_datagen_config; tools/pretrain_generic.sh runs it.
camera: {width: 640, height: 480, fx: 572.4114, fy: 573.57043, cx: 325.2611, cy: 242.04899}
placement:
  rotation: uniform
  depth_min_diam: 2.5
  depth_max_diam: 8.0
  max_outside_fraction: 0.0
occlusion:
  share: 0.5
  count: 2
  min_visible_px: 200
  transparent_share: 0.5
hsv_noise:
  enabled: true

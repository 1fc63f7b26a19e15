# ppc_model: the critic network (FlowNet2-S / ResNet-18 siamese encoders, FC + segmentation heads),
# pretrained-weight import (PPCW files from tools/convert_flownet2s.py) and checkpoints.
ppc_add_library(ppc_model
  SRCS backbones.cc critic.cc weights.cc checkpoint.cc
  PUBLIC_LINK_LIBS ppc_util ppc::torch)

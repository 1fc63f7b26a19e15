# ppc_model: the critic network (FlowNet2-S / ResNet-18 siamese encoders, FC + segmentation heads),
# pretrained-weight import (PPCW files from tools/convert_flownet2s.py), checkpoints with the
# critic's contract, where critics are found (critic_files: run folders, the shipped critics), the device choice and the image-to-tensor conversion.
ppc_add_library(ppc_model
  SRCS backbones.cc critic.cc weights.cc checkpoint.cc critic_files.cc device.cc tensors.cc
  PUBLIC_LINK_LIBS ppc_geometry ppc_util ppc::torch ppc::opencv
  PRIVATE_LINK_LIBS fmt::fmt)
target_compile_definitions(ppc_model PRIVATE PPC_SHIPPED_CRITICS_DIR="${PROJECT_SOURCE_DIR}/configs/critics")

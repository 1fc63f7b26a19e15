// The critic's two encoders (paper appendix A.1 and B.1):
//  - FlowNetSEncoder: FlowNet2-S's FlowNetSimple (Ilg et al. 2017) encoder conv1..conv6_1 and its
//    decoder up to level 4. Parameter names and shapes equal FlowNet2-S's state_dict (e.g.
//    `conv1.0.weight` [64, 6, 7, 7]) at width 1, so its pretrained weights load by name.
//  - ResNet18Siamese: the alternative of the backbone ablation (Zakharov et al. 2019 style): one
//    ResNet-18 trunk with shared weights applied to each 3-channel patch, features concatenated.
// Both take the normalised 6-channel pair N x 6 x S x S (S a multiple of 64) and return the map the
// FC head flattens (S/64 x S/64) and the map the segmentation head reads (S/16 x S/16).
#pragma once

#include <torch/torch.h>

namespace ppc {

// What an encoder hands to the critic's heads.
struct EncoderFeatures {
  torch::Tensor head;  // N x C x S/64 x S/64, flattened into the FC layers
  torch::Tensor seg;   // N x C' x S/16 x S/16, input of the 1-channel 3x3 segmentation conv
};

// Channel count `channels` scaled by the width multiplier (at least 1).
int ScaledChannels(int channels, double width);

// conv_transpose2d(x, weight, bias, stride 2, padding 1) for a 4x4 kernel, computed as a 3x3 conv to
// 4x the output channels followed by pixel_shuffle(2) (sub-pixel form; same result up to float
// rounding). libtorch's CPU transposed convolution (slow_conv_transpose2d) is ~9x slower than this.
// @param x      N x C_in x H x W
// @param weight C_in x C_out x 4 x 4 (ConvTranspose2d layout)
// @param bias   C_out, or an undefined tensor
// @return       N x C_out x 2H x 2W
torch::Tensor ConvTranspose4x4Stride2(const torch::Tensor& x, const torch::Tensor& weight, const torch::Tensor& bias);

// FlowNetSimple as in FlowNet2-S (batchNorm=False): convolutions with bias and LeakyReLU(0.1),
// deconvolutions 4x4/2 with bias, flow predictions 3x3 with bias, flow upsamplings 4x4/2 without.
// With batch_norm (flownet2-pytorch's batchNorm=True): each encoder conv is conv without bias,
// BatchNorm2d, LeakyReLU (names conv1.0.weight, conv1.1.{weight,bias,running_mean,running_var}).
class FlowNetSEncoderImpl : public torch::nn::Module {
 public:
  // @param width channel multiplier (1.0 = FlowNet2-S shapes; pretrained weights need 1.0 and no BN)
  // @param head_level which encoder output `head` is: 6 = conv6_1 at S/64 (the paper), 5 = conv5_1
  //        at S/32, 4 = conv4_1 at S/16
  explicit FlowNetSEncoderImpl(double width, bool batch_norm = false, int head_level = 6);
  // With with_seg false, only `head` is computed (the decoder to level 4 and the encoder levels
  // above head_level are skipped; seg undefined).
  EncoderFeatures forward(const torch::Tensor& x, bool with_seg = true);
  int head_channels() const { return head_channels_; }
  int seg_channels() const { return seg_channels_; }

 private:
  torch::nn::Sequential conv1_{nullptr}, conv2_{nullptr}, conv3_{nullptr}, conv3_1_{nullptr}, conv4_{nullptr},
      conv4_1_{nullptr}, conv5_{nullptr}, conv5_1_{nullptr}, conv6_{nullptr}, conv6_1_{nullptr}, deconv5_{nullptr},
      deconv4_{nullptr};
  torch::nn::Conv2d predict_flow6_{nullptr}, predict_flow5_{nullptr};
  torch::nn::ConvTranspose2d upsampled_flow6_to_5_{nullptr}, upsampled_flow5_to_4_{nullptr};
  int head_channels_ = 0, seg_channels_ = 0, head_level_ = 6;
};
TORCH_MODULE(FlowNetSEncoder);

// ResNet-18 (He et al. 2016) trunk with batch norm, shared over the observed and rendered patch.
// head = both layer4 maps (S/32) concatenated and average-pooled to S/64 (so the FC head has the
// FlowNetS size); seg = both layer3 maps (S/16) concatenated.
class ResNet18SiameseImpl : public torch::nn::Module {
 public:
  explicit ResNet18SiameseImpl(double width);
  EncoderFeatures forward(const torch::Tensor& x);
  int head_channels() const { return head_channels_; }
  int seg_channels() const { return seg_channels_; }

 private:
  torch::Tensor Trunk(const torch::Tensor& x3, torch::Tensor* layer3_out);
  torch::nn::Sequential stem_{nullptr}, layer1_{nullptr}, layer2_{nullptr}, layer3_{nullptr}, layer4_{nullptr};
  int head_channels_ = 0, seg_channels_ = 0;
};
TORCH_MODULE(ResNet18Siamese);

}  // namespace ppc

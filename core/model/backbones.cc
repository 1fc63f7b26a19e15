#include "core/model/backbones.h"

#include <algorithm>
#include <cmath>

#include "core/util/check.h"

namespace ppc {
namespace {

namespace nn = torch::nn;

// FlowNet2-S `conv()`: Conv2d(k, stride, pad (k-1)/2, bias) + LeakyReLU(0.1); with batch_norm,
// Conv2d without bias + BatchNorm2d + LeakyReLU(0.1).
nn::Sequential Conv(bool batch_norm, int in, int out, int k = 3, int stride = 1) {
  if (batch_norm)
    return nn::Sequential(nn::Conv2d(nn::Conv2dOptions(in, out, k).stride(stride).padding((k - 1) / 2).bias(false)),
                          nn::BatchNorm2d(out), nn::LeakyReLU(nn::LeakyReLUOptions().negative_slope(0.1)));
  return nn::Sequential(nn::Conv2d(nn::Conv2dOptions(in, out, k).stride(stride).padding((k - 1) / 2).bias(true)),
                        nn::LeakyReLU(nn::LeakyReLUOptions().negative_slope(0.1)));
}

// FlowNet2-S `deconv()`: ConvTranspose2d(4, 2, 1, bias) + LeakyReLU(0.1).
nn::Sequential Deconv(int in, int out) {
  return nn::Sequential(nn::ConvTranspose2d(nn::ConvTranspose2dOptions(in, out, 4).stride(2).padding(1).bias(true)),
                        nn::LeakyReLU(nn::LeakyReLUOptions().negative_slope(0.1)));
}

nn::Conv2d PredictFlow(int in) { return nn::Conv2d(nn::Conv2dOptions(in, 2, 3).stride(1).padding(1).bias(true)); }

nn::ConvTranspose2d UpsampleFlow() {
  return nn::ConvTranspose2d(nn::ConvTranspose2dOptions(2, 2, 4).stride(2).padding(1).bias(false));
}

// ResNet BasicBlock: 3x3 conv-bn-relu-3x3 conv-bn, plus identity or 1x1/stride projection.
class BasicBlockImpl : public nn::Module {
 public:
  BasicBlockImpl(int in, int out, int stride) {
    conv1_ = register_module("conv1", nn::Conv2d(nn::Conv2dOptions(in, out, 3).stride(stride).padding(1).bias(false)));
    bn1_ = register_module("bn1", nn::BatchNorm2d(out));
    conv2_ = register_module("conv2", nn::Conv2d(nn::Conv2dOptions(out, out, 3).padding(1).bias(false)));
    bn2_ = register_module("bn2", nn::BatchNorm2d(out));
    if (stride != 1 || in != out) {
      downsample_ = register_module(
          "downsample",
          nn::Sequential(nn::Conv2d(nn::Conv2dOptions(in, out, 1).stride(stride).bias(false)), nn::BatchNorm2d(out)));
    }
  }
  torch::Tensor forward(const torch::Tensor& x) {
    torch::Tensor y = torch::relu(bn1_(conv1_(x)));
    y = bn2_(conv2_(y));
    return torch::relu(y + (downsample_ ? downsample_->forward(x) : x));
  }

 private:
  nn::Conv2d conv1_{nullptr}, conv2_{nullptr};
  nn::BatchNorm2d bn1_{nullptr}, bn2_{nullptr};
  nn::Sequential downsample_{nullptr};
};
TORCH_MODULE(BasicBlock);

nn::Sequential ResLayer(int in, int out, int stride) {
  return nn::Sequential(BasicBlock(in, out, stride), BasicBlock(out, out, 1));
}

}  // namespace

int ScaledChannels(int channels, double width) { return std::max(1, static_cast<int>(std::lround(channels * width))); }

torch::Tensor ConvTranspose4x4Stride2(const torch::Tensor& x, const torch::Tensor& weight, const torch::Tensor& bias) {
  TORCH_CHECK(weight.dim() == 4 && weight.size(2) == 4 && weight.size(3) == 4, "deconv weight ", weight.sizes());
  // Output row 2i + a takes input row i + d through kernel row a + 1 - 2d (d in -1..1); 4 = zero.
  static const int64_t kTap[6] = {3, 1, 4, 4, 2, 0};
  const torch::Tensor tap = torch::from_blob(const_cast<int64_t*>(kTap), {6}, torch::kInt64).to(weight.device());
  const int64_t in = weight.size(0), out = weight.size(1);
  const torch::Tensor padded = torch::constant_pad_nd(weight.permute({1, 0, 2, 3}), {0, 1, 0, 1});
  const torch::Tensor k = padded.index_select(2, tap)
                              .index_select(3, tap)
                              .view({out, in, 2, 3, 2, 3})
                              .permute({0, 2, 4, 1, 3, 5})
                              .reshape({out * 4, in, 3, 3});
  const torch::Tensor b = bias.defined() ? bias.repeat_interleave(4) : bias;
  return torch::pixel_shuffle(torch::conv2d(x, k, b, 1, 1), 2);
}

FlowNetSEncoderImpl::FlowNetSEncoderImpl(double width, bool batch_norm, int head_level) {
  const auto c = [width](int ch) { return ScaledChannels(ch, width); };
  const bool bn = batch_norm;
  conv1_ = register_module("conv1", Conv(bn, 6, c(64), 7, 2));
  conv2_ = register_module("conv2", Conv(bn, c(64), c(128), 5, 2));
  conv3_ = register_module("conv3", Conv(bn, c(128), c(256), 5, 2));
  conv3_1_ = register_module("conv3_1", Conv(bn, c(256), c(256)));
  conv4_ = register_module("conv4", Conv(bn, c(256), c(512), 3, 2));
  conv4_1_ = register_module("conv4_1", Conv(bn, c(512), c(512)));
  conv5_ = register_module("conv5", Conv(bn, c(512), c(512), 3, 2));
  conv5_1_ = register_module("conv5_1", Conv(bn, c(512), c(512)));
  conv6_ = register_module("conv6", Conv(bn, c(512), c(1024), 3, 2));
  conv6_1_ = register_module("conv6_1", Conv(bn, c(1024), c(1024)));
  const int concat5 = c(512) + c(512) + 2;  // conv5_1, deconv5, flow6 upsampled (1026 at width 1)
  deconv5_ = register_module("deconv5", Deconv(c(1024), c(512)));
  deconv4_ = register_module("deconv4", Deconv(concat5, c(256)));
  predict_flow6_ = register_module("predict_flow6", PredictFlow(c(1024)));
  predict_flow5_ = register_module("predict_flow5", PredictFlow(concat5));
  upsampled_flow6_to_5_ = register_module("upsampled_flow6_to_5", UpsampleFlow());
  upsampled_flow5_to_4_ = register_module("upsampled_flow5_to_4", UpsampleFlow());
  PPC_CHECK_MSG(head_level >= 4 && head_level <= 6, "FlowNetS head level must be 4, 5 or 6, got " << head_level);
  head_level_ = head_level;
  head_channels_ = head_level == 6 ? c(1024) : c(512);
  seg_channels_ = c(512) + c(256) + 2;  // concat4: conv4_1, deconv4, flow5 upsampled (770)
}

EncoderFeatures FlowNetSEncoderImpl::forward(const torch::Tensor& x, bool with_seg) {
  const torch::Tensor out_conv2 = conv2_->forward(conv1_->forward(x));
  const torch::Tensor out_conv3 = conv3_1_->forward(conv3_->forward(out_conv2));
  const torch::Tensor out_conv4 = conv4_1_->forward(conv4_->forward(out_conv3));
  if (!with_seg && head_level_ == 4) return {out_conv4, torch::Tensor()};
  const torch::Tensor out_conv5 = conv5_1_->forward(conv5_->forward(out_conv4));
  if (!with_seg && head_level_ == 5) return {out_conv5, torch::Tensor()};
  const torch::Tensor out_conv6 = conv6_1_->forward(conv6_->forward(out_conv5));
  const torch::Tensor head = head_level_ == 4 ? out_conv4 : head_level_ == 5 ? out_conv5 : out_conv6;
  if (!with_seg) return {head, torch::Tensor()};
  // The transposed convolutions run in their sub-pixel form (same weights, same function).
  const auto deconv = [](nn::Sequential& layer, const torch::Tensor& in) {
    const auto ct = layer->ptr<nn::ConvTranspose2dImpl>(0);
    return torch::leaky_relu(ConvTranspose4x4Stride2(in, ct->weight, ct->bias), 0.1);
  };
  const auto upsample = [](nn::ConvTranspose2d& layer, const torch::Tensor& in) {
    return ConvTranspose4x4Stride2(in, layer->weight, torch::Tensor());
  };
  const torch::Tensor flow6_up = upsample(upsampled_flow6_to_5_, predict_flow6_(out_conv6));
  const torch::Tensor concat5 = torch::cat({out_conv5, deconv(deconv5_, out_conv6), flow6_up}, 1);
  const torch::Tensor flow5_up = upsample(upsampled_flow5_to_4_, predict_flow5_(concat5));
  const torch::Tensor concat4 = torch::cat({out_conv4, deconv(deconv4_, concat5), flow5_up}, 1);
  return {head, concat4};
}

ResNet18SiameseImpl::ResNet18SiameseImpl(double width) {
  const auto c = [width](int ch) { return ScaledChannels(ch, width); };
  stem_ = register_module(
      "stem",
      nn::Sequential(nn::Conv2d(nn::Conv2dOptions(3, c(64), 7).stride(2).padding(3).bias(false)),
                     nn::BatchNorm2d(c(64)), nn::ReLU(), nn::MaxPool2d(nn::MaxPool2dOptions(3).stride(2).padding(1))));
  layer1_ = register_module("layer1", ResLayer(c(64), c(64), 1));
  layer2_ = register_module("layer2", ResLayer(c(64), c(128), 2));
  layer3_ = register_module("layer3", ResLayer(c(128), c(256), 2));
  layer4_ = register_module("layer4", ResLayer(c(256), c(512), 2));
  head_channels_ = 2 * c(512);
  seg_channels_ = 2 * c(256);
}

torch::Tensor ResNet18SiameseImpl::Trunk(const torch::Tensor& x3, torch::Tensor* layer3_out) {
  *layer3_out = layer3_->forward(layer2_->forward(layer1_->forward(stem_->forward(x3))));
  return layer4_->forward(*layer3_out);
}

EncoderFeatures ResNet18SiameseImpl::forward(const torch::Tensor& x) {
  // Shared weights: both patches go through the trunk as one batch of 2N.
  const int64_t n = x.size(0);
  const torch::Tensor both = torch::cat({x.slice(1, 0, 3), x.slice(1, 3, 6)}, 0);
  torch::Tensor l3;
  const torch::Tensor l4 = Trunk(both, &l3);
  const torch::Tensor head = torch::cat({l4.slice(0, 0, n), l4.slice(0, n, 2 * n)}, 1);
  const torch::Tensor seg = torch::cat({l3.slice(0, 0, n), l3.slice(0, n, 2 * n)}, 1);
  return {torch::avg_pool2d(head, 2), seg};
}

}  // namespace ppc

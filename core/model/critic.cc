#include "core/model/critic.h"

#include <cmath>

namespace ppc {

torch::Tensor NormalizeCriticInput(const torch::Tensor& obs, const torch::Tensor& rend) {
  TORCH_CHECK(obs.dim() == 4 && obs.size(1) == 3, "critic: obs must be N x 3 x S x S, got ", obs.sizes());
  TORCH_CHECK(obs.sizes() == rend.sizes(), "critic: obs ", obs.sizes(), " and rend ", rend.sizes(), " differ in shape");
  const torch::Tensor mean = (obs.mean({2, 3}, true) + rend.mean({2, 3}, true)) * 0.5;
  return torch::cat({obs - mean, rend - mean}, 1);
}

CriticImpl::CriticImpl(const CriticOptions& options) : options_(options) {
  options_.Check();
  int head_channels = 0, seg_channels = 0;
  if (options_.backbone == Backbone::kFlowNetS) {
    flownets_ = register_module("encoder", FlowNetSEncoder(options_.width, options_.batch_norm, options_.head_level));
    head_channels = flownets_->head_channels();
    seg_channels = flownets_->seg_channels();
  } else {
    resnet_ = register_module("encoder", ResNet18Siamese(options_.width));
    head_channels = resnet_->head_channels();
    seg_channels = resnet_->seg_channels();
  }
  const int head_side = options_.input_size >> (flownets_ ? options_.head_level : 6);
  const int64_t flat = static_cast<int64_t>(head_channels) * head_side * head_side;
  namespace nn = torch::nn;
  seg_head_ = register_module("seg_head", nn::Conv2d(nn::Conv2dOptions(seg_channels, 1, 3).padding(1)));
  if (options_.mismatch_head)
    mismatch_head_ = register_module("mismatch_head", nn::Conv2d(nn::Conv2dOptions(seg_channels, 1, 3).padding(1)));
  fc1_ = register_module("fc1", nn::Linear(flat, options_.fc_hidden));
  fc2_ = register_module("fc2", nn::Linear(options_.fc_hidden, options_.fc_hidden));
  fc3_ = register_module("fc3", nn::Linear(options_.fc_hidden, 1));
  dropout_ = register_module("dropout", nn::Dropout(options_.dropout));
  torch::NoGradGuard no_grad;
  fc3_->bias.fill_(std::log(std::expm1(10.0)));  // softplus(b) = 10 px at the start
}

EncoderFeatures CriticImpl::Encode(const torch::Tensor& obs, const torch::Tensor& rend, bool with_seg) {
  TORCH_CHECK(obs.size(2) == options_.input_size && obs.size(3) == options_.input_size, "critic: patches must be ",
              options_.input_size, " px square, got ", obs.sizes());
  const torch::Tensor x = NormalizeCriticInput(obs, rend);
  return flownets_ ? flownets_->forward(x, with_seg) : resnet_->forward(x);
}

torch::Tensor CriticImpl::Head(const torch::Tensor& features) {
  torch::Tensor h = features.flatten(1);
  h = dropout_(torch::relu(fc1_(h)));
  h = dropout_(torch::relu(fc2_(h)));
  return torch::softplus(fc3_(h)).squeeze(1);
}

CriticOutput CriticImpl::forward(const torch::Tensor& obs, const torch::Tensor& rend) {
  const EncoderFeatures f = Encode(obs, rend, true);
  CriticOutput out;
  out.error_px = Head(f.head);
  out.seg_logits = seg_head_(f.seg);
  if (mismatch_head_) out.mismatch_logits = mismatch_head_(f.seg);
  return out;
}

torch::Tensor CriticImpl::EstimateError(const torch::Tensor& obs, const torch::Tensor& rend) {
  return Head(Encode(obs, rend, false).head);
}

torch::OrderedDict<std::string, torch::Tensor> CriticImpl::FlowNetParameters() const {
  if (!flownets_) return torch::OrderedDict<std::string, torch::Tensor>();
  return flownets_->named_parameters(true);
}

}  // namespace ppc

// The pose proposal critic f(Z_theta I_obs, P_rend(theta)) of the paper (sec. 3 Part II, appendix
// A.1): an encoder (FlowNet2-S's FlowNetSimple, or a ResNet-18 siamese trunk for the ablation), its
// output flattened into three fully connected layers (hidden, hidden, 1; ReLU; dropout) that
// regress the eq. (1) reprojection error in 512-reference-patch pixels, and an auxiliary 1-channel
// 3x3 segmentation conv beside FlowNet's predict_flow4 (on the level-4 concatenation).
//
// Input normalisation (inside the model): obs and rend are RGB in [0, 1]. As FlowNet2-S's
// forward() does (it divides 0..255 input by rgb_max = 255 and subtracts the mean of each colour
// channel over both images of the pair, per sample), the per-sample, per-channel mean over the two
// patches is subtracted. Keeping FlowNet2-S's own normalisation lets its pretrained weights see
// the statistics they were trained on, and removing the pair mean makes the critic insensitive to
// a global brightness offset between the observed image and the Lambertian render.
//
// Output: error_px = softplus(last FC). Softplus keeps the estimate >= 0 like the target (an
// average distance) and, unlike a ReLU, never stops the gradient, so a batch pushed below zero early
// in training recovers. The last bias starts at softplus^-1(10 px), a typical error.
#pragma once

#include <torch/torch.h>

#include <string>

#include "core/model/backbones.h"
#include "core/model/critic_options.h"

namespace ppc {

// The critic's outputs for a batch of N (observed, rendered) pairs.
struct CriticOutput {
  torch::Tensor error_px;    // N, estimated eq. (1) error in 512-reference-patch pixels, >= 0
  torch::Tensor seg_logits;  // N x 1 x S/16 x S/16, foreground logits of the observed patch
  // With model.mismatch_head (not in the paper): N x 1 x S/16 x S/16 logits of the share of each
  // cell where the proposal's and the true silhouette disagree; undefined otherwise.
  torch::Tensor mismatch_logits;
};

class CriticImpl : public torch::nn::Module {
 public:
  // Calls options.Check().
  explicit CriticImpl(const CriticOptions& options);

  // @param obs  N x 3 x S x S float RGB in [0, 1], the observed patch Z_theta I_obs
  // @param rend N x 3 x S x S float RGB in [0, 1], the rendered patch P_rend(theta)
  CriticOutput forward(const torch::Tensor& obs, const torch::Tensor& rend);
  // forward(obs, rend).error_px without the segmentation branch (FlowNetS: the decoder to level 4
  // is skipped), for inference: the same values, about half the CPU time at the CPU profile.
  torch::Tensor EstimateError(const torch::Tensor& obs, const torch::Tensor& rend);

  const CriticOptions& options() const { return options_; }
  // The encoder's parameters under FlowNet2-S names ("conv1.0.weight", ...); empty for resnet18.
  torch::OrderedDict<std::string, torch::Tensor> FlowNetParameters() const;
  // The seg-head resolution S/16.
  int seg_size() const { return options_.input_size / 16; }

 private:
  EncoderFeatures Encode(const torch::Tensor& obs, const torch::Tensor& rend, bool with_seg);
  torch::Tensor Head(const torch::Tensor& features);
  CriticOptions options_;
  FlowNetSEncoder flownets_{nullptr};
  ResNet18Siamese resnet_{nullptr};
  torch::nn::Conv2d seg_head_{nullptr}, mismatch_head_{nullptr};
  torch::nn::Linear fc1_{nullptr}, fc2_{nullptr}, fc3_{nullptr};
  torch::nn::Dropout dropout_{nullptr};
};
TORCH_MODULE(Critic);

// The 6-channel normalised input (see the file comment): cat(obs, rend) minus the per-sample,
// per-channel mean over both patches. Exposed for tests and for the Python cross-check.
torch::Tensor NormalizeCriticInput(const torch::Tensor& obs, const torch::Tensor& rend);

}  // namespace ppc

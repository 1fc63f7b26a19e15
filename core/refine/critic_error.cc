#include "core/refine/critic_error.h"

#include <torch/torch.h>

#include <algorithm>
#include <filesystem>
#include <future>

#include "core/model/checkpoint.h"
#include "core/model/device.h"
#include "core/model/tensors.h"
#include "core/util/check.h"
#include "core/util/errors.h"
#include "core/util/logging.h"
#include "core/util/progress.h"

namespace ppc {
namespace fs = std::filesystem;

namespace {

// A checkpoint's patch geometry as this backend feeds it: critic.render_size (> 0) replaces the
// render size it was trained with.
PatchGeometry RenderedAt(PatchGeometry patch, int render_size) {
  if (render_size > 0) patch.render_size = render_size;
  return patch;
}

}  // namespace

struct CriticBackend::Impl {
  Critic critic{nullptr};
  std::vector<Critic> members;  // AddEnsembleMember's, same patch geometry
  torch::Device device{torch::kCPU};
};

CriticBackend::CriticBackend(const std::string& checkpoint,
                             Renderer* renderer,
                             const Mesh& mesh,
                             double diameter_mm,
                             const CriticErrorOptions& options)
    : impl_(std::make_unique<Impl>()), renderer_(renderer), diameter_mm_(diameter_mm) {
  options.Check();
  PPC_CHECK(renderer != nullptr);
  PPC_CHECK_GT(diameter_mm, 0.0);
  CriticContract contract;
  impl_->critic = LoadCriticForInference(checkpoint, &contract);
  impl_->device = PickDevice(options.device, "critic.device");
  impl_->critic->to(impl_->device);
  impl_->critic->eval();
  mesh_id_ = renderer->AddMesh(mesh);
  patch_ = RenderedAt(contract.patch, options.render_size);
  if (patch_.render_size != contract.patch.render_size) {
    PPC_LOG_WARN("critic {}: critic.render_size {} replaces the render size {} px it was trained with", checkpoint,
                 options.render_size, contract.patch.render_size);
  }
  patch_.Check();
  render_size_override_ = options.render_size;
  max_batch_ = options.max_batch;
  pipeline_ = options.pipeline;
  pipeline_min_chunk_ = options.pipeline_min_chunk;
  views_ = TestViews(options.test_views);
  colour_match_ = options.colour_match == "auto" ? contract.colour_match : options.colour_match;
  if (colour_match_ != contract.colour_match)
    PPC_LOG_INFO("critic {}: trained with sample.colour_match {}, refined with critic.colour_match {}", checkpoint,
                 contract.colour_match, colour_match_);
  if (impl_->device.is_cpu() && options.intra_op_threads > 0) torch::set_num_threads(options.intra_op_threads);
  PPC_LOG_INFO("critic {}: input {} px, rendered at {} px (x{} supersampled), zoom {}, device {}", checkpoint,
               patch_.input_size, patch_.render_size, patch_.render_supersample, patch_.zoom_scale, device());
}

CriticBackend::~CriticBackend() = default;

int CriticBackend::input_size() const { return patch_.input_size; }

void CriticBackend::set_views(const std::vector<int>& views) {
  PPC_CHECK_MSG(!views.empty(), "a critic's estimate needs at least one view");
  for (const int v : views) PPC_CHECK_MSG(v >= 0 && v < 8, "test view " << v << " is not in 0-7");
  views_ = views;
}

std::string CriticBackend::device() const { return impl_->device.str(); }

bool CriticBackend::AddEnsembleMember(const std::string& checkpoint) {
  // The geometry first (no weights read): a member of other patches is refused before any load.
  const CriticContract contract = ReadCriticContract(checkpoint);
  if (!(RenderedAt(contract.patch, render_size_override_) == patch_)) return false;
  if (contract.colour_match != colour_match_)  // it sees the first critic's frames
    PPC_LOG_INFO("critic {}: trained with sample.colour_match {}, sees the frames mapped by {}", checkpoint,
                 contract.colour_match, colour_match_);
  Critic member = LoadCriticForInference(checkpoint);
  member->to(impl_->device);
  member->eval();
  impl_->members.push_back(member);
  PPC_LOG_INFO("critic {}: averaged with the first critic on the same patches", checkpoint);
  return true;
}

int CriticBackend::ensemble_size() const { return 1 + static_cast<int>(impl_->members.size()); }

std::vector<PatchPair> CriticBackend::Patches(const cv::Mat& rgb,
                                              const Intrinsics& k,
                                              const std::vector<Rigid3d>& poses) {
  const double t0 = NowSeconds();
  std::vector<PatchPair> pairs = MakePatches(*renderer_, mesh_id_, diameter_mm_, rgb, k, poses, patch_);
  timing_.patch_s += NowSeconds() - t0;
  return pairs;
}

cv::Mat CriticBackend::MatchColours(const cv::Mat& rgb, const Intrinsics& k, const Rigid3d& reference) {
  if (colour_match_ == "off") return rgb;
  return MatchFrameColours(rgb, Patches(rgb, k, {reference}).front(), colour_match_);
}

namespace {

// View v of NCHW images (TestViews): quarter turn v % 4 about the centre, mirrored when v >= 4.
torch::Tensor TestView(const torch::Tensor& x, int v) {
  torch::Tensor y = v >= 4 ? torch::flip(x, {3}) : x;
  return v % 4 == 0 ? y : torch::rot90(y, v % 4, {2, 3});
}

// Images [begin, end) of the observed or the rendered patches.
std::vector<cv::Mat> Images(const std::vector<PatchPair>& pairs, size_t begin, size_t end, bool observed) {
  std::vector<cv::Mat> images;
  for (size_t i = begin; i < end; ++i) images.push_back(observed ? pairs[i].observed : pairs[i].rendered);
  return images;
}

}  // namespace

std::vector<double> CriticBackend::Forward(const std::vector<PatchPair>& pairs) {
  const double t0 = NowSeconds();
  torch::NoGradGuard no_grad;
  impl_->critic->eval();
  std::vector<double> errors;
  errors.reserve(pairs.size());
  for (size_t begin = 0; begin < pairs.size(); begin += max_batch_) {
    const size_t end = std::min(pairs.size(), begin + static_cast<size_t>(max_batch_));
    const torch::Tensor obs = RgbToTensor(Images(pairs, begin, end, true)).to(impl_->device);
    const torch::Tensor rend = RgbToTensor(Images(pairs, begin, end, false)).to(impl_->device);
    // The test views (critic.test_views) stacked once for every critic: each critic's estimate is
    // its mean over them, all in one forward pass.
    torch::Tensor obs_views = obs, rend_views = rend;
    if (views_.size() > 1 || views_.front() != 0) {
      std::vector<torch::Tensor> o, r;
      for (const int v : views_) {
        o.push_back(TestView(obs, v));
        r.push_back(TestView(rend, v));
      }
      obs_views = torch::cat(o);
      rend_views = torch::cat(r);
    }
    const auto estimate = [&](Critic& c) {
      const torch::Tensor e = c->EstimateError(obs_views, rend_views).to(torch::kCPU).to(torch::kFloat64);
      return e.view({static_cast<int64_t>(views_.size()), obs.size(0)}).mean(0).contiguous();
    };
    const torch::Tensor e = estimate(impl_->critic);
    const double* p = e.data_ptr<double>();
    if (impl_->members.empty()) {
      errors.insert(errors.end(), p, p + e.numel());
    } else {  // as EnsembleErrorFunction sums: the first, then the members in order, divided once
      std::vector<double> sum(p, p + e.numel());
      for (Critic& m : impl_->members) {
        const torch::Tensor em = estimate(m);
        const double* q = em.data_ptr<double>();
        for (size_t i = 0; i < sum.size(); ++i) sum[i] += q[i];
      }
      for (double& v : sum) v /= static_cast<double>(ensemble_size());
      errors.insert(errors.end(), sum.begin(), sum.end());
    }
    ++timing_.forwards;
  }
  timing_.poses += static_cast<long long>(pairs.size());
  timing_.forward_s += NowSeconds() - t0;
  return errors;
}

struct CriticBackend::Candidate {
  const CriticErrorFunction* function;
  const Rigid3d* pose;
};

std::vector<PatchPair> CriticBackend::PatchesOf(const std::vector<Candidate>& candidates, size_t begin, size_t end) {
  // Consecutive candidates of one function share an image: one Patches call (one render batch) each.
  std::vector<PatchPair> pairs;
  size_t i = begin;
  while (i < end) {
    const CriticErrorFunction* function = candidates[i].function;
    std::vector<Rigid3d> poses;
    size_t j = i;
    for (; j < end && candidates[j].function == function; ++j) poses.push_back(*candidates[j].pose);
    std::vector<PatchPair> p = Patches(function->rgb(), function->k(), poses);
    std::move(p.begin(), p.end(), std::back_inserter(pairs));
    i = j;
  }
  return pairs;
}

std::vector<std::vector<double>> CriticBackend::EvaluateMany(const std::vector<ErrorFunction*>& functions,
                                                             const std::vector<std::vector<Rigid3d>>& poses) {
  PPC_CHECK_EQ(functions.size(), poses.size());
  std::vector<Candidate> candidates;
  for (size_t i = 0; i < functions.size(); ++i) {
    auto* f = dynamic_cast<CriticErrorFunction*>(functions[i]);
    PPC_CHECK_MSG(f != nullptr && f->backend() == this, "EvaluateMany got a function of another backend");
    for (const Rigid3d& pose : poses[i]) candidates.push_back({f, &pose});
  }
  const size_t n = candidates.size();
  // Chunks: with pipelining and enough candidates, a small first chunk (its patches are the only
  // ones not made while the critic runs) and up to 3 more of equal size; else one chunk.
  const size_t min_chunk = static_cast<size_t>(pipeline_min_chunk_);
  std::vector<size_t> bounds{0};
  if (pipeline_ && n >= 2 * min_chunk) {
    bounds.push_back(min_chunk);
    const size_t rest = n - min_chunk;
    const size_t k = std::max<size_t>(1, std::min<size_t>(3, rest / min_chunk));
    for (size_t c = 1; c <= k; ++c) bounds.push_back(min_chunk + (rest * c + k - 1) / k);
  } else {
    bounds.push_back(n);
  }
  bounds.back() = n;
  std::vector<double> flat;
  flat.reserve(n);
  if (n > 0) {
    const bool pipelined = bounds.size() > 2;
    // The renderer is only ever used by one thread at a time: chunk c+1's task starts after chunk
    // c's patches were taken (get()).
    std::future<std::vector<PatchPair>> next =
        std::async(pipelined ? std::launch::async : std::launch::deferred,
                   [&, this] { return PatchesOf(candidates, bounds[0], bounds[1]); });
    for (size_t c = 0; c + 1 < bounds.size(); ++c) {
      std::vector<PatchPair> pairs = next.get();
      if (c + 2 < bounds.size()) {
        next = std::async(std::launch::async,
                          [&, this, c] { return PatchesOf(candidates, bounds[c + 1], bounds[c + 2]); });
      }
      const std::vector<double> e = Forward(pairs);
      flat.insert(flat.end(), e.begin(), e.end());
    }
  }
  std::vector<std::vector<double>> out(functions.size());
  size_t at = 0;
  for (size_t i = 0; i < functions.size(); ++i) {
    out[i].assign(flat.begin() + at, flat.begin() + at + poses[i].size());
    at += poses[i].size();
  }
  return out;
}

CriticErrorFunction::CriticErrorFunction(CriticBackend* backend, const cv::Mat& rgb, const Intrinsics& k)
    : backend_(backend), rgb_(rgb), k_(k) {
  PPC_CHECK(backend != nullptr);
  PPC_CHECK_EQ(rgb.type(), CV_8UC3);
}

std::vector<double> CriticErrorFunction::Evaluate(const std::vector<Rigid3d>& cam_from_model) {
  return backend_->EvaluateMany({this}, {cam_from_model}).front();
}

RefineResult RefinePose(const cv::Mat& rgb,
                        const Intrinsics& k,
                        const Rigid3d& proposal,
                        const ObjectModel& object,
                        CriticBackend& critic,
                        const RefineOptions& options) {
  CriticErrorFunction error(&critic, rgb, k);
  return RefinePose(proposal, k, rgb.cols, rgb.rows, object, error, options);
}

}  // namespace ppc

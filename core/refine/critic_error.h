// The learned objective J(theta) = f(Z_theta I_obs, P_rend(theta)) of the paper (sec. 3): for every
// candidate pose its own zoom-in and rendering (MakePatches), all candidates of an iteration in
// ONE render batch and ONE forward pass of the critic (NoGradGuard, eval()). The critic of an object
// is shared by all its observations through a CriticBackend, so Refiner::RefineMany batches the
// stencils of several instances / frames of that object together.
// No torch types in this header: the network lives behind a pimpl.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/model/critic_files.h"  // FindCriticCheckpoint
#include "core/refine/critic_error_options.h"
#include "core/refine/error_function.h"
#include "core/refine/patches.h"
#include "core/refine/refiner.h"
#include "core/render/renderer.h"

namespace ppc {

// Seconds spent per stage since construction, and counts.
struct CriticTiming {
  double patch_s = 0.0;    // zoom-in warps, render batch and resizes
  double forward_s = 0.0;  // tensor conversion + critic forward (incl. device transfer)
  long long poses = 0;     // candidates evaluated
  long long forwards = 0;  // forward passes
};

class CriticErrorFunction;

// One object's critic, renderer mesh and timing; the ErrorBackend of its error functions.
class CriticBackend : public ErrorBackend {
 public:
  // @param checkpoint   a critic checkpoint (core/model/checkpoint.h)
  // @param renderer     renderer to use (not owned; outlives this), the mesh is uploaded to it
  // @param mesh         the object's mesh (mm, colours = albedo)
  // @param diameter_mm  models_info diameter
  CriticBackend(const std::string& checkpoint,
                Renderer* renderer,
                const Mesh& mesh,
                double diameter_mm,
                const CriticErrorOptions& options);
  ~CriticBackend() override;

  std::vector<std::vector<double>> EvaluateMany(const std::vector<ErrorFunction*>& functions,
                                                const std::vector<std::vector<Rigid3d>>& poses) override;

  // The critic's input patches for `poses` in one observation (for montages and tests).
  std::vector<PatchPair> Patches(const cv::Mat& rgb, const Intrinsics& k, const std::vector<Rigid3d>& poses);
  // Critic estimates for prepared patch pairs, in chunks of max_batch; with ensemble members, the
  // mean of this critic's and the members' estimates of the same patches; with critic.test_views
  // > 1, each critic's estimate is its mean over those views.
  std::vector<double> Forward(const std::vector<PatchPair>& pairs);

  // Adds the critic `checkpoint` to this backend's estimates (each estimate becomes the mean of all
  // its critics', in the order added, summed from 0 and divided once: the same numbers as an
  // EnsembleErrorFunction of separate backends) when its patch geometry (after critic.render_size)
  // is this backend's, so that both critics see the same patches, made once. Returns false and
  // adds nothing when the geometry differs (use an EnsembleErrorFunction of two backends then).
  bool AddEnsembleMember(const std::string& checkpoint);
  int ensemble_size() const;  // critics whose estimates are averaged (1 + members)
  int test_views() const { return static_cast<int>(views_.size()); }  // views each critic's estimate averages
  // The views (TestViews' numbering) each estimate averages: TestViews(critic.test_views) until
  // set_views changes them (the view check evaluates on the views refinement did not use).
  const std::vector<int>& views() const { return views_; }
  void set_views(const std::vector<int>& views);

  // critic.colour_match ("auto": the checkpoint's sample.colour_match): `rgb` mapped per channel so that inside the
  // rendered silhouette of `reference` (the proposal) its statistics are the rendering's; `rgb` itself when "off" or
  // when the silhouette has fewer than 64 pixels in the frame. A new image: `rgb` is not changed.
  cv::Mat MatchColours(const cv::Mat& rgb, const Intrinsics& k, const Rigid3d& reference);
  const std::string& colour_match() const { return colour_match_; }

  int input_size() const;
  // The patch geometry of the candidates: the checkpoint's (critic.render_size may override its
  // render size).
  const PatchGeometry& patch() const { return patch_; }
  double diameter_mm() const { return diameter_mm_; }
  const CriticTiming& timing() const { return timing_; }
  std::string device() const;

 private:
  struct Candidate;  // one (function, pose) of an EvaluateMany call
  // Patches of candidates [begin, end) of an EvaluateMany call.
  std::vector<PatchPair> PatchesOf(const std::vector<Candidate>& candidates, size_t begin, size_t end);

  struct Impl;
  std::unique_ptr<Impl> impl_;
  Renderer* renderer_;
  int mesh_id_;
  double diameter_mm_;
  PatchGeometry patch_;
  int render_size_override_ = 0;  // options.render_size, applied to members too
  int max_batch_ = 64;
  bool pipeline_ = true;
  int pipeline_min_chunk_ = 8;
  std::vector<int> views_{0};  // TestViews(options.test_views), or set_views'
  std::string colour_match_ = "off";
  CriticTiming timing_;
};

// J for one observation (image + intrinsics) of the backend's object.
class CriticErrorFunction : public ErrorFunction {
 public:
  // `rgb` (CV_8UC3 RGB) is referenced, not copied: it must outlive this.
  CriticErrorFunction(CriticBackend* backend, const cv::Mat& rgb, const Intrinsics& k);
  std::vector<double> Evaluate(const std::vector<Rigid3d>& cam_from_model) override;
  ErrorBackend* backend() override { return backend_; }
  const cv::Mat& rgb() const { return rgb_; }
  const Intrinsics& k() const { return k_; }

 private:
  CriticBackend* backend_;
  cv::Mat rgb_;
  Intrinsics k_;
};

// Refines one pose in one image with a trained critic (for a robot or an AR app; docs/refine_api.md).
// @param rgb       observed image, CV_8UC3 RGB
// @param k         its intrinsics
// @param proposal  cam_from_model (mm) from another estimator
// @param object    diameter and symmetric twin
// @param critic    the object's CriticBackend
RefineResult RefinePose(const cv::Mat& rgb,
                        const Intrinsics& k,
                        const Rigid3d& proposal,
                        const ObjectModel& object,
                        CriticBackend& critic,
                        const RefineOptions& options);

}  // namespace ppc

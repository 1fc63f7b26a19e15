// The configuration of ppc_eval (configs/eval/*.yaml): the refiner, the critic's objective, the
// renderer and the oracle. Keys mirror the fields: refine.iterations, critic.max_batch, ...
#pragma once

#include <string>
#include <vector>

#include "core/refine/critic_error_options.h"
#include "core/refine/edge_check_options.h"
#include "core/refine/refine_options.h"
#include "core/render/renderer.h"

namespace ppc {

struct OracleConfig {
  int max_points = 1000;  // model vertices used by the oracle's eq. (1) (evenly strided subset)
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("max_points", max_points);
  }
};

// A second critic's say on each refined pose (eval/refine_checks.h).
struct SecondOpinionOptions {
  std::string critics;        // "": off; else 'generic', a checkpoint or a folder of obj_XXXXXX/ critics
  double tolerance_px = 1.0;  // refined kept when the second critic's estimate <= its estimate of the proposal + this
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("critics", critics);
    v("tolerance_px", tolerance_px);
  }
};

// The refining critics' own say on each refined pose, on the views of the patch pair the
// objective did not average (HeldOutViews of its test views; eval/refine_checks.h).
struct ViewCheckOptions {
  bool enabled = false;
  double tolerance_px = 0.0;  // refined kept when its held-out estimate <= the proposal's + this
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("enabled", enabled);
    v("tolerance_px", tolerance_px);
  }
};

// More critics in the objective (core/refine/error_function.h EnsembleErrorFunction): refinement
// minimises the mean of the refining critic's estimate and these ones'.
struct EnsembleOptions {
  // "": off; else one or more, comma-separated, each 'generic', a checkpoint or a folder of
  // obj_XXXXXX/ critics
  std::string critics;
  // With critics on: every critic's test views (critic.test_views' meaning), so that an ensemble
  // can spend the forward passes of one critic's views on several critics; 0: critic.test_views.
  int test_views = 0;
  // The entries of `critics` in order (none when off). Check() refuses empty entries and 'oracle'.
  std::vector<std::string> List() const;
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("critics", critics);
    v("test_views", test_views);
  }
};

struct EvalConfig {
  RefineOptions refine;
  CriticErrorOptions critic;
  RendererOptions renderer;
  OracleConfig oracle;
  EdgeCheckOptions edge_check;          // keep a refined pose only if its contour fits the image's edges
  SecondOpinionOptions second_opinion;  // ... and only if another critic does not estimate it worse
  ViewCheckOptions view_check;          // ... and only if the refining critics' held-out views do not estimate it worse
  EnsembleOptions ensemble;             // refine on the mean of the critic's and another critic's estimates
  int montage_patch_size = 256;         // patch side of montages in oracle mode (critic mode: its input)
  // The test views of every refining critic: ensemble.test_views with an ensemble (when set),
  // else critic.test_views (eval/eval_objects.cc LoadEvalObjects).
  int RefiningTestViews() const;
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("refine", refine);
    v("critic", critic);
    v("renderer", renderer);
    v("oracle", oracle);
    v("edge_check", edge_check);
    v("second_opinion", second_opinion);
    v("view_check", view_check);
    v("ensemble", ensemble);
    v("montage_patch_size", montage_patch_size);
  }
};

// Writes the resolved configuration to `path` (atomic).
void WriteResolvedConfig(const EvalConfig& config, const std::string& path);

}  // namespace ppc

// The configuration the yaml_config fuzz target reads: ppc_eval's EvalConfig (eval/eval_config.h)
// field for field, so configs/eval/*.yaml are valid inputs, but checked without the critic's own
// Check (in the torch-linked critic library; the fuzzer links no libtorch).
#pragma once

#include "core/refine/critic_error.h"
#include "core/refine/refine_options.h"
#include "core/render/renderer.h"
#include "core/util/check.h"

namespace ppc::fuzz {

struct FuzzOracleConfig {
  int max_points = 1000;
  template <class V>
  void VisitFields(V& v) {
    v("max_points", max_points);
  }
};

struct FuzzEvalConfig {
  RefineOptions refine;
  CriticErrorOptions critic;
  RendererOptions renderer;
  FuzzOracleConfig oracle;
  int montage_patch_size = 256;
  void Check() const {
    refine.Check();
    renderer.Check();
    PPC_CHECK_GT(oracle.max_points, 0);
    PPC_CHECK_GT(montage_patch_size, 0);
  }
  template <class V>
  void VisitFields(V& v) {
    v("refine", refine);
    v("critic", critic);
    v("renderer", renderer);
    v("oracle", oracle);
    v("montage_patch_size", montage_patch_size);
  }
};

}  // namespace ppc::fuzz

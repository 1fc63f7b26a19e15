// Options of the critic network (core/model/critic.h); kept free of torch headers so configuration
// code can include them cheaply.
#pragma once

#include <string>

#include "core/geometry/patch_geometry.h"
#include "core/util/check.h"
#include "core/util/enum_names.h"

namespace ppc {

// The critic's encoder: FlowNetS (the paper) or ResNet-18 (ablation, appendix B.1).
enum class Backbone { kFlowNetS, kResNet18 };

inline const EnumNameTable<Backbone>& EnumNames(Backbone) {
  static const EnumNameTable<Backbone> names = {{Backbone::kFlowNetS, "flownets"}, {Backbone::kResNet18, "resnet18"}};
  return names;
}

struct CriticOptions {
  Backbone backbone = Backbone::kFlowNetS;  // flownets (paper) or resnet18 (ablation, appendix B.1)
  int input_size = 512;                     // S: patch side in px fed to the network (multiple of 64)
  double width = 1.0;                       // channel multiplier; FlowNet2-S weights load only at 1.0
  int fc_hidden = 1024;                     // neurons of the two hidden FC layers (paper: 1024)
  double dropout = 0.3;                     // dropout probability after each hidden FC layer (paper: 0.3)
  bool batch_norm = false;                  // FlowNetS convs as conv(no bias)-BatchNorm-LeakyReLU, as
                                            // flownet2-pytorch's batchNorm=True; FlowNet2-S weights need false
  int render_size = 0;                      // side of the proposal's rendering before the bilinear resize
                                            // to S; 0: S/2 (paper). Stored with the checkpoint, so
                                            // refinement renders as training did.
  // Not in the paper: a second 3x3 conv beside the segmentation head predicting, per S/16 cell, the
  // share of pixels where the proposal's silhouette and the true one disagree (trained with
  // train.mismatch_weight): dense supervision of exactly the render-vs-observation comparison that
  // small errors need. Inference does not run it.
  bool mismatch_head = false;
  // FlowNetS encoder level the FC head reads: 6 = conv6_1 at S/64 (the paper: 8 x 8 at 512 px),
  // 5 = conv5_1 at S/32, 4 = conv4_1 at S/16 (8 x 8 at 128 px: the paper's spatial grid for a
  // small input; inference then stops at conv4_1). Not in the paper for levels 4 and 5.
  int head_level = 6;
  int render_supersample = 1;  // not in the paper: rendered at this multiple of render_size
                               // and area-averaged down (anti-aliased silhouettes;
                               // core/refine/patches.h). Stored with the checkpoint too.

  int RenderSize() const { return render_size > 0 ? render_size : input_size / 2; }
  // The patch geometry of this network trained at `zoom_scale` with errors in a `reference_size`
  // patch: its input size, render size and supersampling.
  PatchGeometry Patches(double zoom_scale, int reference_size) const {
    PatchGeometry p;
    p.zoom_scale = zoom_scale;
    p.reference_size = reference_size;
    p.input_size = input_size;
    p.render_size = RenderSize();
    p.render_supersample = render_supersample;
    return p;
  }

  void Check() const {
    PPC_CHECK_GE(input_size, 64);
    PPC_CHECK_LE(input_size, 2048);  // resource limit: the paper's 512 and then some
    PPC_CHECK_MSG(input_size % 64 == 0, "model.input_size must be a multiple of 64, got " << input_size);
    PPC_CHECK_GT(width, 0.0);
    PPC_CHECK_LE(width, 4.0);
    PPC_CHECK_GE(fc_hidden, 1);
    PPC_CHECK_LE(fc_hidden, 65536);
    PPC_CHECK_GE(dropout, 0.0);
    PPC_CHECK_LT(dropout, 1.0);
    PPC_CHECK_GE(render_size, 0);
    PPC_CHECK_MSG(head_level >= 4 && head_level <= 6, "model.head_level must be 4, 5 or 6, got " << head_level);
    PPC_CHECK_MSG(head_level == 6 || backbone == Backbone::kFlowNetS,
                  "model.head_level applies to the flownets backbone");
    PPC_CHECK_GE(render_supersample, 1);
    PPC_CHECK_LE(render_supersample, 8);
    PPC_CHECK_MSG(render_size <= input_size,
                  "model.render_size " << render_size << " exceeds input_size " << input_size);
  }
  template <class V>
  void VisitFields(V& v) {
    v("backbone", backbone);
    v("input_size", input_size);
    v("width", width);
    v("fc_hidden", fc_hidden);
    v("dropout", dropout);
    v("batch_norm", batch_norm);
    v("render_size", render_size);
    v("render_supersample", render_supersample);
    v("mismatch_head", mismatch_head);
    v("head_level", head_level);
  }
};

}  // namespace ppc

// The critic's contract (paper sec. 3 Parts I-II): everything that turns a pose and an image into
// the critic's two patches and gives its output a unit. One description, made once by training
// (TrainOptions::Patches(), core/training/train_options.h), saved in every checkpoint beside the
// model options (core/model/checkpoint.h) and read from there by refinement, sweeps, montages and
// bench, so a critic is always fed the patches it was trained on.
//   observed patch: ComputeZoomWindow(k, pose, diameter, zoom_scale) warped to input_size;
//   rendered patch: Lambertian at render_size (x render_supersample, area-averaged), resized to
//   input_size (core/refine/patches.h);
//   target / estimate: eq. (1) in pixels of a reference_size patch of the same window.
#pragma once

#include <string>

namespace ppc {

// Not in the paper, and not part of PatchGeometry (a critic trained without it can be refined with
// it): the colour matching of the observed frame, sample.colour_match in training and
// critic.colour_match in refinement (core/refine/patches.h MatchFrameColours): "off", "gain" or
// "affine". A checkpoint records its training's (core/model/checkpoint.h CriticContract).
inline bool IsColourMatchMode(const std::string& mode) { return mode == "off" || mode == "gain" || mode == "affine"; }

struct PatchGeometry {
  double zoom_scale = 1.2;     // window side / projected diameter
  int reference_size = 512;    // N of the patch eq. (1) errors are measured in, px
  int input_size = 512;        // S: side of both patches fed to the network, px
  int render_size = 256;       // side of the rendering before the bilinear resize to S, px (paper: S/2)
  int render_supersample = 1;  // rendered at this multiple of render_size, area-averaged down (1: paper)
  void Check() const;
  bool operator==(const PatchGeometry& o) const {
    return zoom_scale == o.zoom_scale && reference_size == o.reference_size && input_size == o.input_size &&
           render_size == o.render_size && render_supersample == o.render_supersample;
  }
  bool operator!=(const PatchGeometry& o) const { return !(*this == o); }
  // This geometry rendered as `o` is (its render size and supersampling): what a critic may change
  // without touching a weight (ppc_train --init, a --resume-changed-config).
  PatchGeometry RenderedAs(const PatchGeometry& o) const {
    PatchGeometry p = *this;
    p.render_size = o.render_size;
    p.render_supersample = o.render_supersample;
    return p;
  }
  template <class V>
  void VisitFields(V& v) {
    v("zoom_scale", zoom_scale);
    v("reference_size", reference_size);
    v("input_size", input_size);
    v("render_size", render_size);
    v("render_supersample", render_supersample);
  }
};

}  // namespace ppc

// Options of the edge check of refined poses (core/refine/edge_check.h); torch- and GL-free, so the
// eval config parses without either.
#pragma once

namespace ppc {

struct EdgeCheckOptions {
  bool enabled = false;                     // off: refined poses are kept as they are (the paper)
  double tolerance_px = 0.5;                // kept when its distance <= the proposal's + this (patch px)
  int patch_size = 256;                     // side of the zoom-in both poses are compared in, px
  double zoom_scale = 1.5;                  // its window side / projected diameter (wider than the critic's: the
                                            // proposal's whole contour in view)
  double canny_low = 40, canny_high = 120;  // Canny hysteresis thresholds on the 8-bit grey patch
  double max_distance_px = 20;              // a contour pixel farther than this from any edge counts this
  // 0: the distance to the nearest edge of any direction; B > 0: to the nearest edge whose gradient
  // direction lies within 1.5 bins of 180/B deg of the contour's normal (directional chamfer: interior
  // texture edges across the contour no longer count as fitting it)
  int orientation_bins = 0;
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("enabled", enabled);
    v("tolerance_px", tolerance_px);
    v("patch_size", patch_size);
    v("zoom_scale", zoom_scale);
    v("canny_low", canny_low);
    v("canny_high", canny_high);
    v("max_distance_px", max_distance_px);
    v("orientation_bins", orientation_bins);
  }
};

}  // namespace ppc

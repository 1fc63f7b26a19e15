// Montages of refinement iterates (paper appendix, "Illustration of Refinement Iterates"): the
// observed and the rendered patch at the start, at iteration 10 and at the end, as one PNG
// (top row observed, bottom row rendered, columns labelled with iteration and estimated error).
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/refine/patches.h"
#include "core/refine/refiner.h"

namespace ppc {

// The iterate indices shown: 0, 10 (or the middle if fewer) and the last of stats.iterates.
std::vector<int> MontageIterates(const RefineStats& stats);

// The montage image (CV_8UC3 RGB) of `pairs` (one per column) with `labels` under each column.
cv::Mat ComposeMontage(const std::vector<PatchPair>& pairs, const std::vector<std::string>& labels);

// Renders the chosen iterates of `stats` and writes the montage to `path`.
// @param renderer  renderer holding the mesh `mesh_id`
void WriteRefineMontage(Renderer& renderer,
                        int mesh_id,
                        double diameter_mm,
                        const cv::Mat& rgb,
                        const Intrinsics& k,
                        const RefineStats& stats,
                        const PatchGeometry& patch,
                        const std::string& path);

}  // namespace ppc

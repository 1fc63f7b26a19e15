// A contact sheet of objects rendered with the real renderer (core/render): one cell per object
// and pose, Phong shading with a light above the camera, over a grey backdrop, labelled with the
// obj_id. For looking at the variety of a models folder (docs/objects.md).
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/io/mesh.h"

namespace ppc::objects {

struct MontageOptions {
  int cell_px = 160;  // cell width and height, pixels
  int cols = 8;       // cells per row
  int poses = 1;      // poses per object (adjacent cells): a fixed 3/4 view, then seeded random views
  uint64_t seed = 1;  // for the random views
  void Check() const;
};

// Renders `meshes` (mm; labels[i] written in the cell's corner, e.g. the obj_id) into one RGB image
// of ceil(meshes * poses / cols) rows. Each object is framed by its diameter.
cv::Mat RenderMontage(const std::vector<Mesh>& meshes,
                      const std::vector<std::string>& labels,
                      const MontageOptions& options);

}  // namespace ppc::objects

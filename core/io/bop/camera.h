// The dataset-level camera file of BOP, ROOT/camera.json:
//   {"cx": 325.26, "cy": 242.05, "depth_scale": 0.1, "fx": 572.41, "fy": 573.57, "height": 480,
//    "width": 640}
// (bop_toolkit dataset_params.get_camera_params). Per-image values in scene_camera.json take
// precedence; ppc_datagen --format bop writes this file beside the split it writes.
#pragma once

#include <string>

#include "core/geometry/intrinsics.h"

namespace ppc {

struct DatasetCamera {
  Intrinsics k;               // fx, fy, cx, cy in pixels
  int width = 0, height = 0;  // image size, pixels
  double depth_scale = 1.0;   // depth image value * depth_scale = depth in mm
};

// Reads ROOT/camera.json; IoError naming the file and the field if one is missing or invalid.
DatasetCamera ReadDatasetCamera(const std::string& path);
// Writes it (atomic, keys sorted as BOP's files).
void WriteDatasetCamera(const DatasetCamera& camera, const std::string& path);
// True if the intrinsics and the image size agree (|difference| <= 1e-9 px); depth_scale is ignored.
bool SameIntrinsics(const DatasetCamera& a, const DatasetCamera& b);

}  // namespace ppc

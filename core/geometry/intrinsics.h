// Pinhole intrinsics in the OpenCV convention: pixel centres at integer coordinates, u right,
// v down; u = fx x/z + cx, v = fy y/z + cy. No skew, no distortion (BOP's cam_K).
#pragma once

#include <Eigen/Core>

namespace ppc {

struct Intrinsics {
  double fx = 1.0, fy = 1.0, cx = 0.0, cy = 0.0;

  Eigen::Matrix3d Matrix() const;
  // From a 3x3 K; throws std::invalid_argument if K has skew or a non-positive focal length.
  static Intrinsics FromMatrix(const Eigen::Matrix3d& k);

  // Pixel of a camera-frame point (z > 0 expected; the caller checks).
  Eigen::Vector2d Project(const Eigen::Vector3d& point_in_cam) const {
    return {fx * point_in_cam.x() / point_in_cam.z() + cx, fy * point_in_cam.y() / point_in_cam.z() + cy};
  }
  // The camera-frame point at pixel `uv` with depth z (mm).
  Eigen::Vector3d Backproject(const Eigen::Vector2d& uv, double z) const {
    return {(uv.x() - cx) / fx * z, (uv.y() - cy) / fy * z, z};
  }
};

// Projects the 3 x N camera-frame points into a 2 x N pixel matrix.
Eigen::Matrix2Xd ProjectPoints(const Intrinsics& k, const Eigen::Matrix3Xd& points_in_cam);

}  // namespace ppc

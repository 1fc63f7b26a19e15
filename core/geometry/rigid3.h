// Rigid transforms. Convention: `b_from_a` maps points in frame a to frame b, p_b = R p_a + t.
// ppc's poses are `cam_from_model`: model coordinates in mm (BOP), camera in the OpenCV
// convention (x right, y down, z forward), translation in mm. Tangent order is [v; w].
#pragma once

#include <Eigen/Core>
#include <vector>

namespace ppc {

struct Rigid3d {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // mm

  Rigid3d() = default;
  Rigid3d(const Eigen::Matrix3d& r, const Eigen::Vector3d& t) : rotation(r), translation(t) {}

  Eigen::Vector3d operator*(const Eigen::Vector3d& point) const { return rotation * point + translation; }
  Rigid3d operator*(const Rigid3d& other) const {
    return {rotation * other.rotation, rotation * other.translation + translation};
  }
  Rigid3d Inverse() const {
    const Eigen::Matrix3d rt = rotation.transpose();
    return {rt, -rt * translation};
  }
  bool AllFinite() const { return rotation.allFinite() && translation.allFinite(); }
};

// Points (rows of a N x 3 matrix, or a vector) transformed by a pose, as a 3 x N matrix.
Eigen::Matrix3Xd Transform(const Rigid3d& b_from_a, const Eigen::Matrix3Xd& points_in_a);

}  // namespace ppc

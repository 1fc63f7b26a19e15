// SO(3) exponential and logarithm maps (Rodrigues), hat/vee, rotation angles, random rotations.
// Rotation vectors are axis * angle in radians. The log is stable near 0 and near pi.
#pragma once

#include <Eigen/Core>

#include "core/util/rng.h"

namespace ppc {

// The skew-symmetric matrix [w]_x with [w]_x v = w x v.
Eigen::Matrix3d Hat(const Eigen::Vector3d& w);

// The inverse of Hat for a skew-symmetric matrix.
Eigen::Vector3d Vee(const Eigen::Matrix3d& a);

// R = exp([w]_x).
Eigen::Matrix3d ExpSO3(const Eigen::Vector3d& w);

// w with exp([w]_x) = R and |w| in [0, pi]. Precondition: R is a rotation (orthonormal, det 1).
Eigen::Vector3d LogSO3(const Eigen::Matrix3d& rotation);

// The angle of R in degrees, in [0, 180]: acos((trace R - 1) / 2), clamped.
double RotationAngleDeg(const Eigen::Matrix3d& rotation);

// Uniformly distributed rotation over SO(3) (normalised Gaussian quaternion).
Eigen::Matrix3d RandomRotation(Rng& rng);

// Uniformly distributed unit vector (normalised Gaussian vector, drawn again in the practically
// impossible case of a norm below 1e-9): a random rotation axis.
Eigen::Vector3d RandomUnitVector(Rng& rng);

// The nearest rotation to `m` in Frobenius norm (SVD projection), e.g. for R read from text.
Eigen::Matrix3d ProjectToRotation(const Eigen::Matrix3d& m);

inline double DegToRad(double deg) { return deg * 0.017453292519943295; }
inline double RadToDeg(double rad) { return rad * 57.29577951308232; }

}  // namespace ppc

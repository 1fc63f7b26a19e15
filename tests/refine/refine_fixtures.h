// Synthetic refinement problems for the refine tests: an asymmetric point-cloud object, random
// ground-truth poses in front of an LM-like camera, and proposals perturbed by a fixed rotation
// angle, lateral offset (fraction of the diameter) and depth ratio.
#pragma once

#include <Eigen/Core>

#include "core/geometry/intrinsics.h"
#include "core/geometry/rigid3.h"
#include "core/util/rng.h"

namespace ppc::testing {

inline const Intrinsics kLmCam{572.4114, 573.57043, 325.2611, 242.04899};
constexpr int kWidth = 640;
constexpr int kHeight = 480;

// Asymmetric object: `n` points in a 120 x 70 x 40 mm box with a 40 mm handle on one corner.
Eigen::Matrix3Xd MakeObjectPoints(Rng& rng, int n = 500);
double Diameter(const Eigen::Matrix3Xd& points);

// A random ground-truth pose: uniform rotation, centre 600-1200 mm away, inside the image.
Rigid3d RandomGtPose(Rng& rng);

// The proposal: gt rotated by `rot_deg` about a random axis, moved laterally (x/y) by
// `lateral_frac` * diameter in a random direction, depth scaled by 1 +- depth_frac (random sign).
Rigid3d PerturbPose(
    Rng& rng, const Rigid3d& gt, double diameter, double rot_deg, double lateral_frac, double depth_frac);

// True when the pose passes 5cm/5deg and the full-image reproj-5px test.
bool Passes5cm5deg(const Rigid3d& est, const Rigid3d& gt);
bool PassesReproj5px(const Eigen::Matrix3Xd& points, const Rigid3d& est, const Rigid3d& gt);

}  // namespace ppc::testing

#include "core/render/renderer.h"
#include "core/util/check.h"

namespace ppc {

// OpenCV camera (x right, y down, z forward) -> clip space with w_clip = z_cv. This is the one place
// where the OpenCV -> GL flip happens: the GL camera sees (x, -y, -z), and GL window rows grow upward
// while OpenCV rows grow downward, which the readback undoes by flipping rows (renderer.cc).
// Pixel centres: OpenCV pixel u covers [u - 0.5, u + 0.5], GL window x covers [u, u + 1], hence +0.5.
Eigen::Matrix4f ProjectionFromIntrinsics(const Intrinsics& k, int width, int height, float near_mm, float far_mm) {
  PPC_CHECK_GT(width, 0);
  PPC_CHECK_GT(height, 0);
  PPC_CHECK_GT(near_mm, 0.f);
  PPC_CHECK_GT(far_mm, near_mm);
  PPC_CHECK_GT(k.fx, 0.0);
  PPC_CHECK_GT(k.fy, 0.0);
  const double w = width, h = height, n = near_mm, f = far_mm;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  // x_ndc = 2 (fx x / z + cx + 0.5) / w - 1
  p(0, 0) = 2.0 * k.fx / w;
  p(0, 2) = (2.0 * k.cx + 1.0) / w - 1.0;
  // y_ndc = 1 - 2 (fy y / z + cy + 0.5) / h  (y down -> y up)
  p(1, 1) = -2.0 * k.fy / h;
  p(1, 2) = 1.0 - (2.0 * k.cy + 1.0) / h;
  // z_ndc = (f + n) / (f - n) - 2 f n / ((f - n) z): -1 at z = n, +1 at z = f (z forward -> -z_gl)
  p(2, 2) = (f + n) / (f - n);
  p(2, 3) = -2.0 * f * n / (f - n);
  p(3, 2) = 1.0;  // w_clip = z_cv = -z_gl
  return p.cast<float>();
}

}  // namespace ppc

#include "core/objects/shapes.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

#include "core/util/check.h"

namespace ppc::objects {
namespace {

// cos and sin of 2 pi k / n, exact at the quarter turns and mirror-exact (k and n - k give equal
// cosines), so that tessellations keep their symmetries to the last bit.
Eigen::Vector2d CosSin(int k, int n) {
  k = ((k % n) + n) % n;
  if ((4 * k) % n == 0) {
    static const double c[4] = {1, 0, -1, 0}, s[4] = {0, 1, 0, -1};
    return {c[4 * k / n], s[4 * k / n]};
  }
  const bool mirror = 2 * k > n;  // angle in (pi, 2 pi): conjugate of n - k
  const double a = 2.0 * M_PI * (mirror ? n - k : k) / n;
  return {std::cos(a), mirror ? -std::sin(a) : std::sin(a)};
}

double SignedPow(double x, double e) { return x == 0 ? 0.0 : std::copysign(std::pow(std::abs(x), e), x); }

Eigen::Vector3d Lerp(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t) { return a + t * (b - a); }

Eigen::Vector3d At(const Eigen::Vector2d& xy, double z) { return {xy.x(), xy.y(), z}; }

}  // namespace

void AddLathe(MeshBuilder* builder, const std::vector<Profile>& segments, int segments_around) {
  for (const Profile& seg : segments) {
    PPC_CHECK_GE(seg.size(), 2u);
    builder->AddGrid(static_cast<int>(seg.size()), segments_around, false, true, [&](int i, int j) {
      const Eigen::Vector2d cs = CosSin(j, segments_around);
      return Eigen::Vector3d(seg[i].x() * cs.x(), seg[i].x() * cs.y(), seg[i].y());
    });
  }
}

void AddRingLoop(MeshBuilder* builder, const Profile& loop, int segments_around) {
  builder->AddGrid(static_cast<int>(loop.size()), segments_around, true, true, [&](int i, int j) {
    const Eigen::Vector2d cs = CosSin(j, segments_around);
    return Eigen::Vector3d(loop[i].x() * cs.x(), loop[i].x() * cs.y(), loop[i].y());
  });
}

void AddTorusSector(
    MeshBuilder* builder, double major, double minor, double sweep_rad, int minor_segments, int sweep_segments) {
  PPC_CHECK(0 < minor && minor < major);
  PPC_CHECK(0 < sweep_rad && sweep_rad < 2 * M_PI);
  const int m = minor_segments;
  // Tube: minor angle clockwise in (r, z) (theta = -2 pi i / m), sweep angle increasing.
  builder->AddGrid(m, sweep_segments + 1, true, false, [&](int i, int j) {
    const Eigen::Vector2d cs = CosSin(-i, m);
    const double phi = sweep_rad * j / sweep_segments, r = major + minor * cs.x();
    return Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), minor * cs.y());
  });
  // Caps: fans over the cross-section, facing -phi at the start and +phi at the end.
  const int rings = 3;
  for (const int end : {0, 1}) {
    const double phi = end ? sweep_rad : 0.0;
    const Eigen::Vector3d centre(major * std::cos(phi), major * std::sin(phi), 0);
    builder->AddGrid(rings + 1, m, false, true, [&](int i, int j) {
      const Eigen::Vector2d cs = CosSin(end ? -j : j, m);
      const double r = major + minor * cs.x();
      return Lerp(centre, Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), minor * cs.y()),
                  static_cast<double>(i) / rings);
    });
  }
}

void AddBox(MeshBuilder* builder, const Eigen::Vector3d& half, double cells_per_unit) {
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;  // e_b x e_c = e_a
    for (const int sign : {1, -1}) {
      // +a face: i along b, j along c; -a face: i along c, j along b (outward either way).
      const int ia = sign > 0 ? b : c, ja = sign > 0 ? c : b;
      const int ni = std::max(1, static_cast<int>(std::lround(2 * half(ia) * cells_per_unit))) + 1;
      const int nj = std::max(1, static_cast<int>(std::lround(2 * half(ja) * cells_per_unit))) + 1;
      builder->AddGrid(ni, nj, false, false, [&](int i, int j) {
        Eigen::Vector3d p;
        p(a) = sign * half(a);
        p(ia) = half(ia) * (2.0 * i / (ni - 1) - 1.0);
        p(ja) = half(ja) * (2.0 * j / (nj - 1) - 1.0);
        return p;
      });
    }
  }
}

void AddSuperquadric(
    MeshBuilder* builder, const Eigen::Vector3d& radii, double e1, double e2, double taper, int rows, int around) {
  PPC_CHECK_EQ(rows % 2, 0);
  builder->AddGrid(rows + 1, around, false, true, [&](int i, int j) {
    // eta = pi/2 - pi i / rows: cos/sin of the quarter-turn index (rows / 2 - i) of 2 rows.
    const Eigen::Vector2d ce = CosSin(rows / 2 - i, 2 * rows);
    const Eigen::Vector2d cw = CosSin(j, around);
    const double z = radii.z() * SignedPow(ce.y(), e1);
    const double k = 1.0 + taper * z / radii.z();
    const double ring = SignedPow(ce.x(), e1);
    return Eigen::Vector3d(k * radii.x() * ring * SignedPow(cw.x(), e2), k * radii.y() * ring * SignedPow(cw.y(), e2),
                           z);
  });
}

void AddExtrusion(MeshBuilder* builder,
                  const Outline& outline,
                  double half_height,
                  double taper,
                  double twist_rad,
                  int rows,
                  int cap_rings) {
  PPC_CHECK_LT(std::abs(taper), 1.0);
  const int n = static_cast<int>(outline.points.size());
  // Ring point j at row i (row 0 at the top, z = +h).
  auto ring = [&](int i, int j) {
    const double t = 1.0 - 2.0 * i / (rows - 1);  // +1 top, -1 bottom
    const double s = 1.0 + taper * t;
    const Eigen::Vector2d p = Eigen::Rotation2Dd(twist_rad * t) * (s * outline.points[((j % n) + n) % n]);
    return At(p, half_height * t);
  };
  if (!outline.sharp) {
    builder->AddGrid(rows, n, false, true, ring);
  } else {
    for (int c = 0; c < n; c += outline.corner_every) {
      builder->AddGrid(rows, outline.corner_every + 1, false, false, [&](int i, int j) { return ring(i, c + j); });
    }
  }
  builder->AddGrid(cap_rings + 1, n, false, true, [&](int i, int j) {
    return Lerp(Eigen::Vector3d(0, 0, half_height), ring(0, j), static_cast<double>(i) / cap_rings);
  });
  builder->AddGrid(cap_rings + 1, n, false, true, [&](int i, int j) {
    return Lerp(Eigen::Vector3d(0, 0, -half_height), ring(rows - 1, j), 1.0 - static_cast<double>(i) / cap_rings);
  });
}

void AddOutlineWall(MeshBuilder* builder, const Outline& outline, double z_from, double z_to, int rows) {
  const int n = static_cast<int>(outline.points.size());
  auto p = [&](int i, int j) {
    return At(outline.points[((j % n) + n) % n], z_from + (z_to - z_from) * i / (rows - 1));
  };
  if (!outline.sharp) {
    builder->AddGrid(rows, n, false, true, p);
  } else {
    for (int c = 0; c < n; c += outline.corner_every)
      builder->AddGrid(rows, outline.corner_every + 1, false, false, [&](int i, int j) { return p(i, c + j); });
  }
}

void AddAnnulus(
    MeshBuilder* builder, const Outline& outer, const Outline& inner, double half_height, int strip_rings, int walls) {
  const int n = static_cast<int>(outer.points.size());
  PPC_CHECK_EQ(static_cast<int>(inner.points.size()), n);
  const double h = half_height;
  builder->AddGrid(strip_rings + 1, n, false, true, [&](int i, int j) {
    return Lerp(At(inner.points[j], h), At(outer.points[j], h), static_cast<double>(i) / strip_rings);
  });
  builder->AddGrid(strip_rings + 1, n, false, true, [&](int i, int j) {
    return Lerp(At(outer.points[j], -h), At(inner.points[j], -h), static_cast<double>(i) / strip_rings);
  });
  if (walls & 1) AddOutlineWall(builder, outer, h, -h, 3);
  if (walls & 2) AddOutlineWall(builder, inner, -h, h, 3);
}

void AddRadialBlob(MeshBuilder* builder,
                   int levels,
                   const std::function<double(const Eigen::Vector3d&)>& radius,
                   const Eigen::Vector3d& scale) {
  const double p = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, p, 0},  {1, p, 0},  {-1, -p, 0}, {1, -p, 0}, {0, -1, p},  {0, 1, p},
                                    {0, -1, -p}, {0, 1, -p}, {p, 0, -1},  {p, 0, 1},  {-p, 0, -1}, {-p, 0, 1}};
  for (Eigen::Vector3d& x : v) x.normalize();
  std::vector<Eigen::Vector3i> f = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                                    {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<Eigen::Vector3i> next;
    for (const Eigen::Vector3i& t : f) {
      const int ab = midpoint(t(0), t(1)), bc = midpoint(t(1), t(2)), ca = midpoint(t(2), t(0));
      next.insert(next.end(), {{t(0), ab, ca}, {ab, t(1), bc}, {ca, bc, t(2)}, {ab, bc, ca}});
    }
    f = std::move(next);
  }
  for (Eigen::Vector3d& x : v) x = (radius(x) * x).cwiseProduct(scale);
  builder->AddTriangles(v, f);
}

Outline PolygonOutline(int n, double radius, double inner_ratio, int points_per_edge) {
  PPC_CHECK_GE(n, 3);
  const bool star = inner_ratio < 1.0;
  const int corners = star ? 2 * n : n;
  Outline o;
  o.sharp = true;
  o.corner_every = points_per_edge;
  for (int c = 0; c < corners; ++c) {
    const Eigen::Vector2d a = (star && c % 2 ? inner_ratio : 1.0) * radius * CosSin(c, corners);
    const Eigen::Vector2d b = (star && c % 2 == 0 ? inner_ratio : 1.0) * radius * CosSin(c + 1, corners);
    for (int k = 0; k < points_per_edge; ++k) o.points.push_back(a + (b - a) * k / points_per_edge);
  }
  return o;
}

Outline SquareRayOutline(double half_side, int count) {
  PPC_CHECK_EQ(count % 8, 0);
  Outline o;
  o.sharp = true;
  o.corner_every = count / 4;
  // Starting at a corner (45 degrees), so every corner_every-th point is one.
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector2d cs = CosSin(k + count / 8, count);
    o.points.push_back(half_side / std::max(std::abs(cs.x()), std::abs(cs.y())) * cs);
  }
  return o;
}

Outline CircleOutline(double radius, int count, int offset) {
  Outline o;
  for (int k = 0; k < count; ++k) o.points.push_back(radius * CosSin(k + offset, count));
  return o;
}

}  // namespace ppc::objects

// Families with parts, thin walls and holes: unions of primitives, tori and handles, frames, plates
// with holes, and vessels (cups, bowls, mugs with handles).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/objects/families.h"
#include "core/objects/shapes.h"
#include "core/objects/symmetry.h"

namespace ppc::objects {
namespace {

const char* kPrimitives[4] = {"box", "cylinder", "sphere", "cone"};

// A primitive of half extents `half` (x, y, z) in the part frame; `around` steps for round ones.
void AddPrimitive(MeshBuilder* b, int type, const Eigen::Vector3d& half, int around, double box_cells_per_unit = 12.0) {
  const double h = half.z(), r = half.x();
  if (type == 0) {
    AddBox(b, half, box_cells_per_unit);  // the shapes span ~1-2 units
  } else if (type == 1) {
    AddLathe(
        b, {{{0, h}, {r / 2, h}, {r, h}}, {{r, h}, {r, h / 3}, {r, -h / 3}, {r, -h}}, {{r, -h}, {r / 2, -h}, {0, -h}}},
        around);
  } else if (type == 2) {
    AddSuperquadric(b, half, 1.0, 1.0, 0.0, around / 2 - (around / 2) % 2, around);
  } else {
    Profile side;
    for (int k = 0; k <= 6; ++k) side.emplace_back(r * k / 6.0, h - 2 * h * k / 6.0);
    AddLathe(b, {side, {{r, -h}, {r / 2, -h}, {0, -h}}}, around);
  }
}

Eigen::Matrix3d AxisRotation(Rng& rng) {
  const std::vector<Rigid3d> all = AxisRotations();
  const int k = UniformInt(rng, 0, static_cast<int>(all.size()));
  return k == static_cast<int>(all.size()) ? Eigen::Matrix3d::Identity() : all[k].rotation;
}

}  // namespace

Shape BuildAssembly(Rng& rng) {
  Shape s;
  if (Bernoulli(rng, 0.4)) {  // n-fold: a hub and n equal arms, optionally with tips
    const int n = UniformInt(rng, 2, 8), around = n * ((47 + n) / n);
    const int hub = UniformInt(rng, 0, 2), arm = UniformInt(rng, 0, 1), tip = UniformInt(rng, -1, 2);
    const double hub_r = Uniform(rng, 0.2, 0.45), arm_r = Uniform(rng, 0.04, 0.6) * hub_r,
                 length = Uniform(rng, 0.5, 1.0);
    const double hub_h = Uniform(rng, 0.1, 0.6);
    const double cells = 12.0 * std::min(1.0, 3.0 / n);  // box resolution within the vertex budget
    s.builder.SetPart(0);
    AddPrimitive(&s.builder, hub, Eigen::Vector3d(hub_r, hub_r, hub == 2 ? hub_r : hub_h), around, cells);
    const double tip_r = Uniform(rng, 1.2, 2.5) * arm_r;
    for (int k = 0; k < n; ++k) {
      const Eigen::Matrix3d rz = Eigen::AngleAxisd(2 * M_PI * k / n, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      // The arm's own z axis along +x: Ry(90 degrees).
      const Eigen::Matrix3d ry = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
      s.builder.SetPart(1);
      s.builder.SetTransform({rz * ry, rz * Eigen::Vector3d(hub_r * 0.8 + length / 2, 0, 0)});
      AddPrimitive(&s.builder, arm, Eigen::Vector3d(arm_r, arm_r, length / 2 + hub_r * 0.2), 16, cells);
      if (tip >= 0) {
        s.builder.SetPart(2);
        s.builder.SetTransform({rz * ry, rz * Eigen::Vector3d(hub_r * 0.8 + length, 0, 0)});
        AddPrimitive(&s.builder, tip, Eigen::Vector3d::Constant(tip_r), 16, cells);
      }
    }
    s.params = {{"layout", "radial"},
                {"arms", n},
                {"hub", kPrimitives[hub]},
                {"arm", kPrimitives[arm]},
                {"tip", tip < 0 ? "none" : kPrimitives[tip]},
                {"hub_radius", hub_r},
                {"arm_radius", arm_r},
                {"arm_length", length}};
    s.candidates = DihedralRotations(n);
    return s;
  }
  // Random: each part sticks out of a face of an earlier part's box.
  const int parts = UniformInt(rng, 2, 6);
  std::vector<Eigen::Vector3d> centre, extent;  // world bounding boxes of the parts so far
  nlohmann::json list = nlohmann::json::array();
  for (int k = 0; k < parts; ++k) {
    const int type = UniformInt(rng, 0, 3);
    Eigen::Vector3d half(Uniform(rng, 0.12, 0.5), 0, Uniform(rng, 0.12, 0.5));
    half.y() = type == 0 ? Uniform(rng, 0.12, 0.5) : half.x();
    if (type == 2) half.z() = Bernoulli(rng, 0.5) ? half.x() : half.z();
    if (k > 0) half *= Uniform(rng, 0.3, 0.8);
    Eigen::Matrix3d r = AxisRotation(rng);
    if (Bernoulli(rng, 0.25))
      r = Eigen::AngleAxisd(Uniform(rng, -0.8, 0.8),
                            Eigen::Vector3d(Normal(rng, 0, 1), Normal(rng, 0, 1), Normal(rng, 0, 1)).normalized())
              .toRotationMatrix() *
          r;
    const Eigen::Vector3d ext = (r.cwiseAbs() * half);
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    if (k > 0) {
      const int on = UniformInt(rng, 0, k - 1), axis = UniformInt(rng, 0, 2);
      const double side = Bernoulli(rng, 0.5) ? 1.0 : -1.0;
      c = centre[on];
      c(axis) += side * (extent[on](axis) + ext(axis) * Uniform(rng, -0.3, 0.6));
      for (int a = 0; a < 3; ++a)
        if (a != axis) c(a) += Uniform(rng, -0.6, 0.6) * extent[on](a);
    }
    centre.push_back(c);
    extent.push_back(ext);
    s.builder.SetPart(k);
    s.builder.SetTransform({r, c});
    AddPrimitive(&s.builder, type, half, 32);
    list.push_back(
        {{"type", kPrimitives[type]}, {"half", {half.x(), half.y(), half.z()}}, {"centre", {c.x(), c.y(), c.z()}}});
  }
  s.params = {{"layout", "random"}, {"parts", list}};
  return s;
}

Shape BuildTorus(Rng& rng) {
  Shape s;
  const double minor = Uniform(rng, 0.06, 0.45), squash = LogUniform(rng, 0.5, 2.0);
  const double exponent = Bernoulli(rng, 0.3) ? Uniform(rng, 0.3, 0.8) : 1.0;  // < 1: squarish tube
  const bool sector = Bernoulli(rng, 0.35);
  if (sector) {
    const double sweep = Uniform(rng, 0.6, 0.85) * 2 * M_PI;
    // Turned by -sweep / 2 so that the half turn about +x maps the arc onto itself.
    s.builder.SetTransform(
        {Eigen::AngleAxisd(-sweep / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), Eigen::Vector3d::Zero()});
    AddTorusSector(&s.builder, 1.0, minor, sweep, 24, 64);
    s.params = {{"kind", "arc"}, {"minor_radius", minor}, {"sweep_deg", sweep * 180 / M_PI}};
    s.closed = true;
    s.candidates = DihedralRotations(1);
    return s;
  }
  const int m = 32;
  Profile loop;
  for (int i = 0; i < m; ++i) {  // clockwise in (r, z): theta = -2 pi i / m
    const double t = -2 * M_PI * i / m, c = std::cos(t), sn = std::sin(t);
    const double pc = std::copysign(std::pow(std::abs(c), exponent), c),
                 ps = std::copysign(std::pow(std::abs(sn), exponent), sn);
    loop.emplace_back(1.0 + minor * pc, minor * squash * ps);
  }
  AddRingLoop(&s.builder, loop, 96);
  s.params = {{"kind", "ring"}, {"minor_radius", minor}, {"squash", squash}, {"exponent", exponent}};
  s.candidates = AxisRotations();
  s.revolution_segments = 96;
  return s;
}

Shape BuildFrame(Rng& rng) {
  Shape s;
  const int kind = UniformInt(rng, 0, 2);
  const double ratio = Uniform(rng, 0.45, 0.88), half_height = LogUniform(rng, 0.03, 0.45);
  Outline outer, inner;
  int fold = 1;
  if (kind == 0) {  // polygon frame with a polygon window
    fold = UniformInt(rng, 3, 8);
    const int per_edge = std::max(2, 48 / fold);
    outer = PolygonOutline(fold, 1.0, 1.0, per_edge);
    inner = PolygonOutline(fold, ratio, 1.0, per_edge);
  } else if (kind == 1) {  // nut or washer: polygon or circle outside, round hole
    fold = Bernoulli(rng, 0.5) ? 6 : 96;
    outer = fold == 6 ? PolygonOutline(6, 1.0, 1.0, 16) : CircleOutline(1.0, 96);
    inner = CircleOutline(ratio * (fold == 6 ? 0.8 : 1.0), 96);
  } else {  // square picture frame
    fold = 4;
    outer = SquareRayOutline(1.0, 64);
    inner = SquareRayOutline(ratio, 64);
  }
  AddAnnulus(&s.builder, outer, inner, half_height, 3);
  s.params = {{"kind", kind == 0   ? "polygon"
                       : kind == 1 ? "nut"
                                   : "square"},
              {"fold", fold},
              {"window_ratio", ratio},
              {"half_height", half_height}};
  if (fold == 96) s.revolution_segments = 96;  // a washer: round inside and out
  s.candidates = DihedralRotations(fold == 96 ? 4 : fold);
  const std::vector<Rigid3d> axis = AxisRotations();
  s.candidates.insert(s.candidates.end(), axis.begin(), axis.end());
  return s;
}

Shape BuildPlate(Rng& rng) {
  Shape s;
  const int cols = UniformInt(rng, 1, 4), rows = UniformInt(rng, 1, 3);
  const double cell = 2.0 / std::max(cols, rows), half_t = cell * std::max(cols, rows) * LogUniform(rng, 0.01, 0.06);
  const double hole_r = Uniform(rng, 0.15, 0.4) * cell;
  const double p_hole = Bernoulli(rng, 0.4) ? 1.0 : Uniform(rng, 0.3, 0.8);
  const int rays = 32;
  const Outline square = SquareRayOutline(cell / 2, rays);
  const Outline hole = CircleOutline(hole_r, rays, rays / 8), centre = CircleOutline(0.0, rays);
  int holes = 0;
  for (int i = 0; i < cols; ++i)
    for (int j = 0; j < rows; ++j) {
      const bool has_hole = Bernoulli(rng, p_hole);
      holes += has_hole;
      s.builder.SetTransform({Eigen::Matrix3d::Identity(),
                              Eigen::Vector3d((i - (cols - 1) / 2.0) * cell, (j - (rows - 1) / 2.0) * cell, 0)});
      AddAnnulus(&s.builder, square, has_hole ? hole : centre, half_t, cols * rows <= 6 ? 4 : 2, has_hole ? 2 : 0);
    }
  s.builder.SetTransform(Rigid3d());
  Outline rim;  // the plate's outline, counter-clockwise from +z, corners every cell-edge sample
  rim.sharp = true;
  const double hx = cols * cell / 2, hy = rows * cell / 2;
  const int per = 4;
  rim.corner_every = per;
  for (int e = 0; e < 4; ++e) {
    const Eigen::Vector2d corners[4] = {{hx, -hy}, {hx, hy}, {-hx, hy}, {-hx, -hy}};
    const Eigen::Vector2d a = corners[e], b = corners[(e + 1) % 4];
    for (int k = 0; k < per; ++k) rim.points.push_back(a + (b - a) * k / per);
  }
  AddOutlineWall(&s.builder, rim, half_t, -half_t, 2);
  s.params = {{"cols", cols},          {"rows", rows},  {"cell", cell}, {"half_thickness", half_t},
              {"hole_radius", hole_r}, {"holes", holes}};
  s.candidates = AxisRotations();
  return s;
}

Shape BuildVessel(Rng& rng) {
  Shape s;
  const int around = 64;
  const double height = Uniform(rng, 0.4, 1.6), wall = Uniform(rng, 0.025, 0.08), floor = Uniform(rng, 0.03, 0.12);
  const std::vector<double> knots = RandomKnots(rng, UniformInt(rng, 2, 5), 0.3, 0.7);
  const bool handle = Bernoulli(rng, 0.45);
  auto r_out = [&](double t) { return SmoothProfile(knots, t); };
  auto z = [&](double t) { return height * (t - 0.5); };
  const int n = 20;
  // Clockwise from the inner floor's centre: inner floor, inner wall up, rim, outer wall down, base.
  Profile inner_floor, wall_loop, base;
  const double t_floor = floor / height;
  for (int k = 0; k <= 3; ++k) inner_floor.emplace_back((r_out(t_floor) - wall) * k / 3.0, z(t_floor));
  for (int k = 0; k <= n; ++k) {
    const double t = t_floor + (1 - t_floor) * k / n;
    wall_loop.emplace_back(r_out(t) - wall, z(t));
  }
  for (int k = 1; k < 6; ++k) {  // a rounded rim
    const double a = M_PI * k / 6;
    wall_loop.emplace_back(r_out(1) - wall / 2 - wall / 2 * std::cos(a), z(1) + wall / 2 * std::sin(a));
  }
  for (int k = n; k >= 0; --k) wall_loop.emplace_back(r_out(static_cast<double>(k) / n), z(static_cast<double>(k) / n));
  for (int k = 0; k <= 3; ++k) base.emplace_back(r_out(0) * (3 - k) / 3.0, z(0));
  AddLathe(&s.builder, {inner_floor, wall_loop, base}, around);
  s.params = {{"height", height}, {"wall", wall}, {"floor", floor}, {"radius_knots", knots}, {"handle", handle}};
  if (handle) {
    const double major = Uniform(rng, 0.18, 0.35) * height, minor = Uniform(rng, 0.12, 0.25) * major;
    const double t_mid = Uniform(rng, 0.4, 0.6), wall_r = r_out(t_mid);
    const double reach = Uniform(rng, 0.0, 0.5) * major;  // handle centre beyond the wall
    const double half_sweep = std::acos(std::clamp(-(wall / 2 + reach) / major, -0.95, 0.95));
    // Torus about its own z, swept from -half_sweep: turned so its axis is the model's y.
    const Eigen::Matrix3d r = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix() *
                              Eigen::AngleAxisd(-half_sweep, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    s.builder.SetPart(1);
    s.builder.SetTransform({r, Eigen::Vector3d(wall_r + reach, 0, z(t_mid))});
    AddTorusSector(&s.builder, major, minor, 2 * half_sweep, 16, 40);
    s.params["handle_radius"] = major;
    s.params["handle_sweep_deg"] = 2 * half_sweep * 180 / M_PI;
  } else {
    s.revolution_segments = around;
  }
  s.candidates = AxisRotations();
  return s;
}

}  // namespace ppc::objects

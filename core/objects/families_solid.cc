// Solid families: superquadrics, extrusions of 2D outlines, lathe profiles and noise-displaced blobs.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/objects/families.h"
#include "core/objects/shapes.h"
#include "core/objects/symmetry.h"
#include "core/util/check.h"

namespace ppc::objects {

const std::vector<std::string>& FamilyNames() {
  static const std::vector<std::string> names = {"superquadric", "assembly", "extrusion", "lathe", "blob",
                                                 "torus",        "frame",    "plate",     "vessel"};
  return names;
}

Shape BuildFamily(const std::string& family, Rng& rng) {
  if (family == "superquadric") return BuildSuperquadric(rng);
  if (family == "assembly") return BuildAssembly(rng);
  if (family == "extrusion") return BuildExtrusion(rng);
  if (family == "lathe") return BuildLathe(rng);
  if (family == "blob") return BuildBlob(rng);
  if (family == "torus") return BuildTorus(rng);
  if (family == "frame") return BuildFrame(rng);
  if (family == "plate") return BuildPlate(rng);
  if (family == "vessel") return BuildVessel(rng);
  PPC_CHECK_MSG(false, "unknown object family '" << family << "'");
  return {};
}

double LogUniform(Rng& rng, double lo, double hi) { return std::exp(Uniform(rng, std::log(lo), std::log(hi))); }

std::vector<double> RandomKnots(Rng& rng, int knots, double lo, double hi) {
  std::vector<double> k(knots);
  for (double& x : k) x = Uniform(rng, lo, hi);
  return k;
}

double SmoothProfile(const std::vector<double>& knots, double t) {
  const int n = static_cast<int>(knots.size());
  const double x = std::clamp(t, 0.0, 1.0) * (n - 1);
  const int i = std::min(static_cast<int>(x), n - 2);
  const double u = x - i;
  auto k = [&](int j) { return knots[std::clamp(j, 0, n - 1)]; };
  const double p0 = k(i - 1), p1 = k(i), p2 = k(i + 1), p3 = k(i + 2);
  const double r = 0.5 * ((2 * p1) + (-p0 + p2) * u + (2 * p0 - 5 * p1 + 4 * p2 - p3) * u * u +
                          (-p0 + 3 * p1 - 3 * p2 + p3) * u * u * u);
  const double lo = *std::min_element(knots.begin(), knots.end());
  return std::max(r, lo / 2);
}

Shape BuildSuperquadric(Rng& rng) {
  Shape s;
  Eigen::Vector3d radii(1.0, Uniform(rng, 0.4, 1.0), Uniform(rng, 0.3, 1.5));
  const double round = Uniform(rng, 0, 1);
  if (round < 0.1)
    radii = Eigen::Vector3d::Ones();
  else if (round < 0.4)
    radii.y() = 1.0;
  const double e1 = LogUniform(rng, 0.15, 2.2), e2 = LogUniform(rng, 0.15, 2.2);
  const double taper = Bernoulli(rng, 0.25) ? Uniform(rng, -0.6, 0.6) : 0.0;
  AddSuperquadric(&s.builder, radii, e1, e2, taper, 48, 96);
  s.params = {{"radii", {radii.x(), radii.y(), radii.z()}}, {"e1", e1}, {"e2", e2}, {"taper", taper}};
  s.candidates = AxisRotations();
  return s;
}

namespace {

// A smooth star-shaped outline r(theta) = 1 + sum_k a_k cos(k m theta + phase_k), m-fold.
Outline FourierOutline(Rng& rng, int fold, bool mirror, int count, nlohmann::json* params) {
  const int harmonics = UniformInt(rng, 1, 3);
  std::vector<double> amp(harmonics), phase(harmonics);
  double budget = Uniform(rng, 0.1, 0.45);
  for (int k = 0; k < harmonics; ++k) {
    amp[k] = budget * Uniform(rng, 0.3, 1.0);
    budget -= amp[k];
    phase[k] = mirror ? 0.0 : Uniform(rng, 0, 2 * M_PI);
  }
  Outline o;
  for (int j = 0; j < count; ++j) {
    const double theta = 2 * M_PI * j / count;
    double r = 1.0;
    for (int k = 0; k < harmonics; ++k) r += amp[k] * std::cos((k + 1) * fold * theta + phase[k]);
    o.points.push_back(r * Eigen::Vector2d(std::cos(theta), std::sin(theta)));
  }
  (*params)["amplitudes"] = amp;
  (*params)["phases"] = phase;
  return o;
}

}  // namespace

Shape BuildExtrusion(Rng& rng) {
  Shape s;
  const int kind = UniformInt(rng, 0, 3);
  Outline outline;
  int fold = 1;
  nlohmann::json p;
  if (kind == 0) {
    fold = UniformInt(rng, 3, 12);
    outline = PolygonOutline(fold, 1.0, 1.0, std::max(2, 48 / fold));
    p = {{"outline", "polygon"}, {"corners", fold}};
  } else if (kind == 1) {
    fold = UniformInt(rng, 3, 9);
    const double inner = Uniform(rng, 0.35, 0.8);
    outline = PolygonOutline(fold, 1.0, inner, std::max(2, 24 / fold));
    p = {{"outline", "star"}, {"points", fold}, {"inner_ratio", inner}};
  } else if (kind == 2) {
    const int folds[5] = {1, 2, 3, 4, 6};
    fold = folds[UniformInt(rng, 0, 4)];
    const bool mirror = Bernoulli(rng, 0.5);
    p = {{"outline", "fourier"}, {"fold", fold}, {"mirror", mirror}};
    outline = FourierOutline(rng, fold, mirror, 96, &p);
  } else {
    const int corners = UniformInt(rng, 5, 14);
    outline.sharp = true;
    outline.corner_every = 3;
    std::vector<double> radii;
    for (int c = 0; c < corners; ++c) radii.push_back(Uniform(rng, 0.45, 1.0));
    for (int c = 0; c < corners; ++c) {
      const double a0 = 2 * M_PI * c / corners, a1 = 2 * M_PI * (c + 1) / corners;
      const Eigen::Vector2d u = radii[c] * Eigen::Vector2d(std::cos(a0), std::sin(a0));
      const Eigen::Vector2d v = radii[(c + 1) % corners] * Eigen::Vector2d(std::cos(a1), std::sin(a1));
      for (int k = 0; k < 3; ++k) outline.points.push_back(u + (v - u) * k / 3.0);
    }
    p = {{"outline", "jagged"}, {"corners", corners}, {"radii", radii}};
  }
  const double half_height = LogUniform(rng, 0.06, 0.9);
  const double taper = Bernoulli(rng, 0.25) ? Uniform(rng, -0.5, 0.5) : 0.0;
  const double twist = Bernoulli(rng, 0.2) ? Uniform(rng, -1.2, 1.2) : 0.0;
  AddExtrusion(&s.builder, outline, half_height, taper, twist, twist != 0 ? 16 : 8, 6);
  p["half_height"] = half_height;
  p["taper"] = taper;
  p["twist_rad"] = twist;
  s.params = p;
  s.candidates = DihedralRotations(fold);
  const std::vector<Rigid3d> axis = AxisRotations();
  s.candidates.insert(s.candidates.end(), axis.begin(), axis.end());
  return s;
}

Shape BuildLathe(Rng& rng) {
  Shape s;
  const int around = 80;
  const double height = Uniform(rng, 0.6, 2.2);
  const bool mirror = Bernoulli(rng, 0.25);
  std::vector<double> knots = RandomKnots(rng, UniformInt(rng, 3, 7), 0.12, 0.6);
  if (mirror)
    for (size_t i = 0; i < knots.size() / 2; ++i) knots[knots.size() - 1 - i] = knots[i];
  const bool closed_top = !mirror && Bernoulli(rng, 0.35);
  const bool closed_bottom = !mirror && Bernoulli(rng, 0.15);
  const int side_points = 40;
  // Radius at t (0 bottom, 1 top), rounded onto the axis at a closed end.
  auto radius = [&](double t) {
    double r = SmoothProfile(knots, t);
    const double dome = 0.2;
    if (closed_top && t > 1 - dome) r *= std::sqrt(std::max(0.0, 1 - std::pow((t - (1 - dome)) / dome, 2)));
    if (closed_bottom && t < dome) r *= std::sqrt(std::max(0.0, 1 - std::pow((dome - t) / dome, 2)));
    return r;
  };
  auto z = [&](double t) { return height * (t - 0.5); };
  std::vector<Profile> segments;
  auto cap = [&](double t, bool top) {  // from the axis out (top) or from the rim in (bottom)
    Profile c;
    for (int k = 0; k <= 5; ++k) c.emplace_back(radius(t) * (top ? k : 5 - k) / 5.0, z(t));
    return c;
  };
  if (!closed_top) segments.push_back(cap(1.0, true));
  Profile side;
  for (int k = 0; k <= side_points; ++k) {
    const double t = 1.0 - static_cast<double>(k) / side_points;
    side.emplace_back(radius(t), z(t));
  }
  segments.push_back(side);
  if (!closed_bottom) segments.push_back(cap(0.0, false));
  AddLathe(&s.builder, segments, around);
  s.params = {{"height", height},
              {"radius_knots", knots},
              {"mirror", mirror},
              {"closed_top", closed_top},
              {"closed_bottom", closed_bottom}};
  s.candidates = AxisRotations();
  s.revolution_segments = around;
  return s;
}

Shape BuildBlob(Rng& rng) {
  Shape s;
  const int waves = UniformInt(rng, 3, 9);
  std::vector<Eigen::Vector3d> dirs;
  std::vector<double> freq, amp, phase;
  double budget = Uniform(rng, 0.15, 0.5);
  for (int k = 0; k < waves; ++k) {
    Eigen::Vector3d d(Normal(rng, 0, 1), Normal(rng, 0, 1), Normal(rng, 0, 1));
    dirs.push_back(d.normalized());
    freq.push_back(Uniform(rng, 1.0, 5.0));
    amp.push_back(budget * Uniform(rng, 0.2, 0.6));
    budget -= amp.back();
    phase.push_back(Uniform(rng, 0, 2 * M_PI));
  }
  const Eigen::Vector3d scale(1.0, Uniform(rng, 0.5, 1.0), Uniform(rng, 0.4, 1.2));
  AddRadialBlob(
      &s.builder, 4,
      [&](const Eigen::Vector3d& p) {
        double r = 1.0;
        for (int k = 0; k < waves; ++k) r += amp[k] * std::sin(freq[k] * dirs[k].dot(p) + phase[k]);
        return r;
      },
      scale);
  s.params = {
      {"waves", waves}, {"frequencies", freq}, {"amplitudes", amp}, {"scale", {scale.x(), scale.y(), scale.z()}}};
  return s;
}

}  // namespace ppc::objects

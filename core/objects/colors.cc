#include "core/objects/colors.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/objects/mesh_builder.h"
#include "core/util/check.h"

namespace ppc::objects {
namespace {

Eigen::Vector3f Hsv(double h, double s, double v) {
  const double c = v * s, hp = std::fmod(h, 1.0) * 6.0, x = c * (1 - std::abs(std::fmod(hp, 2.0) - 1));
  Eigen::Vector3d rgb;
  if (hp < 1)
    rgb = {c, x, 0};
  else if (hp < 2)
    rgb = {x, c, 0};
  else if (hp < 3)
    rgb = {0, c, x};
  else if (hp < 4)
    rgb = {0, x, c};
  else if (hp < 5)
    rgb = {x, 0, c};
  else
    rgb = {c, 0, x};
  return (rgb.array() + (v - c)).cast<float>();
}

// A random albedo: any hue, greys now and then, never so dark it merges with the black background.
Eigen::Vector3f RandomColor(Rng& rng) {
  const double s = Bernoulli(rng, 0.15) ? 0.0 : Uniform(rng, 0.15, 1.0);
  return Hsv(Uniform(rng, 0, 1), s, Uniform(rng, 0.25, 1.0));
}

nlohmann::json ColorJson(const Eigen::Vector3f& c) {
  return {std::round(c.x() * 1000) / 1000, std::round(c.y() * 1000) / 1000, std::round(c.z() * 1000) / 1000};
}

Eigen::Vector3d RandomDirection(Rng& rng) {
  Eigen::Vector3d d(Normal(rng, 0, 1), Normal(rng, 0, 1), Normal(rng, 0, 1));
  return d.norm() > 1e-9 ? Eigen::Vector3d(d.normalized()) : Eigen::Vector3d::UnitZ();
}

double Fraction(double x) { return x - std::floor(x); }

}  // namespace

const std::vector<std::string>& PatternNames() {
  static const std::vector<std::string> names = {"uniform", "parts",   "bands", "gradient", "two_tone",
                                                 "stripes", "checker", "spots", "noise"};
  return names;
}

nlohmann::json PaintMesh(Rng& rng, const std::vector<int>& parts, const std::string& pattern, Mesh* mesh) {
  const int n = mesh->NumVertices();
  PPC_CHECK_EQ(static_cast<int>(parts.size()), n);
  std::string name = pattern;
  if (name.empty()) {
    // Weights: a third plain or z-only (symmetric objects keep their symmetries), the rest textured.
    const double w[9] = {0.16, 0.10, 0.10, 0.05, 0.09, 0.11, 0.12, 0.12, 0.15};
    double u = Uniform(rng, 0, 1);
    int k = 0;
    while (k < 8 && u >= w[k]) u -= w[k++];
    name = PatternNames()[k];
  }
  PPC_CHECK_MSG(std::find(PatternNames().begin(), PatternNames().end(), name) != PatternNames().end(),
                "unknown colour pattern '" << name << "'");
  const Eigen::Vector3d lo = mesh->vertices.rowwise().minCoeff().cast<double>();
  const Eigen::Vector3d hi = mesh->vertices.rowwise().maxCoeff().cast<double>();
  const double size = std::max((hi - lo).norm(), 1e-9);
  auto pos = [&](int i) { return Eigen::Vector3d(mesh->vertices.col(i).cast<double>() / size); };
  const Eigen::Vector3f a = RandomColor(rng), b = RandomColor(rng), c = RandomColor(rng);
  nlohmann::json rec = {{"pattern", name}, {"colors", {ColorJson(a), ColorJson(b)}}};
  if (name == "uniform") {
    rec["colors"] = {ColorJson(a)};
    for (int i = 0; i < n; ++i) mesh->colors.col(i) = a;
  } else if (name == "parts") {
    const int roles = *std::max_element(parts.begin(), parts.end()) + 1;
    std::vector<Eigen::Vector3f> palette = {a, b, c};
    while (static_cast<int>(palette.size()) < roles) palette.push_back(RandomColor(rng));
    rec["colors"] = nlohmann::json::array();
    for (int r = 0; r < roles; ++r) rec["colors"].push_back(ColorJson(palette[r]));
    for (int i = 0; i < n; ++i) mesh->colors.col(i) = palette[parts[i]];
  } else if (name == "bands" || name == "stripes") {
    const Eigen::Vector3d d = name == "bands" ? Eigen::Vector3d::UnitZ() : RandomDirection(rng);
    const double period = Uniform(rng, 0.05, 0.3), duty = Uniform(rng, 0.2, 0.8), phase = Uniform(rng, 0, 1);
    rec["period"] = period;
    rec["duty"] = duty;
    for (int i = 0; i < n; ++i) mesh->colors.col(i) = Fraction(pos(i).dot(d) / period + phase) < duty ? a : b;
  } else if (name == "gradient") {
    const double lo_z = lo.z() / size, span = std::max((hi.z() - lo.z()) / size, 1e-9);
    for (int i = 0; i < n; ++i) {
      const float t = static_cast<float>(std::clamp((pos(i).z() - lo_z) / span, 0.0, 1.0));
      mesh->colors.col(i) = (1 - t) * a + t * b;
    }
  } else if (name == "two_tone") {
    const Eigen::Vector3d d = RandomDirection(rng);
    const Eigen::Vector3d mid = (lo + hi) / (2 * size);
    const double offset = Uniform(rng, -0.2, 0.2);
    for (int i = 0; i < n; ++i) mesh->colors.col(i) = (pos(i) - mid).dot(d) < offset ? a : b;
  } else if (name == "checker") {
    const Eigen::Quaterniond q(Normal(rng, 0, 1), Normal(rng, 0, 1), Normal(rng, 0, 1), Normal(rng, 0, 1));
    const Eigen::Matrix3d frame = q.normalized().toRotationMatrix();
    const double cell = Uniform(rng, 0.06, 0.25);
    rec["cell"] = cell;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d p = frame * pos(i) / cell;
      const long long parity = static_cast<long long>(std::floor(p.x()) + std::floor(p.y()) + std::floor(p.z()));
      mesh->colors.col(i) = parity % 2 == 0 ? a : b;
    }
  } else if (name == "spots") {
    const int count = UniformInt(rng, 4, 40);
    const double radius = Uniform(rng, 0.03, 0.12);
    rec["spots"] = count;
    rec["radius"] = radius;
    std::vector<Eigen::Vector3d> centres;
    for (int k = 0; k < count; ++k) centres.push_back(pos(UniformInt(rng, 0, n - 1)));
    for (int i = 0; i < n; ++i) {
      int hit = -1;
      for (int k = 0; k < count && hit < 0; ++k) hit = (pos(i) - centres[k]).norm() < radius ? k : -1;
      mesh->colors.col(i) = hit < 0 ? a : (hit % 2 ? c : b);
    }
  } else {  // noise
    const int waves = UniformInt(rng, 3, 8);
    std::vector<Eigen::Vector3d> dirs;
    std::vector<double> freq, phase;
    for (int k = 0; k < waves; ++k) {
      dirs.push_back(RandomDirection(rng));
      freq.push_back(2 * M_PI * Uniform(rng, 1.5, 10.0));
      phase.push_back(Uniform(rng, 0, 2 * M_PI));
    }
    const double sharpness = Uniform(rng, 0.5, 4.0);
    const bool three = Bernoulli(rng, 0.5);
    rec["waves"] = waves;
    rec["sharpness"] = sharpness;
    if (three) rec["colors"].push_back(ColorJson(c));
    for (int i = 0; i < n; ++i) {
      double s = 0;
      for (int k = 0; k < waves; ++k) s += std::sin(freq[k] * dirs[k].dot(pos(i)) + phase[k]);
      const float t = static_cast<float>(0.5 + 0.5 * std::tanh(sharpness * s / std::sqrt(waves)));
      mesh->colors.col(i) = three ? (t < 0.5f ? (1 - 2 * t) * a + 2 * t * b : (2 - 2 * t) * b + (2 * t - 1) * c)
                                  : Eigen::Vector3f((1 - t) * a + t * b);
    }
  }
  QuantizeColors(mesh);
  return rec;
}

}  // namespace ppc::objects

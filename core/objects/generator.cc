#include "core/objects/generator.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/objects/colors.h"
#include "core/objects/families.h"
#include "core/objects/measure.h"
#include "core/objects/symmetry.h"
#include "core/util/check.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "core/util/progress.h"
#include "core/util/rng.h"

namespace ppc::objects {

void ObjectSetOptions::Check() const {
  PPC_CHECK_MSG(count >= 1, "--count must be at least 1, got " << count);
  PPC_CHECK_MSG(first_id >= 1 && first_id + static_cast<int64_t>(count) - 1 <= 999999,
                "--first-id " << first_id << " with --count " << count << " leaves obj_id 1..999999");
  PPC_CHECK_MSG(0 < min_diameter_mm && min_diameter_mm <= max_diameter_mm,
                "diameters must satisfy 0 < min <= max, got " << min_diameter_mm << " and " << max_diameter_mm);
  for (const std::string& f : families)
    PPC_CHECK_MSG(std::find(FamilyNames().begin(), FamilyNames().end(), f) != FamilyNames().end(),
                  "unknown family '" << f << "' (known: " << fmt::format("{}", fmt::join(FamilyNames(), ", ")) << ")");
  PPC_CHECK_MSG(
      pattern.empty() || std::find(PatternNames().begin(), PatternNames().end(), pattern) != PatternNames().end(),
      "unknown colour pattern '" << pattern << "' (known: " << fmt::format("{}", fmt::join(PatternNames(), ", "))
                                 << ")");
}

namespace {

nlohmann::json RotationJson(const Eigen::Matrix3d& r) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({r(i, 0), r(i, 1), r(i, 2)});
  return rows;
}

}  // namespace

GeneratedObject GenerateObject(const ObjectSetOptions& options, int obj_id) {
  options.Check();
  Rng rng(DeriveSeed(options.seed, static_cast<uint64_t>(obj_id), HashString("ppc_objects")));
  const std::vector<std::string>& families = options.families.empty() ? FamilyNames() : options.families;
  const std::string family = families[UniformInt(rng, 0, static_cast<int>(families.size()) - 1)];
  Shape shape = BuildFamily(family, rng);
  std::vector<int> parts;
  GeneratedObject out;
  out.closed = shape.closed;
  Mesh& mesh = out.mesh;
  mesh = shape.builder.Build(&parts);
  // Scale to a log-uniform diameter (scaling keeps every symmetry about the origin).
  const double lo = options.min_diameter_mm, hi = options.max_diameter_mm;
  const double target = lo == hi ? lo : LogUniform(rng, lo * (1 + 1e-6), hi * (1 - 1e-6));
  const double scale = target / FastDiameter(mesh);
  mesh.vertices = (mesh.vertices.cast<double>() * scale).cast<float>();
  const nlohmann::json color = PaintMesh(rng, parts, options.pattern, &mesh);
  // Symmetries: the candidates the final mesh (geometry, normals, colours) really has.
  const double tol = 1e-4 * target;
  ObjectInfo& info = out.info;
  info.obj_id = obj_id;
  if (shape.revolution_segments > 0) {
    const Rigid3d step(
        Eigen::AngleAxisd(2 * M_PI / shape.revolution_segments, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
        Eigen::Vector3d::Zero());
    if (CheckSymmetry(mesh, step, tol).unmatched == 0) info.symmetries_continuous.push_back({});
  }
  for (Rigid3d s : KeepSymmetries(mesh, shape.candidates, tol)) {
    // Entries within 1e-12 of 0 or +-1 written as such (AngleAxis leaves 1e-16 residues).
    for (double& x : s.rotation.reshaped()) {
      for (const double exact : {-1.0, 0.0, 1.0}) x = std::abs(x - exact) < 1e-12 ? exact : x;
    }
    if (info.symmetries_continuous.empty() || !IsRotationAboutZ(s)) info.symmetries_discrete.push_back(s);
  }
  if (!info.IsSymmetric()) {  // no symmetry centre to keep: centre the bounding box
    const Eigen::Vector3f centre = 0.5f * (mesh.vertices.rowwise().minCoeff() + mesh.vertices.rowwise().maxCoeff());
    mesh.vertices.colwise() -= centre;
  }
  info.diameter_mm = FastDiameter(mesh);
  BoundingBox(mesh, &info.min_mm, &info.size_mm);
  nlohmann::json syms = nlohmann::json::array();
  for (const Rigid3d& s : info.symmetries_discrete) syms.push_back(RotationJson(s.rotation));
  out.record = {{"family", family},
                {"params", shape.params},
                {"color", color},
                {"diameter_mm", info.diameter_mm},
                {"vertices", mesh.NumVertices()},
                {"faces", mesh.NumFaces()},
                {"closed", shape.closed},
                {"symmetries_discrete", info.symmetries_discrete.size()},
                {"symmetry_continuous", !info.symmetries_continuous.empty()}};
  if (!info.symmetries_continuous.empty()) out.record["segments_around"] = shape.revolution_segments;
  return out;
}

ObjectSetStats WriteObjectSet(const ObjectSetOptions& options, const std::string& out_dir) {
  options.Check();
  namespace fs = std::filesystem;
  const fs::path final_dir = fs::path(out_dir) / "models";
  if (fs::exists(final_dir) && !options.overwrite) {
    throw IoError(final_dir.string() + " exists; remove it, choose another --out, or pass --overwrite");
  }
  const fs::path tmp_dir = TempPathFor(final_dir.string());
  fs::remove_all(tmp_dir);
  EnsureDirectory(tmp_dir.string());
  ObjectSetStats stats;
  const double start = NowSeconds();
  ModelsInfo models_info;
  nlohmann::ordered_json objects = nlohmann::ordered_json::object();  // in id order
  Progress progress("objects", options.count);
  try {
    for (int k = 0; k < options.count; ++k) {
      const int obj_id = options.first_id + k;
      const GeneratedObject o = GenerateObject(options, obj_id);
      WritePly(o.mesh, (tmp_dir / fmt::format("obj_{:06d}.ply", obj_id)).string());
      models_info[obj_id] = o.info;
      objects[std::to_string(obj_id)] = o.record;
      ++stats.objects;
      ++stats.per_family[o.record["family"].get<std::string>()];
      stats.with_discrete += !o.info.symmetries_discrete.empty();
      stats.with_continuous += !o.info.symmetries_continuous.empty();
      stats.min_faces = k == 0 ? o.mesh.NumFaces() : std::min(stats.min_faces, o.mesh.NumFaces());
      stats.max_faces = std::max(stats.max_faces, o.mesh.NumFaces());
      progress.Add();
    }
    WriteModelsInfo(models_info, (tmp_dir / "models_info.json").string());
    nlohmann::ordered_json meta = {{"generator", "ppc_datagen objects"},
                                   {"seed", options.seed},
                                   {"first_id", options.first_id},
                                   {"count", options.count},
                                   {"families", options.families.empty() ? FamilyNames() : options.families},
                                   {"pattern", options.pattern.empty() ? "drawn" : options.pattern},
                                   {"min_diameter_mm", options.min_diameter_mm},
                                   {"max_diameter_mm", options.max_diameter_mm},
                                   {"objects", objects}};
    WriteFileAtomic((tmp_dir / "objects.json").string(), meta.dump(1) + "\n");
    if (fs::exists(final_dir)) {
      const fs::path old = TempPathFor(final_dir.string() + ".old");
      fs::rename(final_dir, old);
      fs::rename(tmp_dir, final_dir);
      fs::remove_all(old);
    } else {
      fs::rename(tmp_dir, final_dir);
    }
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(tmp_dir, ignored);
    throw;
  }
  progress.Finish();
  stats.seconds = NowSeconds() - start;
  return stats;
}

}  // namespace ppc::objects

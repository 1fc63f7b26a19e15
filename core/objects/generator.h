// A seeded generator of procedural objects for pretraining the generic critic (issue 13): shapes
// from core/objects/families.h, colours from core/objects/colors.h, sizes log-uniform in
// [min_diameter_mm, max_diameter_mm], symmetries found on the final mesh (core/objects/symmetry.h)
// and declared as BOP does. Object `obj_id` depends only on (seed, obj_id, families): the same
// arguments give the same bytes, and a longer run extends a shorter one.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/io/bop/models_info.h"
#include "core/io/mesh.h"

namespace ppc::objects {

struct ObjectSetOptions {
  uint64_t seed = 7;
  int count = 1000;                   // objects to write
  int first_id = 1;                   // obj_id of the first object (BOP ids start at 1)
  std::vector<std::string> families;  // FamilyNames() subset; empty: all
  std::string pattern;                // force one colour pattern (PatternNames()); empty: drawn
  double min_diameter_mm = 40.0;
  double max_diameter_mm = 400.0;
  bool overwrite = false;  // replace an existing DIR/models
  void Check() const;
};

struct GeneratedObject {
  Mesh mesh;              // mm, colours k / 255 (equal to the PLY read back)
  ObjectInfo info;        // diameter (Mesh::ComputeDiameter), bounding box, symmetries
  nlohmann::json record;  // family, parameters, colour pattern: one entry of objects.json
  bool closed = true;     // geometrically closed: SignedVolume is the enclosed volume
};

// Generates object `obj_id` (one of first_id .. first_id + count - 1 or any other id).
GeneratedObject GenerateObject(const ObjectSetOptions& options, int obj_id);

struct ObjectSetStats {
  int objects = 0;
  std::map<std::string, int> per_family;
  int with_discrete = 0, with_continuous = 0;
  int min_faces = 0, max_faces = 0;
  double seconds = 0;
};

// Writes out_dir/models/{obj_%06d.ply, models_info.json, objects.json}: built in a temporary sibling
// folder and renamed into place, so a reader never sees a partial models/ folder. IoError if
// out_dir/models exists and `overwrite` is off. Progress on stderr.
ObjectSetStats WriteObjectSet(const ObjectSetOptions& options, const std::string& out_dir);

}  // namespace ppc::objects

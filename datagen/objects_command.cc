#include "datagen/objects_command.h"

#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "core/cli/cli_app.h"
#include "core/io/bop/object_pool.h"
#include "core/io/image.h"
#include "core/objects/colors.h"
#include "core/objects/families.h"
#include "core/util/check.h"

namespace ppc {

void ObjectsMontageCommandOptions::Check() const {
  PPC_CHECK_MSG(!models.empty(), "--models is required");
  PPC_CHECK_MSG(!out.empty(), "--out is required");
  montage.Check();
}

int RunObjects(const objects::ObjectSetOptions& options, const std::string& out_dir) {
  const objects::ObjectSetStats s = objects::WriteObjectSet(options, out_dir);
  std::string families;
  for (const auto& [name, n] : s.per_family) families += fmt::format("{}{} {}", families.empty() ? "" : ", ", n, name);
  std::cout << fmt::format(
                   "ppc_datagen objects: {} objects (ids {}-{}; {}), {} with discrete and {} with continuous "
                   "symmetries, {}-{} faces; {:.1f} s; out {}/models",
                   s.objects, options.first_id, options.first_id + s.objects - 1, families, s.with_discrete,
                   s.with_continuous, s.min_faces, s.max_faces, s.seconds, out_dir)
            << std::endl;
  return 0;
}

int RunObjectsMontage(const ObjectsMontageCommandOptions& options) {
  options.Check();
  const std::vector<int> ids = ReadObjectPool(options.obj, options.models + "/models_info.json");
  std::vector<Mesh> meshes;
  std::vector<std::string> labels;
  for (const int id : ids) {
    meshes.push_back(LoadMesh(fmt::format("{}/obj_{:06d}.ply", options.models, id)));
    labels.push_back(std::to_string(id));
  }
  WriteImage(objects::RenderMontage(meshes, labels, options.montage), options.out);
  std::cout << fmt::format("ppc_datagen objects-montage: {} objects x {} poses -> {}", ids.size(),
                           options.montage.poses, options.out)
            << std::endl;
  return 0;
}

void SetupObjectsCommands(CLI::App& app) {
  auto gen = std::make_shared<objects::ObjectSetOptions>();
  auto out_dir = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("objects",
                                     "procedural objects (shape families, colour patterns, symmetries) "
                                     "as a BOP models/ folder: DIR/models/{obj_*.ply, models_info.json, objects.json}");
  sub->add_option("--out", *out_dir, "output folder (gets models/)")->required();
  sub->add_option("--count", gen->count, "number of objects");
  sub->add_option("--seed", gen->seed, "base seed (object k depends only on seed, id and families)");
  sub->add_option("--first-id", gen->first_id, "obj_id of the first object");
  sub->add_option("--families", gen->families,
                  fmt::format("families to draw from, comma separated (default all: {})",
                              fmt::join(objects::FamilyNames(), ",")))
      ->delimiter(',');
  sub->add_option(
      "--pattern", gen->pattern,
      fmt::format("force one colour pattern ({}); default: drawn per object", fmt::join(objects::PatternNames(), ",")));
  sub->add_option("--min-diameter", gen->min_diameter_mm, "smallest diameter, mm");
  sub->add_option("--max-diameter", gen->max_diameter_mm, "largest diameter, mm");
  sub->add_flag("--overwrite", gen->overwrite, "replace an existing DIR/models");
  sub->callback([gen, out_dir]() {
    CheckCommandLine(*gen);
    RunObjects(*gen, *out_dir);
  });

  auto mo = std::make_shared<ObjectsMontageCommandOptions>();
  CLI::App* m = app.add_subcommand("objects-montage", "render a grid of a models folder's objects to a PNG");
  m->add_option("--models", mo->models, "BOP models/ folder")->required();
  m->add_option("--obj", mo->obj, "object pool: ids and ranges (\"1-48\", \"1,4,7\") or all");
  m->add_option("--out", mo->out, "PNG file")->required();
  m->add_option("--cell", mo->montage.cell_px, "cell size, pixels");
  m->add_option("--cols", mo->montage.cols, "cells per row");
  m->add_option("--poses", mo->montage.poses, "poses per object (a 3/4 view, then random ones)");
  m->add_option("--seed", mo->montage.seed, "seed of the random views");
  m->callback([mo]() {
    CheckCommandLine(*mo);
    RunObjectsMontage(*mo);
  });
}

}  // namespace ppc

// `ppc_datagen objects` (procedural objects as a BOP models/ folder, core/objects/generator.h) and
// `ppc_datagen objects-montage` (a contact sheet of a models folder's objects, core/objects/montage.h).
// docs/objects.md describes both.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "core/objects/generator.h"
#include "core/objects/montage.h"

namespace ppc {

struct ObjectsMontageCommandOptions {
  std::string models;       // a BOP models/ folder (models_info.json, obj_%06d.ply)
  std::string obj = "all";  // object pool (core/io/bop/object_pool.h)
  std::string out;          // PNG
  objects::MontageOptions montage;
  void Check() const;
};

// Adds both subcommands to `app`; each runs from its callback and prints a one-line summary.
void SetupObjectsCommands(CLI::App& app);

int RunObjects(const objects::ObjectSetOptions& options, const std::string& out_dir);
int RunObjectsMontage(const ObjectsMontageCommandOptions& options);

}  // namespace ppc

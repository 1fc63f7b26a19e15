#include "core/model/critic_files.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "core/util/errors.h"
#include "core/util/logging.h"

namespace ppc {
namespace fs = std::filesystem;

std::string FindCriticCheckpoint(const std::string& dir) {
  if (!fs::is_directory(dir))
    throw IoError("no critic folder " + dir + "; is --critics the folder of obj_XXXXXX/ ppc_train outputs?");
  for (const char* name : {"critic.pt", "final.pt", "last.pt"}) {
    if (fs::is_regular_file(fs::path(dir) / name)) return (fs::path(dir) / name).string();
  }
  for (const fs::path& sub : {fs::path(dir) / "checkpoints", fs::path(dir)}) {
    if (!fs::is_directory(sub)) continue;
    std::vector<std::string> found;
    for (const auto& e : fs::directory_iterator(sub)) {
      if (e.is_regular_file() && e.path().extension() == ".pt") found.push_back(e.path().string());
    }
    if (found.empty()) continue;
    const std::string path = *std::max_element(found.begin(), found.end());
    // ppc_train writes critic.pt when its schedule ends: a run folder without one was stopped (or is
    // still running), and what is used is a state from the middle of its schedule.
    PPC_LOG_WARN(
        "{} has no critic.pt: its training did not finish (stopped, or still running; --resume continues "
        "it); using {}, the state after its last finished epoch",
        dir, path);
    return path;
  }
  throw IoError("no critic checkpoint (*.pt) in " + dir + " or " + dir + "/checkpoints; did ppc_train finish?");
}

std::string ShippedCriticsDir() {
  const char* env = std::getenv("PPC_CRITICS_DIR");
  if (env && *env) return env;
  return PPC_SHIPPED_CRITICS_DIR;
}

std::string ShippedCriticPath(const std::string& name) {
  const fs::path dir = fs::path(ShippedCriticsDir()) / name;
  for (const fs::path& p : {dir / "critic.pt", dir / "checkpoints" / "last.pt"}) {
    if (fs::is_regular_file(p)) return p.string();
  }
  throw IoError("the shipped critic '" + name + "' is not in " + dir.string() +
                " (no critic.pt, no checkpoints/last.pt)" +
                (name == kGenericCritic ? "; tools/pretrain_generic.sh makes it, or give a checkpoint path" : "") +
                " (PPC_CRITICS_DIR sets the folder)");
}

std::string ResolveCriticCheckpoint(const std::string& arg) {
  if (arg == kGenericCritic) return ShippedCriticPath(arg);
  if (fs::is_regular_file(arg)) return arg;
  if (fs::is_directory(arg)) return FindCriticCheckpoint(arg);
  throw IoError("critic '" + arg + "' is neither '" + kGenericCritic +
                "' (the shipped critic), a checkpoint file nor a ppc_train output folder");
}

}  // namespace ppc

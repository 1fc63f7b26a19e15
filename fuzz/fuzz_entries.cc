#include "fuzz/fuzz_entries.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "core/io/bop/camera.h"
#include "core/io/bop/models_info.h"
#include "core/io/bop/results_csv.h"
#include "core/io/bop/scene.h"
#include "core/io/bop/targets.h"
#include "core/io/mesh.h"
#include "core/util/config.h"
#include "core/util/errors.h"
#include "eval/eval_config.h"

namespace ppc::fuzz {
namespace {

// One folder per process for the input files, removed at exit. (A pointer that is never freed, so
// that it outlives the static destructors that run before the atexit handler.)
const std::string& WorkDir() {
  static const std::string* dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    auto* d = new std::string(std::string(tmp && *tmp ? tmp : "/tmp") + "/ppc_fuzz." + std::to_string(getpid()));
    std::filesystem::create_directories(*d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(*dir, ec);
    });
    return d;
  }();
  return *dir;
}

void WriteInput(const std::string& path, const char* data, size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();  // the fuzzing machine itself failed, not the reader
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  if (std::fclose(f) != 0) std::abort();
}

std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

// The readers as ppc_eval, ppc_train and ppc_datagen call them (scene files of scene 1).
void ReadSceneGtFile(const std::string& path, const std::string&) { ReadSceneGt(path, 1); }
void ReadSceneGtInfoFile(const std::string& path, const std::string&) { ReadSceneGtInfo(path, 1); }
void ReadSceneCameraFile(const std::string& path, const std::string&) { ReadSceneCamera(path, 1); }
void ReadCameraFile(const std::string& path, const std::string&) { ReadDatasetCamera(path); }
void ReadModelsInfoFile(const std::string& path, const std::string&) { ReadModelsInfo(path); }
void ReadTargetsFile(const std::string& path, const std::string&) { ReadTargets(path); }
void ReadResultsFile(const std::string& path, const std::string&) { ReadResultsCsv(path); }
void LoadMeshFile(const std::string& path, const std::string&) {
  const Mesh mesh = LoadMesh(path);
  (void)mesh.ComputeDiameter();  // what the BOP dataset reader does next with a model
}
void LoadConfigFile(const std::string& path, const std::string& overrides) {
  (void)LoadOptions<EvalConfig>(path, SplitLines(overrides));
}

}  // namespace

const std::vector<FuzzTarget>& Targets() {
  static const std::vector<FuzzTarget> targets = {
      {"bop_scene_gt", ".json", ReadSceneGtFile},         {"bop_scene_gt_info", ".json", ReadSceneGtInfoFile},
      {"bop_scene_camera", ".json", ReadSceneCameraFile}, {"bop_camera", ".json", ReadCameraFile},
      {"bop_models_info", ".json", ReadModelsInfoFile},   {"bop_targets", ".json", ReadTargetsFile},
      {"results_csv", ".csv", ReadResultsFile},           {"ply_mesh", ".ply", LoadMeshFile},
      {"yaml_config", ".yaml", LoadConfigFile},
  };
  return targets;
}

const FuzzTarget* FindTarget(const std::string& name) {
  for (const FuzzTarget& t : Targets()) {
    if (name == t.name) return &t;
  }
  return nullptr;
}

bool RunOne(const FuzzTarget& target, const uint8_t* data, size_t size) {
  const char* bytes = reinterpret_cast<const char*>(data);
  size_t file_size = size;
  std::string overrides;
  if (std::string(target.name) == "yaml_config") {
    const std::string all(bytes, size);
    const size_t nul = all.find('\0');
    if (nul != std::string::npos) {
      file_size = nul;
      overrides = all.substr(nul + 1);
    }
  }
  const std::string path = WorkDir() + "/input" + target.extension;
  WriteInput(path, bytes, file_size);
  try {
    target.read(path, overrides);
    return true;
  } catch (const IoError&) {
    return false;
  } catch (const ConfigError&) {
    return false;
  }
}

}  // namespace ppc::fuzz

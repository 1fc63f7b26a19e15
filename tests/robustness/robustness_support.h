// Support of the robustness catalogue (tests/robustness): malformed inputs that each test writes
// itself, and the check that each one fails with the exit code and the key words it should.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace ppc::testing {

// One malformed input: `run` feeds it to a reader (in process) and must throw; the exception must
// map to `exit_code` (ExitCodeOf: 1 runtime error, 2 usage error) and its message hold every one
// of `words`.
struct BadInput {
  std::string name;
  int exit_code;
  std::vector<std::string> words;
  std::function<void()> run;
};

// Checks every case (one Catch2 section per case, named by it) and returns how many there were.
int CheckCatalogue(const std::vector<BadInput>& cases);

// A small BOP dataset at `root`: models/obj_00000{1,2}.ply (tetrahedra, 100 mm), models_info.json,
// camera.json (640 x 480), test/000001 with `images` black 640 x 480 PNG images (im_id 0, 1, ...),
// one instance of object 1 in each (object 2 has none), with its mask_visib, scene_camera, scene_gt
// and scene_gt_info.
void MakeTinyDataset(const std::string& root, int images = 2);

// Writes `bytes` to `path` as they are (no temporary: a test input).
void WriteBytes(const std::string& path, const std::string& bytes);

// What running an executable of the build gave.
struct ExeRun {
  int exit_code = -1;
  std::string out, err;  // standard output and standard error
};

// Runs PPC_BINARY_DIR/`exe` (e.g. "eval/ppc_eval") with `args` (shell words) in `dir`.
ExeRun RunExe(const std::string& exe, const std::string& args, const std::string& dir);

}  // namespace ppc::testing

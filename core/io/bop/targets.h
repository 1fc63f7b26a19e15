// Frame selections: image lists ("scene_id im_id" per line) and BOP test_targets_bop19.json-style
// target files ([{"scene_id": s, "im_id": i, "obj_id": o, "inst_count": n}, ...]).
#pragma once

#include <string>
#include <vector>

namespace ppc {

struct FrameId {
  int scene_id = 0;
  int im_id = 0;
  bool operator<(const FrameId& o) const { return scene_id != o.scene_id ? scene_id < o.scene_id : im_id < o.im_id; }
  bool operator==(const FrameId& o) const { return scene_id == o.scene_id && im_id == o.im_id; }
};

// Reads an image list: one "scene_id im_id" pair per line (whitespace separated); blank lines and
// lines starting with '#' are skipped. IoError naming the file, the line and the field otherwise.
std::vector<FrameId> ReadImageList(const std::string& path);
// Writes an image list (atomic).
void WriteImageList(const std::vector<FrameId>& frames, const std::string& path);

// One target: `inst_count` instances of `obj_id` are to be localised in the frame.
struct Target {
  int scene_id = 0;
  int im_id = 0;
  int obj_id = 0;
  int inst_count = 0;
};

// Reads a targets file. IoError naming the file, the record index and the field for a missing or
// non-integer field, a negative inst_count, bad JSON.
std::vector<Target> ReadTargets(const std::string& path);
// Writes a targets file in the BOP layout (atomic).
void WriteTargets(const std::vector<Target>& targets, const std::string& path);

}  // namespace ppc

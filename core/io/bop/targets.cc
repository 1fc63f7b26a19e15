#include "core/io/bop/targets.h"

#include <sstream>

#include "core/io/bop/bop_json.h"
#include "core/util/errors.h"
#include "core/util/fs.h"

namespace ppc {

std::vector<FrameId> ReadImageList(const std::string& path) {
  std::istringstream in(ReadFile(path));
  std::vector<FrameId> out;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    FrameId f;
    std::string rest;
    if (!(fields >> f.scene_id)) {
      throw IoError(path + ": line " + std::to_string(line_no) + ": field 'scene_id': expected an integer in '" + line +
                    "'");
    }
    if (!(fields >> f.im_id) || (fields >> rest)) {
      throw IoError(path + ": line " + std::to_string(line_no) +
                    ": field 'im_id': expected exactly two integers 'scene_id im_id', got '" + line + "'");
    }
    if (f.scene_id < 0 || f.im_id < 0) {
      throw IoError(path + ": line " + std::to_string(line_no) + ": negative id in '" + line + "'");
    }
    out.push_back(f);
  }
  return out;
}

void WriteImageList(const std::vector<FrameId>& frames, const std::string& path) {
  std::string text;
  for (const FrameId& f : frames) text += std::to_string(f.scene_id) + " " + std::to_string(f.im_id) + "\n";
  WriteFileAtomic(path, text);
}

std::vector<Target> ReadTargets(const std::string& path) {
  const nlohmann::json j = bop_internal::ReadJsonFile(path, "is --targets a test_targets_bop19.json file?");
  if (!j.is_array()) throw IoError(path + ": expected a JSON list of targets");
  std::vector<Target> out;
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string record = "target " + std::to_string(i);
    Target t;
    t.scene_id = bop_internal::GetInt(j[i], "scene_id", path, record);
    t.im_id = bop_internal::GetInt(j[i], "im_id", path, record);
    t.obj_id = bop_internal::GetInt(j[i], "obj_id", path, record);
    t.inst_count = bop_internal::GetInt(j[i], "inst_count", path, record);
    if (t.inst_count < 0) bop_internal::ThrowFieldError(path, record, "inst_count", "must be >= 0");
    out.push_back(t);
  }
  return out;
}

void WriteTargets(const std::vector<Target>& targets, const std::string& path) {
  nlohmann::json j = nlohmann::json::array();
  for (const Target& t : targets) {
    j.push_back({{"im_id", t.im_id}, {"inst_count", t.inst_count}, {"obj_id", t.obj_id}, {"scene_id", t.scene_id}});
  }
  bop_internal::WriteJsonAtomic(j, path);
}

}  // namespace ppc

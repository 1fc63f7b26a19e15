#include "core/io/bop/results_csv.h"

#include <fmt/format.h>

#include <Eigen/LU>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/geometry/symmetry.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "core/util/printable.h"

namespace ppc {
namespace {

constexpr const char* kHeader = "scene_id,im_id,obj_id,score,R,t,time";

class LineParser {
 public:
  LineParser(const std::string& path, int line_no) : path_(path), line_no_(line_no) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& problem) const {
    throw IoError(path_ + ": line " + std::to_string(line_no_) + record_ + ": field '" + field + "': " + problem);
  }
  void SetRecord(int scene_id, int im_id, int obj_id) {
    record_ = " (scene " + std::to_string(scene_id) + ", image " + std::to_string(im_id) + ", object " +
              std::to_string(obj_id) + ")";
  }
  // All whitespace-separated numbers of `text`; each must be finite.
  std::vector<double> Numbers(const std::string& field, const std::string& text) const {
    std::istringstream in(text);
    std::vector<double> out;
    std::string token;
    while (in >> token) {
      char* end = nullptr;
      errno = 0;
      const double x = std::strtod(token.c_str(), &end);
      if (end != token.c_str() + token.size() || token.empty()) Fail(field, "'" + token + "' is not a number");
      if (!std::isfinite(x) || errno == ERANGE) Fail(field, "'" + token + "' is not a finite number");
      out.push_back(x);
    }
    return out;
  }
  double Number(const std::string& field, const std::string& text) const {
    const std::vector<double> v = Numbers(field, text);
    if (v.size() != 1) Fail(field, "expected one number, got '" + text + "'");
    return v[0];
  }
  int Int(const std::string& field, const std::string& text) const {
    const double x = Number(field, text);
    if (x != std::floor(x) || x < 0 || x > 2e9) Fail(field, "expected a non-negative integer, got '" + text + "'");
    return static_cast<int>(x);
  }

 private:
  std::string path_;
  int line_no_;
  std::string record_;
};

std::vector<std::string> SplitCommas(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

PoseEstimate ParseLine(const std::string& path, int line_no, const std::string& line) {
  LineParser p(path, line_no);
  const std::vector<std::string> f = SplitCommas(line);
  if (f.size() != 7) {
    p.Fail("line", "expected 7 comma-separated fields (" + std::string(kHeader) + "), got " + std::to_string(f.size()));
  }
  PoseEstimate e;
  e.scene_id = p.Int("scene_id", f[0]);
  e.im_id = p.Int("im_id", f[1]);
  e.obj_id = p.Int("obj_id", f[2]);
  p.SetRecord(e.scene_id, e.im_id, e.obj_id);
  e.score = p.Number("score", f[3]);
  const std::vector<double> r = p.Numbers("R", f[4]);
  if (r.size() != 9) p.Fail("R", "expected 9 numbers (row-major 3x3), got " + std::to_string(r.size()));
  const std::vector<double> t = p.Numbers("t", f[5]);
  if (t.size() != 3) p.Fail("t", "expected 3 numbers (mm), got " + std::to_string(t.size()));
  e.time_s = p.Number("time", f[6]);
  for (int i = 0; i < 9; ++i) e.cam_from_model.rotation(i / 3, i % 3) = r[i];
  e.cam_from_model.translation = Eigen::Vector3d(t[0], t[1], t[2]);
  const Eigen::Matrix3d& rot = e.cam_from_model.rotation;
  double ortho = 0;
  if (!IsRotation(rot, &ortho)) {
    p.Fail("R", fmt::format("not a rotation matrix (|R R^T - I| = {:.3g}, det = {:.3g})", ortho, rot.determinant()));
  }
  return e;
}

}  // namespace

std::vector<PoseEstimate> ReadResultsCsv(const std::string& path) {
  std::istringstream in(ReadFile(path));
  std::string line;
  if (!std::getline(in, line)) throw IoError(path + ": empty file; expected the header " + std::string(kHeader));
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != kHeader) {
    throw IoError(path + ": line 1: expected the header '" + std::string(kHeader) + "', got '" + PrintableText(line) +
                  "'; is this a BOP results CSV?");
  }
  std::vector<PoseEstimate> out;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    out.push_back(ParseLine(path, line_no, line));
    out.back().line_no = line_no;
  }
  return out;
}

std::string FormatPoseFields(const Rigid3d& pose) {
  const Eigen::Matrix3d& r = pose.rotation;
  const Eigen::Vector3d& t = pose.translation;
  return fmt::format("{} {} {} {} {} {} {} {} {},{} {} {}", r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2),
                     r(2, 0), r(2, 1), r(2, 2), t.x(), t.y(), t.z());
}

void WriteResultsCsv(const std::vector<PoseEstimate>& estimates, const std::string& path) {
  std::string text = std::string(kHeader) + "\n";
  for (const PoseEstimate& e : estimates) {
    text += fmt::format("{},{},{},{},{},{}\n", e.scene_id, e.im_id, e.obj_id, e.score,
                        FormatPoseFields(e.cam_from_model), e.time_s);
  }
  WriteOutput(path, text);
}

}  // namespace ppc

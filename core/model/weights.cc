#include "core/model/weights.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "core/util/errors.h"
#include "core/util/fs.h"

namespace ppc {
namespace {

constexpr char kMagic[] = "PPCW0001";

class Cursor {
 public:
  Cursor(const std::string& bytes, const std::string& path) : bytes_(bytes), path_(path) {}
  void Read(void* out, size_t n, const std::string& what) {
    if (pos_ + n > bytes_.size())
      throw IoError(path_ + ": truncated PPCW file while reading " + what + "; re-run tools/convert_flownet2s.py");
    std::memcpy(out, bytes_.data() + pos_, n);
    pos_ += n;
  }
  template <typename T>
  T Get(const std::string& what) {
    T v;
    Read(&v, sizeof(T), what);
    return v;
  }
  bool AtEnd() const { return pos_ == bytes_.size(); }

 private:
  const std::string& bytes_;
  const std::string& path_;
  size_t pos_ = 0;
};

std::string ShapeString(at::IntArrayRef sizes) {
  std::ostringstream os;
  os << "[";
  for (size_t i = 0; i < sizes.size(); ++i) os << (i ? ", " : "") << sizes[i];
  os << "]";
  return os.str();
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

NamedTensors ReadWeightFile(const std::string& path) {
  const std::string bytes = ReadFile(path);
  Cursor cur(bytes, path);
  char magic[8];
  cur.Read(magic, 8, "the header");
  if (std::memcmp(magic, kMagic, 8) != 0)
    throw IoError(path +
                  ": not a PPCW weight file (bad magic); convert the checkpoint with "
                  "tools/convert_flownet2s.py first");
  const uint32_t count = cur.Get<uint32_t>("the entry count");
  NamedTensors out;
  for (uint32_t i = 0; i < count; ++i) {
    const std::string where = "entry " + std::to_string(i);
    const uint32_t name_len = cur.Get<uint32_t>(where + " name length");
    if (name_len > 4096) throw IoError(path + ": " + where + ": implausible name length");
    std::string name(name_len, '\0');
    cur.Read(name.data(), name_len, where + " name");
    const uint32_t ndim = cur.Get<uint32_t>(name + " ndim");
    if (ndim > 8) throw IoError(path + ": " + name + ": implausible ndim " + std::to_string(ndim));
    std::vector<int64_t> dims(ndim);
    int64_t numel = 1;
    for (auto& d : dims) {
      d = cur.Get<int64_t>(name + " dims");
      if (d < 0 || d > (int64_t{1} << 32)) throw IoError(path + ": " + name + ": bad dimension");
      numel *= d;
    }
    torch::Tensor t = torch::empty(dims, torch::kFloat32);
    cur.Read(t.data_ptr<float>(), static_cast<size_t>(numel) * sizeof(float), name + " data");
    out.emplace_back(name, t);
  }
  if (!cur.AtEnd()) throw IoError(path + ": trailing bytes after " + std::to_string(count) + " entries");
  return out;
}

void WriteWeightFile(const NamedTensors& tensors, const std::string& path) {
  std::string bytes(kMagic, 8);
  const auto put = [&bytes](const void* p, size_t n) { bytes.append(static_cast<const char*>(p), n); };
  const uint32_t count = static_cast<uint32_t>(tensors.size());
  put(&count, 4);
  for (const auto& [name, tensor] : tensors) {
    const torch::Tensor t = tensor.detach().to(torch::kCPU, torch::kFloat32).contiguous();
    const uint32_t name_len = static_cast<uint32_t>(name.size());
    put(&name_len, 4);
    put(name.data(), name.size());
    const uint32_t ndim = static_cast<uint32_t>(t.dim());
    put(&ndim, 4);
    for (int64_t d : t.sizes()) put(&d, 8);
    put(t.data_ptr<float>(), static_cast<size_t>(t.numel()) * sizeof(float));
  }
  WriteFileAtomic(path, bytes);
}

bool IsUnusedFlowNet2SName(const std::string& name) {
  for (const char* prefix : {"deconv3.", "deconv2.", "predict_flow4.", "predict_flow3.", "predict_flow2.",
                             "upsampled_flow4_to_3.", "upsampled_flow3_to_2."}) {
    if (name.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

WeightImportStats ImportFlowNet2SWeights(const std::string& path, Critic& critic) {
  if (critic->options().backbone != Backbone::kFlowNetS)
    throw ConfigError("pretrained FlowNet2-S weights need model.backbone = flownets, got " +
                      EnumName(critic->options().backbone));
  const NamedTensors file = ReadWeightFile(path);
  auto params = critic->FlowNetParameters();
  std::map<std::string, torch::Tensor> in_file;
  WeightImportStats stats;
  std::vector<std::string> unexpected, mismatched, missing;
  for (const auto& [name, t] : file) {
    if (params.contains(name)) {
      in_file[name] = t;
      if (params[name].sizes() != t.sizes())
        mismatched.push_back(name + " (file " + ShapeString(t.sizes()) + ", model " +
                             ShapeString(params[name].sizes()) + ")");
    } else if (IsUnusedFlowNet2SName(name)) {
      stats.ignored.push_back(name);
    } else {
      unexpected.push_back(name);
    }
  }
  for (const auto& item : params)
    if (!in_file.count(item.key())) missing.push_back(item.key());
  if (!missing.empty() || !unexpected.empty() || !mismatched.empty()) {
    std::string msg = path + ": does not match the critic's FlowNet2-S encoder:";
    if (!missing.empty()) msg += " missing: " + JoinNames(missing) + ";";
    if (!unexpected.empty()) msg += " unexpected: " + JoinNames(unexpected) + ";";
    if (!mismatched.empty()) msg += " shape mismatch: " + JoinNames(mismatched) + ";";
    if (critic->options().width != 1.0)
      msg += " model.width = " + std::to_string(critic->options().width) +
             " changes the layer shapes: pretrained weights need width 1.0";
    throw IoError(msg);
  }
  torch::NoGradGuard no_grad;
  for (auto& item : params) {
    item.value().copy_(in_file[item.key()]);
    ++stats.loaded;
  }
  return stats;
}

}  // namespace ppc

#include "core/io/shards/shard_reader.h"

#include <filesystem>
#include <mutex>

#include "core/io/image.h"
#include "core/io/shards/hdf5_util.h"
#include "core/util/errors.h"

namespace ppc {
namespace {

// HDF5 may be built without thread safety: serialise every call made through this reader.
std::mutex& Hdf5Mutex() {
  static std::mutex mutex;
  return mutex;
}

// Opens `path` read-only with HDF5's error printing off (failures become IoErrors).
h5::Handle OpenFile(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (!std::filesystem::exists(path)) {
    throw IoError("shard " + path + " does not exist; is --shards the folder ppc_datagen wrote?");
  }
  return h5::Checked(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "opening the shard", path);
}

Rigid3d GetPose(const double* r9, const double* t3) {
  Rigid3d pose;
  for (int i = 0; i < 9; ++i) pose.rotation(i / 3, i % 3) = r9[i];
  for (int i = 0; i < 3; ++i) pose.translation(i) = t3[i];
  return pose;
}

// Schema-1 boxes (x, y, w, h per sample) were one pixel wider and taller than BOP's: w - 1, h - 1.
void ToBopBoxes(std::vector<int32_t>* boxes) {
  for (size_t i = 0; i + 3 < boxes->size(); i += 4) {
    int32_t* b = &(*boxes)[i];
    if (b[2] > 0 && b[3] > 0) {
      --b[2];
      --b[3];
    }
  }
}

}  // namespace

struct ShardReader::Impl {
  std::string path;
  h5::Handle file;
  ShardHeader header;
  int count = 0;
  std::vector<double> k, r, t, occ_r, occ_t;
  std::vector<int32_t> obj, occ_count, occ_ids, bbox_obj, bbox_visib, px_all, px_visib;
  std::vector<uint64_t> seed;
};

ShardReader::ShardReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  std::lock_guard<std::mutex> lock(Hdf5Mutex());
  Impl& d = *impl_;
  d.path = path;
  d.file = OpenFile(path);
  const hid_t f = d.file.get();
  if (!h5::HasAttr(f, "complete") || h5::ReadAttrInt(f, "complete", path) != 1) {
    throw IoError("shard " + path +
                  " is not complete (no 'complete' attribute): its writer was "
                  "interrupted; rerun ppc_datagen with the same arguments to rebuild it");
  }
  const int64_t version = h5::ReadAttrInt(f, "schema_version", path);
  if (version < kOldestShardSchemaVersion || version > kShardSchemaVersion) {
    throw IoError("shard " + path + " has schema_version " + std::to_string(version) + ", this build reads " +
                  std::to_string(kOldestShardSchemaVersion) + " to " + std::to_string(kShardSchemaVersion) +
                  "; regenerate it with this ppc_datagen");
  }
  d.header.shard_index = static_cast<int>(h5::ReadAttrInt(f, "shard_index", path));
  d.header.base_seed = h5::ReadAttrUint(f, "base_seed", path);
  d.header.config_hash = h5::ReadAttrString(f, "config_hash", path);
  d.header.rgb_format = h5::ReadAttrString(f, "rgb_format", path);
  const int64_t count = h5::ReadAttrInt(f, "count", path);
  if (count < 0 || count > kMaxShardSamples) {  // checked before the arrays are allocated
    throw IoError("shard " + path + ": attribute 'count' is " + std::to_string(count) + ", expected 0 to " +
                  std::to_string(kMaxShardSamples) + " samples (a corrupt shard)");
  }
  d.count = static_cast<int>(count);
  const size_t n = d.count, m = kMaxShardOccluders;
  auto read = [&](const char* name, hid_t type, size_t elems, auto& vec) {
    vec.resize(elems);
    h5::ReadArray(f, name, type, elems, vec.data(), path);
  };
  read("K", H5T_NATIVE_DOUBLE, n * 9, d.k);
  read("cam_R_m2c", H5T_NATIVE_DOUBLE, n * 9, d.r);
  read("cam_t_m2c", H5T_NATIVE_DOUBLE, n * 3, d.t);
  read("obj_id", H5T_NATIVE_INT32, n, d.obj);
  read("occluder_count", H5T_NATIVE_INT32, n, d.occ_count);
  read("occluder_ids", H5T_NATIVE_INT32, n * m, d.occ_ids);
  read("occluder_R", H5T_NATIVE_DOUBLE, n * m * 9, d.occ_r);
  read("occluder_t", H5T_NATIVE_DOUBLE, n * m * 3, d.occ_t);
  read("bbox_obj", H5T_NATIVE_INT32, n * 4, d.bbox_obj);
  read("bbox_visib", H5T_NATIVE_INT32, n * 4, d.bbox_visib);
  read("px_count_all", H5T_NATIVE_INT32, n, d.px_all);
  read("px_count_visib", H5T_NATIVE_INT32, n, d.px_visib);
  read("seed", H5T_NATIVE_UINT64, n, d.seed);
  if (version == 1) {
    ToBopBoxes(&d.bbox_obj);
    ToBopBoxes(&d.bbox_visib);
  }
}

ShardReader::~ShardReader() {
  std::lock_guard<std::mutex> lock(Hdf5Mutex());
  impl_.reset();
}

int ShardReader::size() const { return impl_->count; }
const ShardHeader& ShardReader::header() const { return impl_->header; }
const std::string& ShardReader::path() const { return impl_->path; }

ShardSample ShardReader::ReadMeta(int i) const {
  const Impl& d = *impl_;
  if (i < 0 || i >= d.count) {
    throw std::out_of_range("sample " + std::to_string(i) + " of shard " + d.path + " (size " +
                            std::to_string(d.count) + ")");
  }
  ShardSample s;
  Eigen::Matrix3d km;
  for (int j = 0; j < 9; ++j) km(j / 3, j % 3) = d.k[i * 9 + j];
  s.k = Intrinsics::FromMatrix(km);
  s.cam_from_model = GetPose(&d.r[i * 9], &d.t[i * 3]);
  s.obj_id = d.obj[i];
  const int m = kMaxShardOccluders;
  for (int j = 0; j < d.occ_count[i] && j < m; ++j) {
    s.occluder_ids.push_back(d.occ_ids[i * m + j]);
    s.occluder_poses.push_back(GetPose(&d.occ_r[(i * m + j) * 9], &d.occ_t[(i * m + j) * 3]));
  }
  for (int j = 0; j < 4; ++j) {
    s.bbox_obj[j] = d.bbox_obj[i * 4 + j];
    s.bbox_visib[j] = d.bbox_visib[i * 4 + j];
  }
  s.px_count_all = d.px_all[i];
  s.px_count_visib = d.px_visib[i];
  s.seed = d.seed[i];
  return s;
}

ShardSample ShardReader::Read(int i) const {
  ShardSample s = ReadMeta(i);
  std::vector<unsigned char> rgb, mask, mask_visib;
  {
    std::lock_guard<std::mutex> lock(Hdf5Mutex());
    const hid_t f = impl_->file.get();
    rgb = h5::ReadVlenBytes(f, "rgb", i, impl_->path);
    mask = h5::ReadVlenBytes(f, "mask", i, impl_->path);
    mask_visib = h5::ReadVlenBytes(f, "mask_visib", i, impl_->path);
  }
  const std::string what = impl_->path + " sample " + std::to_string(i);
  s.rgb = DecodeImageRgb(rgb, what + " rgb");
  s.mask = DecodeImageGray(mask, what + " mask");
  s.mask_visib = DecodeImageGray(mask_visib, what + " mask_visib");
  return s;
}

bool IsCompleteShard(const std::string& path) {
  std::lock_guard<std::mutex> lock(Hdf5Mutex());
  if (!std::filesystem::exists(path)) return false;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) return false;
  h5::Handle file(id, H5Fclose);
  try {
    return h5::HasAttr(id, "complete") && h5::ReadAttrInt(id, "complete", path) == 1;
  } catch (const IoError&) {
    return false;
  }
}

}  // namespace ppc

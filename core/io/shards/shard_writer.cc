#include "core/io/shards/shard_writer.h"

#include <filesystem>

#include "core/io/image.h"
#include "core/io/shards/hdf5_util.h"
#include "core/util/check.h"
#include "core/util/errors.h"
#include "core/util/fs.h"

namespace ppc {

ShardWriter::ShardWriter(std::string path, ShardHeader header) : path_(std::move(path)), header_(std::move(header)) {
  PPC_CHECK_MSG(header_.rgb_format == ".jpg" || header_.rgb_format == ".png",
                "rgb_format must be .jpg or .png, got " << header_.rgb_format);
  PPC_CHECK_GE(header_.shard_index, 0);
}

void ShardWriter::Add(const ShardSample& sample) {
  PPC_CHECK(!finished_);
  PPC_CHECK_EQ(sample.rgb.type(), CV_8UC3);
  PPC_CHECK_EQ(sample.mask.type(), CV_8UC1);
  PPC_CHECK_EQ(sample.mask_visib.type(), CV_8UC1);
  PPC_CHECK(sample.mask.size() == sample.rgb.size() && sample.mask_visib.size() == sample.rgb.size());
  PPC_CHECK_EQ(sample.occluder_ids.size(), sample.occluder_poses.size());
  PPC_CHECK_LE(sample.occluder_ids.size(), static_cast<size_t>(kMaxShardOccluders));
  Encoded e;
  e.rgb = EncodeImage(sample.rgb, header_.rgb_format, header_.jpeg_quality);
  e.mask = EncodeImage(sample.mask, ".png");
  e.mask_visib = EncodeImage(sample.mask_visib, ".png");
  e.meta = sample;
  e.meta.rgb = cv::Mat();
  e.meta.mask = cv::Mat();
  e.meta.mask_visib = cv::Mat();
  samples_.push_back(std::move(e));
}

namespace {

void PutPose(const Rigid3d& pose, double* r9, double* t3) {
  for (int i = 0; i < 9; ++i) r9[i] = pose.rotation(i / 3, i % 3);
  for (int i = 0; i < 3; ++i) t3[i] = pose.translation(i);
}

}  // namespace

void ShardWriter::WriteFile(const std::string& tmp) const {
  const hsize_t n = samples_.size(), m = kMaxShardOccluders;
  std::vector<double> k(n * 9), r(n * 9), t(n * 3), occ_r(n * m * 9, 0.0), occ_t(n * m * 3, 0.0);
  std::vector<int32_t> obj(n), occ_count(n), occ_ids(n * m, 0), bbox_obj(n * 4), bbox_visib(n * 4);
  std::vector<int32_t> px_all(n), px_visib(n);
  std::vector<uint64_t> seed(n);
  std::vector<const std::vector<unsigned char>*> rgb(n), mask(n), mask_visib(n);
  for (size_t i = 0; i < n; ++i) {
    const ShardSample& s = samples_[i].meta;
    const Eigen::Matrix3d km = s.k.Matrix();
    for (int j = 0; j < 9; ++j) k[i * 9 + j] = km(j / 3, j % 3);
    PutPose(s.cam_from_model, &r[i * 9], &t[i * 3]);
    obj[i] = s.obj_id;
    occ_count[i] = static_cast<int32_t>(s.occluder_ids.size());
    for (size_t j = 0; j < m; ++j) {
      const Rigid3d pose = j < s.occluder_ids.size() ? s.occluder_poses[j] : Rigid3d();
      if (j < s.occluder_ids.size()) occ_ids[i * m + j] = s.occluder_ids[j];
      PutPose(pose, &occ_r[(i * m + j) * 9], &occ_t[(i * m + j) * 3]);
    }
    for (int j = 0; j < 4; ++j) {
      bbox_obj[i * 4 + j] = s.bbox_obj[j];
      bbox_visib[i * 4 + j] = s.bbox_visib[j];
    }
    px_all[i] = s.px_count_all;
    px_visib[i] = s.px_count_visib;
    seed[i] = s.seed;
    rgb[i] = &samples_[i].rgb;
    mask[i] = &samples_[i].mask;
    mask_visib[i] = &samples_[i].mask_visib;
  }
  // The root group's creation list also tracks no times.
  h5::Handle fcpl = h5::Checked(H5Pcreate(H5P_FILE_CREATE), H5Pclose, "H5Pcreate", tmp);
  h5::Check(H5Pset_obj_track_times(fcpl.get(), 0), "H5Pset_obj_track_times", tmp);
  h5::Handle file = h5::Checked(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, fcpl.get(), H5P_DEFAULT), H5Fclose,
                                "creating the shard file", tmp);
  const hid_t f = file.get();
  h5::WriteVlenBytes(f, "rgb", rgb, tmp);
  h5::WriteVlenBytes(f, "mask", mask, tmp);
  h5::WriteVlenBytes(f, "mask_visib", mask_visib, tmp);
  h5::WriteArray(f, "K", H5T_NATIVE_DOUBLE, {n, 9}, k.data(), tmp);
  h5::WriteArray(f, "cam_R_m2c", H5T_NATIVE_DOUBLE, {n, 9}, r.data(), tmp);
  h5::WriteArray(f, "cam_t_m2c", H5T_NATIVE_DOUBLE, {n, 3}, t.data(), tmp);
  h5::WriteArray(f, "obj_id", H5T_NATIVE_INT32, {n}, obj.data(), tmp);
  h5::WriteArray(f, "occluder_count", H5T_NATIVE_INT32, {n}, occ_count.data(), tmp);
  h5::WriteArray(f, "occluder_ids", H5T_NATIVE_INT32, {n, m}, occ_ids.data(), tmp);
  h5::WriteArray(f, "occluder_R", H5T_NATIVE_DOUBLE, {n, m, 9}, occ_r.data(), tmp);
  h5::WriteArray(f, "occluder_t", H5T_NATIVE_DOUBLE, {n, m, 3}, occ_t.data(), tmp);
  h5::WriteArray(f, "bbox_obj", H5T_NATIVE_INT32, {n, 4}, bbox_obj.data(), tmp);
  h5::WriteArray(f, "bbox_visib", H5T_NATIVE_INT32, {n, 4}, bbox_visib.data(), tmp);
  h5::WriteArray(f, "px_count_all", H5T_NATIVE_INT32, {n}, px_all.data(), tmp);
  h5::WriteArray(f, "px_count_visib", H5T_NATIVE_INT32, {n}, px_visib.data(), tmp);
  h5::WriteArray(f, "seed", H5T_NATIVE_UINT64, {n}, seed.data(), tmp);
  h5::WriteAttrInt(f, "schema_version", kShardSchemaVersion, tmp);
  h5::WriteAttrString(f, "config_hash", header_.config_hash, tmp);
  h5::WriteAttrInt(f, "shard_index", header_.shard_index, tmp);
  h5::WriteAttrUint(f, "base_seed", header_.base_seed, tmp);
  h5::WriteAttrInt(f, "count", static_cast<int64_t>(n), tmp);
  h5::WriteAttrString(f, "rgb_format", header_.rgb_format, tmp);
  h5::Check(H5Fflush(f, H5F_SCOPE_GLOBAL), "H5Fflush", tmp);
  h5::WriteAttrInt(f, "complete", 1, tmp);  // last: a file without it is unfinished
  file.Reset();
}

void ShardWriter::Finish() {
  PPC_CHECK(!finished_);
  finished_ = true;
  AtomicWrite write(path_);  // removes the temporary if WriteFile throws
  WriteFile(write.temp());
  write.Commit();
}

}  // namespace ppc

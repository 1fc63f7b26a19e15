#include <hdf5.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "core/geometry/so3.h"
#include "core/io/shards/manifest.h"
#include "core/io/shards/shard_reader.h"
#include "core/io/shards/shard_writer.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

ShardSample MakeSample(Rng& rng, int i) {
  ShardSample s;
  s.rgb = cv::Mat(48, 64, CV_8UC3);
  for (int j = 0; j < s.rgb.rows * s.rgb.cols * 3; ++j) s.rgb.data[j] = static_cast<uchar>(UniformInt(rng, 0, 255));
  s.mask = cv::Mat::zeros(48, 64, CV_8UC1);
  cv::circle(s.mask, cv::Point(30, 20), 10 + i, cv::Scalar(255), cv::FILLED);
  s.mask_visib = s.mask.clone();
  cv::rectangle(s.mask_visib, cv::Point(0, 0), cv::Point(30, 47), cv::Scalar(0), cv::FILLED);
  s.k = Intrinsics{572.4, 573.6, 325.3, 242.0};
  s.obj_id = 3;
  s.cam_from_model = Rigid3d(RandomRotation(rng), Eigen::Vector3d(1.5, -2.0, 800.0 + i));
  if (i % 2) {
    s.occluder_ids = {1, 7};
    s.occluder_poses = {Rigid3d(RandomRotation(rng), Eigen::Vector3d(3, 4, 500)),
                        Rigid3d(RandomRotation(rng), Eigen::Vector3d(-3, 4, 600))};
  }
  s.px_count_all = cv::countNonZero(s.mask);
  s.px_count_visib = cv::countNonZero(s.mask_visib);
  s.bbox_obj = {1, 2, 3, 4};
  s.bbox_visib = {5, 6, 7, 8};
  s.seed = 1000 + i;
  return s;
}

std::string WriteShard(const std::string& path, uint64_t seed, int n) {
  Rng rng(seed);
  ShardHeader header;
  header.shard_index = 2;
  header.base_seed = seed;
  header.config_hash = "abc123";
  header.rgb_format = ".png";
  ShardWriter writer(path, header);
  for (int i = 0; i < n; ++i) writer.Add(MakeSample(rng, i));
  writer.Finish();
  return ReadFile(path);
}

TEST_CASE("Shards.RoundTrip", "[datagen]") {
  testing::TempDir dir;
  const std::string path = dir.File("shard_00002.h5");
  WriteShard(path, 7, 5);
  Rng rng(7);
  ShardReader reader(path);
  REQUIRE(reader.size() == 5);
  CHECK(reader.header().shard_index == 2);
  CHECK(reader.header().base_seed == 7u);
  CHECK(reader.header().config_hash == "abc123");
  for (int i = 0; i < 5; ++i) {
    const ShardSample want = MakeSample(rng, i);
    const ShardSample got = reader.Read(i);
    CHECK(cv::norm(got.rgb, want.rgb, cv::NORM_INF) == 0);  // PNG: lossless
    CHECK(cv::norm(got.mask, want.mask, cv::NORM_INF) == 0);
    CHECK(cv::norm(got.mask_visib, want.mask_visib, cv::NORM_INF) == 0);
    CHECK(got.k.fx == want.k.fx);
    CHECK(got.k.cy == want.k.cy);
    CHECK(got.obj_id == 3);
    CHECK(got.cam_from_model.rotation == want.cam_from_model.rotation);
    CHECK(got.cam_from_model.translation == want.cam_from_model.translation);
    REQUIRE(got.occluder_ids == want.occluder_ids);
    for (size_t j = 0; j < got.occluder_poses.size(); ++j) {
      CHECK(got.occluder_poses[j].rotation == want.occluder_poses[j].rotation);
    }
    CHECK(got.px_count_visib == want.px_count_visib);
    CHECK(got.bbox_visib == want.bbox_visib);
    CHECK(got.seed == want.seed);
  }
  CHECK_THROWS_AS(reader.Read(5), std::out_of_range);
}

// Rewrites a shard as schema 1 wrote it: fixed-length ASCII string attributes, schema_version 1.
void MakeSchema1(const std::string& path) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  REQUIRE(f >= 0);
  for (const auto& [name, value] :
       std::vector<std::pair<std::string, std::string>>{{"config_hash", "abc123"}, {"rgb_format", ".png"}}) {
    H5Adelete(f, name.c_str());
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, value.size());
    H5Tset_strpad(type, H5T_STR_NULLPAD);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attr = H5Acreate2(f, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
    REQUIRE(H5Awrite(attr, type, value.data()) >= 0);
    H5Aclose(attr);
    H5Sclose(space);
    H5Tclose(type);
  }
  const int64_t one = 1;
  const hid_t version = H5Aopen(f, "schema_version", H5P_DEFAULT);
  REQUIRE(H5Awrite(version, H5T_NATIVE_INT64, &one) >= 0);
  H5Aclose(version);
  H5Fclose(f);
}

TEST_CASE("Shards.ReadsSchema1", "[datagen]") {
  testing::TempDir dir;
  const std::string path = dir.File("shard_00002.h5");
  WriteShard(path, 7, 2);
  MakeSchema1(path);
  {
    const ShardReader reader(path);
    CHECK(reader.header().config_hash == "abc123");
    CHECK(reader.header().rgb_format == ".png");
    // Schema-1 boxes were one pixel wider and taller (w = max - min + 1): read as BOP's.
    CHECK(reader.ReadMeta(0).bbox_obj == std::array<int, 4>{1, 2, 2, 3});
    CHECK(reader.ReadMeta(1).bbox_visib == std::array<int, 4>{5, 6, 6, 7});
    CHECK(reader.Read(1).rgb.cols == 64);
  }
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const int64_t three = 3;
  const hid_t version = H5Aopen(f, "schema_version", H5P_DEFAULT);
  H5Awrite(version, H5T_NATIVE_INT64, &three);
  H5Aclose(version);
  H5Fclose(f);
  CHECK_THROWS_WITH(ShardReader(path), Catch::Contains("schema_version 3") && Catch::Contains(path));
}

TEST_CASE("Shards.SameInputSameBytes", "[datagen]") {
  testing::TempDir dir;
  const std::string a = WriteShard(dir.File("a.h5"), 11, 4);
  const std::string b = WriteShard(dir.File("b.h5"), 11, 4);
  const std::string c = WriteShard(dir.File("c.h5"), 12, 4);
  CHECK(a.size() > 1000);
  CHECK(a == b);  // no time stamps in the file
  CHECK(a != c);
}

TEST_CASE("Shards.RefusesIncomplete", "[datagen]") {
  testing::TempDir dir;
  const std::string path = dir.File("shard_00000.h5");
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  REQUIRE(f >= 0);
  H5Fclose(f);
  CHECK_FALSE(IsCompleteShard(path));
  CHECK_THROWS_WITH(ShardReader(path), Catch::Contains("not complete") && Catch::Contains(path));
  CHECK_THROWS_AS(ShardReader(dir.File("missing.h5")), IoError);
  std::ofstream(dir.File("garbage.h5")) << "not hdf5";
  CHECK_THROWS_AS(ShardReader(dir.File("garbage.h5")), IoError);
}

TEST_CASE("Shards.Manifest", "[datagen]") {
  testing::TempDir dir;
  CHECK_THROWS_WITH(ListCompleteShards(dir.path()), Catch::Contains("no manifest.json"));
  WriteShard(dir.File(ShardFileName(2)), 1, 2);
  WriteShard(dir.File(ShardFileName(0)), 1, 2);
  AddToManifest(dir.path(), {ShardFileName(2), 2, 2, 3, "abc123", 1});
  AddToManifest(dir.path(), {ShardFileName(0), 0, 2, 3, "abc123", 1});
  AddToManifest(dir.path(), {ShardFileName(0), 0, 2, 3, "abc123", 1});  // idempotent
  AddToManifest(dir.path(), {ShardFileName(5), 5, 2, 3, "abc123", 1});  // listed, file missing
  const std::string bytes = ReadFile(dir.File("manifest.json"));
  const auto entries = ReadManifest(dir.path());
  REQUIRE(entries.size() == 3);
  CHECK(entries[0].shard_index == 0);
  CHECK(entries[1].shard_index == 2);
  // A listed shard that is missing stops a training run; a preview skips it with a warning.
  CHECK_THROWS_WITH(ListCompleteShards(dir.path()), Catch::Contains("shard_00005.h5") && Catch::Contains("missing"));
  const auto shards = ListCompleteShards(dir.path(), BadShards::kWarn);
  REQUIRE(shards.size() == 2);
  CHECK(shards[0] == dir.File("shard_00000.h5"));
  // Another insertion order gives the same manifest bytes.
  testing::TempDir other;
  AddToManifest(other.path(), {ShardFileName(5), 5, 2, 3, "abc123", 1});
  AddToManifest(other.path(), {ShardFileName(0), 0, 2, 3, "abc123", 1});
  AddToManifest(other.path(), {ShardFileName(2), 2, 2, 3, "abc123", 1});
  CHECK(ReadFile(other.File("manifest.json")) == bytes);
  CHECK_FALSE(std::filesystem::exists(dir.File("manifest.json.lock")));  // the lock leaves nothing behind
  CHECK(ShardDirForObject("/x", 12) == "/x/obj_000012");
  CHECK(ListCompleteShardsForObject(dir.path(), 3, BadShards::kWarn).size() == 2);  // a shard folder itself
  CHECK(ListCompleteShardsForObject(dir.path(), 4).empty());
  testing::TempDir out;  // a ppc_datagen --out folder
  std::filesystem::create_directories(ShardDirForObject(out.path(), 3));
  WriteShard(ShardDirForObject(out.path(), 3) + "/" + ShardFileName(0), 1, 2);
  AddToManifest(ShardDirForObject(out.path(), 3), {ShardFileName(0), 0, 2, 3, "abc123", 1});
  CHECK(ListCompleteShardsForObject(out.path(), 3).size() == 1);
  CHECK_THROWS_WITH(ListCompleteShardsForObject(out.path(), 5), Catch::Contains("--obj 5"));
}

TEST_CASE("Shards.OpensInH5py", "[datagen]") {
  testing::TempDir dir;
  const std::string path = dir.File("shard_00002.h5");
  WriteShard(path, 3, 3);
  const std::string script = dir.File("check.py");
  std::ofstream(script) << "import sys, h5py, numpy as np\n"
                           "f = h5py.File(sys.argv[1], 'r')\n"
                           "assert f.attrs['complete'] == 1 and f.attrs['count'] == 3\n"
                           "n = 0\n"
                           "for name, ds in f.items():\n"
                           "    data = ds[()]\n"
                           "    assert len(data) == 3, name\n"
                           "    n += 1\n"
                           "assert bytes(f['mask'][0][:8]) == b'\\x89PNG\\r\\n\\x1a\\n'\n"
                           "assert f['K'].shape == (3, 9) and f['occluder_R'].shape == (3, 4, 9)\n"
                           "for key, want in (('rgb_format', '.png'), ('config_hash', 'abc123')):\n"
                           "    got = f.attrs[key]\n"
                           "    assert isinstance(got, str) and got == want, (key, got)\n"
                           "assert f.attrs['schema_version'] == 2\n"
                           "assert n == 16, n\n"
                           "print('ok', n)\n";
  const int rc = std::system(("/usr/bin/python3 " + script + " " + path).c_str());
  CHECK(rc == 0);
}

TEST_CASE("Shards.ManifestConcurrentWriters", "[datagen]") {
  testing::TempDir dir;
  std::vector<std::thread> writers;
  for (int t = 0; t < 6; ++t) {
    writers.emplace_back([&dir, t] {
      for (int i = 0; i < 15; ++i) {
        const int index = t * 100 + i;
        AddToManifest(dir.path(), {ShardFileName(index), index, 1, 3, "abc123", 1});
      }
    });
  }
  for (std::thread& w : writers) w.join();
  CHECK(ReadManifest(dir.path()).size() == 90);  // no update lost
  CHECK_FALSE(std::filesystem::exists(dir.File("manifest.json.lock")));
  // A lock file left by a killed writer is taken over and removed.
  WriteFileAtomic(dir.File("manifest.json.lock"), "");
  AddToManifest(dir.path(), {ShardFileName(999), 999, 1, 3, "abc123", 1});
  CHECK(ReadManifest(dir.path()).size() == 91);
  CHECK_FALSE(std::filesystem::exists(dir.File("manifest.json.lock")));
}

}  // namespace
}  // namespace ppc

#include <hdf5.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>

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
  const auto shards = ListCompleteShards(dir.path());
  REQUIRE(shards.size() == 2);
  CHECK(shards[0] == dir.File("shard_00000.h5"));
  // Another insertion order gives the same manifest bytes.
  testing::TempDir other;
  AddToManifest(other.path(), {ShardFileName(5), 5, 2, 3, "abc123", 1});
  AddToManifest(other.path(), {ShardFileName(0), 0, 2, 3, "abc123", 1});
  AddToManifest(other.path(), {ShardFileName(2), 2, 2, 3, "abc123", 1});
  CHECK(ReadFile(other.File("manifest.json")) == bytes);
  CHECK(ShardDirForObject("/x", 12) == "/x/obj_000012");
  CHECK(ListCompleteShardsForObject(dir.path(), 3).size() == 2);  // a shard folder itself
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
                           "assert n == 16, n\n"
                           "print('ok', n)\n";
  const int rc = std::system(("/usr/bin/python3 " + script + " " + path).c_str());
  CHECK(rc == 0);
}

}  // namespace
}  // namespace ppc

// The robustness catalogue, part 2: malformed PLY meshes, images, YAML configs, checkpoints and
// HDF5 shards, each fed to its reader in process, asserting the exit code the executables would
// give and the key words of the message.
#include "core/model/checkpoint.h"  // first: libtorch brings glog's CHECK, catch.hpp replaces it

#include <catch2/catch.hpp>

#include <opencv2/imgcodecs.hpp>

#include "core/cli/cli_app.h"
#include "core/io/image.h"
#include "core/io/mesh.h"
#include "core/io/shards/shard_reader.h"
#include "core/training/train_options.h"
#include "core/util/config.h"
#include "core/util/fs.h"
#include "eval/sweep_command.h"
#include "tests/robustness/robustness_support.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

using testing::BadInput;
using testing::WriteBytes;

const std::string kPlyHead = "ply\nformat binary_little_endian 1.0\n";
const std::string kVertexProps = "property float x\nproperty float y\nproperty float z\n";
const std::string kFaceProps = "property list uchar int vertex_indices\n";

std::vector<BadInput> PlyCases(const std::string& d) {
  const auto ply = [d](const std::string& name, const std::string& bytes, std::vector<std::string> words) {
    const std::string path = d + "/" + name + ".ply";
    words.insert(words.begin(), name + ".ply");
    return BadInput{"ply." + name, 1, words, [path, bytes] {
                      WriteBytes(path, bytes);
                      LoadMesh(path);
                    }};
  };
  const std::string body(3 * 12 + 13, '\0');
  return {
      ply("NegativeCount", kPlyHead + "element vertex -5\n" + kVertexProps + "end_header\n",
          {"PLY header line 3", "'vertex'", "'-5'", "non-negative integer"}),
      ply("HugeCount", kPlyHead + "element vertex 999999999999\n" + kVertexProps + "end_header\n",
          {"PLY header", "999999999999", "more than ppc reads"}),
      ply("CountNotANumber", kPlyHead + "element face lots\n" + kFaceProps + "end_header\n", {"'face'", "'lots'"}),
      ply("NoEndHeader", kPlyHead + "element vertex 3\n" + kVertexProps, {"no end_header"}),
      ply("UnknownFormat", "ply\nformat binary_middle_endian 1.0\nend_header\n",
          {"unknown format", "binary_middle_endian"}),
      ply("UnknownType", kPlyHead + "element vertex 3\nproperty quad x\nend_header\n", {"unknown property type"}),
      ply("PropertyBeforeElement", kPlyHead + "property float x\nend_header\n", {"property before any element"}),
      ply("UnknownKeyword", kPlyHead + "elephant vertex 3\nend_header\n", {"unknown keyword 'elephant'"}),
      ply("TruncatedBody",
          kPlyHead + "element vertex 3\n" + kVertexProps + "element face 1\n" + kFaceProps + "end_header\n" +
              body.substr(0, 20),
          {"truncated PLY", "20 body bytes"}),
      ply("AsciiTooFewValues", "ply\nformat ascii 1.0\nelement vertex 1000\n" + kVertexProps + "end_header\n0 0 0\n",
          {"truncated PLY"}),
      ply("FaceIndexOutOfRange",
          "ply\nformat ascii 1.0\nelement vertex 3\n" + kVertexProps + "element face 1\n" + kFaceProps +
              "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n",
          {}),
      BadInput{"ply.IsADirectory",
               1,
               {"obj_dir.ply", "is a directory"},
               [d] {
                 EnsureDirectory(d + "/obj_dir.ply");
                 LoadMesh(d + "/obj_dir.ply");
               }},
      BadInput{"ply.Missing", 1, {"gone.ply", "does not exist"}, [d] { LoadMesh(d + "/gone.ply"); }},
  };
}

TEST_CASE("Robustness.Ply", "[robustness]") {
  testing::TempDir dir;
  CHECK(testing::CheckCatalogue(PlyCases(dir.path())) >= 13);
}

std::string EncodedImage(const std::string& ext, int width, int height) {
  std::vector<unsigned char> bytes;
  cv::Mat image(height, width, CV_8UC3);
  cv::randu(image, 0, 255);  // noise: a JPEG of some size
  cv::imencode(ext, image, bytes);
  return std::string(bytes.begin(), bytes.end());
}

std::vector<BadInput> ImageCases(const std::string& d) {
  const std::string jpeg = EncodedImage(".jpg", 64, 48), png = EncodedImage(".png", 64, 48);
  const auto image = [d](const std::string& name, const std::string& bytes, std::vector<std::string> words) {
    const std::string path = d + "/" + name;
    words.insert(words.begin(), name);
    return BadInput{"image." + name, 1, words, [path, bytes] {
                      WriteBytes(path, bytes);
                      ReadImageRgb(path);
                    }};
  };
  std::string huge_png = png;  // IHDR width and height at bytes 16..23: 100000 x 100000
  const char side[4] = {0, 1, static_cast<char>(0x86), static_cast<char>(0xa0)};
  huge_png.replace(16, 4, side, 4);
  huge_png.replace(20, 4, side, 4);
  return {
      image("cut.jpg", jpeg.substr(0, jpeg.size() * 2 / 3), {"truncated JPEG", "end-of-image"}),
      image("header_only.jpg", jpeg.substr(0, 200), {"JPEG"}),
      image("cut.png", png.substr(0, png.size() / 2), {"truncated PNG", "IEND"}),
      image("empty.png", "", {"empty file"}),
      image("random.png", std::string("\x13\x37 random bytes, not an image"), {"not a PNG or JPEG"}),
      image("huge.png", huge_png, {"100000 x 100000", "more than ppc reads"}),
      BadInput{"image.IsADirectory",
               1,
               {"rgb_dir.png", "is a directory"},
               [d] {
                 EnsureDirectory(d + "/rgb_dir.png");
                 ReadImageRgb(d + "/rgb_dir.png");
               }},
      BadInput{"image.GrayTruncated",
               1,
               {"mask.png", "truncated PNG"},
               [d, png] {
                 WriteBytes(d + "/mask.png", png.substr(0, png.size() - 20));
                 ReadImageGray(d + "/mask.png");
               }},
  };
}

TEST_CASE("Robustness.Images", "[robustness]") {
  testing::TempDir dir;
  CHECK(testing::CheckCatalogue(ImageCases(dir.path())) >= 8);
}

std::vector<BadInput> YamlCases(const std::string& d) {
  const auto train_yaml = [d](const std::string& name, const std::string& text, std::vector<std::string> words,
                              int code = 1) {
    const std::string path = d + "/" + name + ".yaml";
    return BadInput{"yaml." + name, code, words, [path, text] {
                      WriteBytes(path, text);
                      TrainOptions options;
                      ReadOptions(LoadConfigYaml(path), path + ":", &options);
                    }};
  };
  return {
      train_yaml("DuplicateKey", "train:\n  lr: 0.1\n  epochs: 3\n  lr: 0.01\n",
                 {"DuplicateKey.yaml", "'train.lr'", "twice", "line 2", "line 4"}),
      train_yaml("DuplicateSection", "train: {lr: 0.1}\nmodel: {width: 0.5}\ntrain: {epochs: 2}\n",
                 {"DuplicateSection.yaml", "'train'", "line 1", "line 3"}),
      train_yaml("DuplicateInFlowMap", "data: {workers: 1, workers: 2}\n", {"'data.workers'", "twice"}),
      train_yaml("UnknownKey", "train: {learning_rate: 0.1}\n", {"UnknownKey.yaml", "learning_rate"}),
      train_yaml("WrongType", "train: {batch_size: many}\n", {"WrongType.yaml", "batch_size", "integer"}),
      train_yaml("Invalid", "train: {lr: [0.1\n", {"Invalid.yaml", "not valid YAML"}),
      train_yaml("TopLevelList", "- train\n- lr\n", {"TopLevelList.yaml", "top level must be a map"}),
      train_yaml("BatchTooLarge", "train: {batch_size: 100000000}\n", {"BatchTooLarge.yaml", "batch_size <= 65536"}),
      train_yaml("NegativeEpochs", "train: {epochs: -3}\n", {"epochs >= 1"}),
      BadInput{"yaml.IsADirectory",
               1,
               {"conf_dir.yaml", "is a directory"},
               [d] {
                 EnsureDirectory(d + "/conf_dir.yaml");
                 LoadConfigYaml(d + "/conf_dir.yaml");
               }},
      BadInput{"yaml.OverrideWithoutEquals",
               1,
               {"override 'train.lr'", "key.path=value"},
               [] { LoadConfigYaml("", {"train.lr"}); }},
  };
}

TEST_CASE("Robustness.YamlConfigs", "[robustness]") {
  testing::TempDir dir;
  CHECK(testing::CheckCatalogue(YamlCases(dir.path())) >= 11);
}

CriticOptions SmallCritic() {
  CriticOptions o;
  o.input_size = 64;
  o.width = 0.125;
  o.fc_hidden = 8;
  return o;
}

std::vector<BadInput> CheckpointCases(const std::string& d) {
  const std::string good = d + "/good.pt";
  {
    Critic critic(SmallCritic());
    CheckpointState state;
    state.patch = SmallCritic().Patches(1.2, 512);
    SaveCheckpoint(good, critic, nullptr, state);
  }
  const std::string bytes = ReadFile(good);
  const auto load = [d](const std::string& name, const std::string& content, std::vector<std::string> words) {
    const std::string path = d + "/" + name;
    words.insert(words.begin(), name);
    return BadInput{"checkpoint." + name, 1, words, [path, content] {
                      WriteBytes(path, content);
                      Critic critic(SmallCritic());
                      LoadCheckpoint(path, critic, nullptr);
                    }};
  };
  return {
      load("half.pt", bytes.substr(0, bytes.size() / 2), {"truncated or corrupt checkpoint"}),
      load("tail_cut.pt", bytes.substr(0, bytes.size() - 100), {"truncated or corrupt checkpoint"}),
      load("random.pt", std::string(4096, '\x5a'), {"truncated or corrupt checkpoint"}),
      load("empty.pt", "", {"truncated or corrupt checkpoint"}),
      BadInput{"checkpoint.IsADirectory",
               1,
               {"ckpt_dir.pt", "is a directory"},
               [d] {
                 EnsureDirectory(d + "/ckpt_dir.pt");
                 LoadCriticForInference(d + "/ckpt_dir.pt");
               }},
  };
}

TEST_CASE("Robustness.Checkpoints", "[robustness]") {
  testing::TempDir dir;
  CHECK(testing::CheckCatalogue(CheckpointCases(dir.path())) >= 5);
}

std::vector<BadInput> ShardCases(const std::string& d) {
  const auto shard = [d](const std::string& name, const std::string& content, std::vector<std::string> words) {
    const std::string path = d + "/" + name;
    words.insert(words.begin(), name);
    return BadInput{"shard." + name, 1, words, [path, content] {
                      WriteBytes(path, content);
                      ShardReader reader(path);
                    }};
  };
  return {
      shard("empty.h5", "", {}),
      shard("random.h5", std::string(2048, '\x11'), {}),
      shard("hdf5_signature_only.h5", std::string("\x89HDF\r\n\x1a\n", 8) + std::string(100, '\0'), {}),
      BadInput{"shard.Missing", 1, {"none.h5"}, [d] { ShardReader reader(d + "/none.h5"); }},
  };
}

TEST_CASE("Robustness.Shards", "[robustness]") {
  testing::TempDir dir;
  CHECK(testing::CheckCatalogue(ShardCases(dir.path())) >= 4);
}

TEST_CASE("Robustness.SweepSizeLimits", "[robustness]") {
  const auto sweep = [](double range, double step, SweepAxis axis) {
    SweepCommandOptions o;
    o.dataset = "ds", o.out = "out", o.frames = {"1:0:1"}, o.axis = axis;
    o.range_deg = range, o.step_deg = step;
    return [o] { CheckCommandLine(o); };  // as the subcommand's callback: a usage error
  };
  const std::vector<BadInput> cases = {
      {"sweep.TooManyPoints",
       2,
       {"--range-deg 1e+09", "--step-deg 1e-06", "sweep points"},
       sweep(1e9, 1e-6, SweepAxis::kY)},
      {"sweep.RangeOver180", 2, {"at most 180"}, sweep(720, 1, SweepAxis::kX)},
      {"sweep.StepNaN", 2, {"step_deg"}, sweep(30, std::nan(""), SweepAxis::kY)},
      {"sweep.DepthRangeOver100", 2, {"below 100"}, sweep(150, 1, SweepAxis::kDepth)},
  };
  CHECK(testing::CheckCatalogue(cases) >= 4);
}

}  // namespace
}  // namespace ppc

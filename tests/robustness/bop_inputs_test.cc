// The robustness catalogue, part 1: malformed BOP JSON files, results CSVs and frames of a split,
// each fed to its reader in process (the readers the executables call), asserting the exit code the
// executables would give and the key words of the message.
#include <catch2/catch.hpp>

#include "core/io/bop/camera.h"
#include "core/io/bop/dataset.h"
#include "core/io/bop/frame_images.h"
#include "core/io/bop/gt_info.h"
#include "core/io/bop/models_info.h"
#include "core/io/bop/results_csv.h"
#include "core/io/bop/scene.h"
#include "core/io/bop/targets.h"
#include "core/io/image.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "tests/robustness/robustness_support.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

using testing::BadInput;
using testing::WriteBytes;

const char* kR = "1,0,0,0,1,0,0,0,1";

// A scene_gt.json of image 5 with `instance` as its one instance.
std::string SceneGt(const std::string& instance) { return std::string(R"({"5": [)") + instance + "]}"; }

std::vector<BadInput> JsonCases(const std::string& d) {
  const std::string gt = d + "/scene_gt.json", cam = d + "/scene_camera.json", info = d + "/scene_gt_info.json";
  const std::string models = d + "/models_info.json", targets = d + "/targets.json", camera = d + "/camera.json";
  const auto gt_case = [gt](const std::string& name, const std::string& text, std::vector<std::string> words) {
    return BadInput{"scene_gt." + name, 1, words, [gt, text] {
                      WriteBytes(gt, text);
                      ReadSceneGt(gt, 3);
                    }};
  };
  const auto json_case = [](const std::string& name, const std::string& path, const std::string& text,
                            std::vector<std::string> words, std::function<void(const std::string&)> read) {
    return BadInput{name, 1, words, [path, text, read] {
                      WriteBytes(path, text);
                      read(path);
                    }};
  };
  const auto read_cam = [](const std::string& p) { ReadSceneCamera(p, 3); };
  const auto read_info = [](const std::string& p) { ReadSceneGtInfo(p, 3); };
  const auto read_models = [](const std::string& p) { ReadModelsInfo(p); };
  const auto read_targets = [](const std::string& p) { ReadTargets(p); };
  const auto read_camera = [](const std::string& p) { ReadDatasetCamera(p); };
  return {
      gt_case("Truncated", SceneGt(std::string(R"({"obj_id": 1, "cam_R_m2c": [)") + kR),
              {"scene_gt.json", "invalid JSON"}),
      gt_case("Empty", "", {"scene_gt.json", "invalid JSON"}),
      gt_case("RWith8Numbers", SceneGt(R"({"obj_id": 1, "cam_R_m2c": [1,0,0,0,1,0,0,0], "cam_t_m2c": [0,0,500]})"),
              {"scene_gt.json", "cam_R_m2c"}),
      gt_case("TWithAString", SceneGt(R"({"obj_id": 1, "cam_R_m2c": [1,0,0,0,1,0,0,0,1], "cam_t_m2c": [0,0,"a"]})"),
              {"scene_gt.json", "cam_t_m2c"}),
      gt_case("TOverflows", SceneGt(R"({"obj_id": 1, "cam_R_m2c": [1,0,0,0,1,0,0,0,1], "cam_t_m2c": [0,0,1e999]})"),
              {"scene_gt.json"}),
      gt_case("RNotARotation", SceneGt(R"({"obj_id": 1, "cam_R_m2c": [1,0,0,0,2,0,0,0,1], "cam_t_m2c": [0,0,1]})"),
              {"scene_gt.json", "cam_R_m2c"}),
      gt_case("NoObjId", SceneGt(R"({"cam_R_m2c": [1,0,0,0,1,0,0,0,1], "cam_t_m2c": [0,0,1]})"),
              {"scene_gt.json", "obj_id"}),
      gt_case("ImageKeyNotAnId", R"({"five": []})", {"scene_gt.json", "five"}),
      gt_case("TopLevelArray", "[1, 2]", {"scene_gt.json"}),
      json_case("scene_camera.NoCamK", cam, R"({"5": {"depth_scale": 1.0}})", {"scene_camera.json", "cam_K"}, read_cam),
      json_case("scene_camera.Skew", cam, R"({"5": {"cam_K": [500, 1, 320, 0, 500, 240, 0, 0, 1]}})",
                {"scene_camera.json", "cam_K"}, read_cam),
      json_case("scene_camera.NegativeFocal", cam, R"({"5": {"cam_K": [-500, 0, 320, 0, 500, 240, 0, 0, 1]}})",
                {"scene_camera.json", "cam_K"}, read_cam),
      json_case("scene_gt_info.BboxOf3", info, R"({"5": [{"bbox_obj": [1,2,3], "bbox_visib": [1,2,3,4]}]})",
                {"scene_gt_info.json", "bbox_obj"}, read_info),
      json_case("models_info.NoDiameter", models, R"({"1": {"min_x": 0}})", {"models_info.json", "diameter"},
                read_models),
      json_case("models_info.NegativeDiameter", models,
                R"({"1": {"diameter": -3, "min_x": 0, "min_y": 0, "min_z": 0, "size_x": 1, "size_y": 1, "size_z": 1}})",
                {"models_info.json", "diameter"}, read_models),
      json_case("models_info.KeyNotAnId", models, R"({"abc": {"diameter": 3}})", {"models_info.json", "abc"},
                read_models),
      json_case("targets.NoInstCount", targets, R"([{"scene_id": 1, "im_id": 3, "obj_id": 5}])",
                {"targets.json", "inst_count"}, read_targets),
      json_case("targets.Truncated", targets, R"([{"scene_id": 1, "im_id": 3, "obj_id": 5, "inst_count": 2})",
                {"targets.json", "invalid JSON"}, read_targets),
      json_case("camera.NoHeight", camera, R"({"cx": 1, "cy": 2, "fx": 3, "fy": 4, "width": 10})",
                {"camera.json", "height"}, read_camera),
      json_case("camera.NegativeWidth", camera, R"({"cx": 1, "cy": 2, "fx": 3, "fy": 4, "width": -10, "height": 5})",
                {"camera.json", "width"}, read_camera),
      BadInput{"scene_gt.IsADirectory",
               1,
               {"scene_gt.json", "is a directory"},
               [d] {
                 EnsureDirectory(d + "/dir/scene_gt.json");
                 ReadSceneGt(d + "/dir/scene_gt.json", 3);
               }},
      BadInput{"scene.GtImageWithoutCamera",
               1,
               {"scene_camera.json", "6"},
               [d] {
                 const std::string s = d + "/scene";
                 EnsureDirectory(s);
                 WriteBytes(s + "/scene_camera.json", R"({"5": {"cam_K": [500, 0, 320, 0, 500, 240, 0, 0, 1]}})");
                 WriteBytes(s + "/scene_gt.json",
                            R"({"6": [{"obj_id": 1, "cam_R_m2c": [1,0,0,0,1,0,0,0,1], "cam_t_m2c": [0,0,1]}]})");
                 ReadScene(s, 3);
               }},
  };
}

TEST_CASE("Robustness.BopJson", "[robustness]") {
  testing::TempDir dir;
  CHECK(testing::CheckCatalogue(JsonCases(dir.path())) >= 20);
}

std::vector<BadInput> CsvCases(const std::string& d) {
  const std::string header = "scene_id,im_id,obj_id,score,R,t,time\n";
  const std::string r = "1 0 0 0 1 0 0 0 1", t = "0 0 500";
  const auto csv = [d](const std::string& name, const std::string& text, std::vector<std::string> words) {
    const std::string path = d + "/" + name + ".csv";
    return BadInput{"results_csv." + name, 1, words, [path, text] {
                      WriteBytes(path, text);
                      ReadResultsCsv(path);
                    }};
  };
  const auto row = [&](const std::string& line) { return header + line + "\n"; };
  return {
      csv("Empty", "", {"Empty.csv", "empty file"}),
      csv("WrongHeader", "scene,im,obj\n", {"WrongHeader.csv", "line 1", "header"}),
      csv("SixFields", row("1,2,3,0.5," + r + "," + t), {"SixFields.csv", "line 2", "7 comma-separated"}),
      csv("RWith8", row("1,2,3,0.5,1 0 0 0 1 0 0 0," + t + ",-1"), {"RWith8.csv", "line 2", "'R'", "9 numbers"}),
      csv("RNotARotation", row("1,2,3,0.5,2 0 0 0 1 0 0 0 1," + t + ",-1"),
          {"RNotARotation.csv", "'R'", "not a rotation"}),
      csv("TInfinite", row("1,2,3,0.5," + r + ",0 0 inf,-1"), {"TInfinite.csv", "'t'", "finite"}),
      csv("NegativeSceneId", row("-1,2,3,0.5," + r + "," + t + ",-1"),
          {"NegativeSceneId.csv", "scene_id", "non-negative"}),
      csv("FractionalImId", row("1,2.5,3,0.5," + r + "," + t + ",-1"), {"FractionalImId.csv", "im_id"}),
      csv("ScoreNotANumber", row("1,2,3,abc," + r + "," + t + ",-1"), {"ScoreNotANumber.csv", "score", "'abc'"}),
      csv("TruncatedRow", row("1,2,3,0.5," + r + "," + t + ",-1") + "1,2,3,0.5," + r + ",0 0",
          {"TruncatedRow.csv", "line 3"}),
      BadInput{"results_csv.IsADirectory",
               1,
               {"is a directory"},
               [d] {
                 EnsureDirectory(d + "/results_dir.csv");
                 ReadResultsCsv(d + "/results_dir.csv");
               }},
      BadInput{"results_csv.Missing", 1, {"nope.csv"}, [d] { ReadResultsCsv(d + "/nope.csv"); }},
  };
}

TEST_CASE("Robustness.ResultsCsv", "[robustness]") {
  testing::TempDir dir;
  CHECK(testing::CheckCatalogue(CsvCases(dir.path())) >= 12);
}

TEST_CASE("Robustness.ResultsCsvHeaderEscapesAreNotEchoed", "[robustness]") {
  testing::TempDir dir;
  WriteBytes(dir.File("esc.csv"), "\x1b]0;pwned\x07\x1b[2Jscene\n");
  try {
    ReadResultsCsv(dir.File("esc.csv"));
    FAIL("no error");
  } catch (const IoError& e) {
    const std::string m = e.what();
    CHECK(m.find('\x1b') == std::string::npos);
    CHECK(m.find('\x07') == std::string::npos);
    CHECK_THAT(m, Catch::Contains("\\x1b]0;pwned\\x07\\x1b[2Jscene"));
  }
}

// Frames of a split that do not fit its annotations (the refine, sweep and training readers).
std::vector<BadInput> FrameCases(const std::string& d) {
  const std::string root = d + "/ds";
  testing::MakeTinyDataset(root, 2);
  const std::string scene = root + "/test/000001";
  const Intrinsics k{572.4, 573.6, 325.3, 242.0};
  const auto estimate = [](int scene_id, int im_id) {
    PoseEstimate e;
    e.scene_id = scene_id, e.im_id = im_id, e.obj_id = 1, e.line_no = 4;
    return e;
  };
  return {
      BadInput{"frame.RgbSmallerThanCamera",
               1,
               {"000000.png", "320 x 240", "expected 640 x 480", "camera.json"},
               [=] {
                 WriteImage(cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(9)), d + "/000000.png");
                 ReadFrameRgb(d + "/000000.png", k, DatasetImageSize(root));
               }},
      BadInput{"frame.PrincipalPointOutsideImage",
               1,
               {"small.png", "principal point", "640 x 484"},
               [=] {
                 WriteImage(cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(9)), d + "/small.png");
                 ReadFrameRgb(d + "/small.png", Intrinsics{500, 500, 320, 242}, std::nullopt);
               }},
      BadInput{"frame.MaskVisibOfAnotherSize",
               1,
               {"000000_000000.png", "320 x 240", "expected 640 x 480", "rgb/000000.png"},
               [=] {
                 WriteImage(cv::Mat(240, 320, CV_8UC1, cv::Scalar::all(0)), scene + "/mask_visib/000000_000000.png");
                 ReadFrameMask(scene + "/mask_visib/000000_000000.png", cv::Size(640, 480), scene + "/rgb/000000.png");
               }},
      BadInput{"frame.ImageNotInSplit",
               1,
               {"p.csv: line 4", "scene 1", "image 7", "no image 7"},
               [=] {
                 const BopDataset ds(root);
                 CheckEstimatesInSplit(ds, "test", {estimate(1, 0), estimate(1, 7)}, "p.csv");
               }},
      BadInput{"frame.SceneNotInSplit",
               1,
               {"p.csv: line 4", "scene 9", "no scene 9"},
               [=] {
                 const BopDataset ds(root);
                 CheckEstimatesInSplit(ds, "test", {estimate(9, 0)}, "p.csv");
               }},
      BadInput{"frame.CameraWidthNotAnInteger",
               1,
               {"camera.json", "width"},
               [=] {
                 WriteBytes(d + "/cam/camera.json", R"({"width": "wide", "height": 480})");
                 DatasetImageSize(d + "/cam");
               }},
  };
}

TEST_CASE("Robustness.Frames", "[robustness]") {
  testing::TempDir dir;
  EnsureDirectory(dir.File("cam"));
  CHECK(testing::CheckCatalogue(FrameCases(dir.path())) >= 6);
}

}  // namespace
}  // namespace ppc

// The BOP 19 metrics of `ppc_eval score` against tools/check_bop_metrics.py, an independent numpy
// implementation of BOP's formulas, on random small BOP datasets: real model PLYs, depth PNGs (the
// GT scene rendered by the EGL renderer, with a background, holes and noise), scene_gt_info with
// some instances below 10 % visibility, random estimates near the ground truth (symmetric twins
// included). The checker decodes the depth PNGs itself and uses ppc's dumped depth renders.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/geometry/so3.h"
#include "core/io/bop/depth.h"
#include "core/io/bop/results_csv.h"
#include "core/io/mesh.h"
#include "core/metrics/bop_errors.h"
#include "core/render/renderer.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "eval/score_command.h"
#include "tests/support/synthetic_bop.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

using Catch::Matchers::Contains;
constexpr int kWidth = 160, kHeight = 120;

// A closed box (8 vertices, 12 outward triangles) with half-sizes h, its vertices displaced by `jitter`.
Mesh Box(const Eigen::Vector3d& h, const Eigen::Matrix<double, 3, 8>& jitter) {
  Mesh m;
  m.vertices.resize(3, 8);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d c((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(), (i & 4 ? 1 : -1) * h.z());
    m.vertices.col(i) = (c + jitter.col(i)).cast<float>();
  }
  m.faces.resize(3, 12);
  m.faces << 0, 0, 4, 4, 0, 0, 2, 2, 0, 0, 1, 1,  //
      2, 3, 5, 7, 1, 5, 3, 7, 4, 6, 5, 7,         //
      3, 1, 7, 6, 5, 4, 7, 6, 6, 2, 7, 3;
  m.colors = Eigen::Matrix3Xf::Constant(3, 8, 0.5f);
  m.ComputeNormals();
  return m;
}

// A closed cylinder about z (radius r, half-height h, n segments).
Mesh Cylinder(double r, double h, int n) {
  Mesh m;
  m.vertices.resize(3, 2 * n + 2);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    m.vertices.col(i) << r * std::cos(a), r * std::sin(a), -h;
    m.vertices.col(n + i) << r * std::cos(a), r * std::sin(a), h;
  }
  m.vertices.col(2 * n) << 0, 0, -h;
  m.vertices.col(2 * n + 1) << 0, 0, h;
  m.faces.resize(3, 4 * n);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    m.faces.col(4 * i) << i, j, n + j;
    m.faces.col(4 * i + 1) << i, n + j, n + i;
    m.faces.col(4 * i + 2) << 2 * n, j, i;
    m.faces.col(4 * i + 3) << 2 * n + 1, n + i, n + j;
  }
  m.colors = Eigen::Matrix3Xf::Constant(3, m.vertices.cols(), 0.5f);
  m.ComputeNormals();
  return m;
}

// Object 1: a jittered (asymmetric) box; 2: a box with a 180-deg symmetry about z; 3: a cylinder.
std::map<int, Mesh> MakeModels(Rng& rng, const std::string& root, ModelsInfo* info) {
  std::map<int, Mesh> meshes;
  Eigen::Matrix<double, 3, 8> jitter;
  for (int i = 0; i < 24; ++i) jitter(i) = Uniform(rng, -8, 8);
  meshes[1] = Box(Eigen::Vector3d(40, 25, 18), jitter);
  meshes[2] = Box(Eigen::Vector3d(35, 20, 15), Eigen::Matrix<double, 3, 8>::Zero());
  meshes[3] = Cylinder(20, 30, 24);
  testing::SyntheticBop bop(root);
  for (auto& [obj_id, m] : meshes) {
    ObjectInfo o;
    if (obj_id == 2) o.symmetries_discrete = {Rigid3d(ExpSO3(Eigen::Vector3d(0, 0, M_PI)), Eigen::Vector3d::Zero())};
    if (obj_id == 3) o.symmetries_continuous = {{Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::Zero()}};
    bop.AddObject(obj_id, m, o);
  }
  *info = bop.models_info();
  bop.Write();
  WriteFileAtomic(root + "/camera.json", nlohmann::json({{"width", kWidth}, {"height", kHeight}}).dump());
  return meshes;
}

// The frame's depth PNG: the GT instances rendered together before a wall at 900 mm, 0.3 mm noise,
// 3 % holes, stored as uint16 in units of depth_scale = 0.1 mm.
void WriteDepth(Rng& rng,
                Renderer& renderer,
                const std::map<int, int>& mesh_ids,
                const std::vector<GtInstance>& gts,
                const Intrinsics& k,
                const std::string& path) {
  RenderRequest r;
  for (const GtInstance& g : gts) r.items.push_back({mesh_ids.at(g.obj_id), g.cam_from_model, 1});
  r.k = k;
  r.width = kWidth;
  r.height = kHeight;
  r.want_rgb = false;
  r.want_depth = true;
  const cv::Mat depth = renderer.Render(r).depth;
  cv::Mat raw(depth.size(), CV_16UC1);
  for (int v = 0; v < depth.rows; ++v) {
    for (int u = 0; u < depth.cols; ++u) {
      const float z = depth.at<float>(v, u) > 0 ? depth.at<float>(v, u) : 900.f;
      const double mm = Bernoulli(rng, 0.03) ? 0.0 : z + Normal(rng, 0, 0.3);
      raw.at<uint16_t>(v, u) = static_cast<uint16_t>(std::lround(mm / 0.1));
    }
  }
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  REQUIRE(cv::imwrite(path, raw));
}

// An estimate of `gt`: near it (often a symmetric twin), sometimes far off.
Rigid3d RandomEstimate(Rng& rng, const ObjectInfo& info, const Rigid3d& gt) {
  const std::vector<Rigid3d> syms = BopSymmetryTransforms(info);
  const Rigid3d base = gt * syms[UniformInt(rng, 0, static_cast<int>(syms.size()) - 1)];
  const double scale = std::exp(Uniform(rng, std::log(0.5), std::log(40.0)));  // deg and mm
  const Eigen::Vector3d w = RandomUnitVector(rng);
  const Eigen::Vector3d dt(Normal(rng, 0, scale), Normal(rng, 0, scale), Normal(rng, 0, 2 * scale));
  return Rigid3d(ExpSO3(w * DegToRad(scale)) * base.rotation, base.translation + dt);
}

void MakeRandomDataset(Rng& rng, const std::string& root, const std::string& results) {
  ModelsInfo info;
  const std::map<int, Mesh> meshes = MakeModels(rng, root, &info);
  RendererOptions ro;
  Renderer renderer(ro);
  std::map<int, int> mesh_ids;
  for (const auto& [obj_id, m] : meshes) mesh_ids[obj_id] = renderer.AddMesh(m);
  std::vector<PoseEstimate> estimates;
  for (int scene_id = 1; scene_id <= 2; ++scene_id) {
    Scene scene;
    scene.scene_id = scene_id;
    for (int im_id = 0; im_id < 3; ++im_id) {
      const Intrinsics k{Uniform(rng, 190, 210), Uniform(rng, 190, 210), Uniform(rng, 76, 84), Uniform(rng, 56, 64)};
      scene.camera[im_id] = CameraInfo{k, 0.1};
      for (int i = UniformInt(rng, 2, 4); i > 0; --i) {
        GtInstance g;
        g.obj_id = UniformInt(rng, 1, 3);
        g.cam_from_model = Rigid3d(
            RandomRotation(rng), Eigen::Vector3d(Uniform(rng, -90, 90), Uniform(rng, -60, 60), Uniform(rng, 450, 700)));
        scene.gt[im_id].push_back(g);
        GtInfo gi;
        gi.visib_fract = Bernoulli(rng, 0.2) ? Uniform(rng, 0, 0.099) : Uniform(rng, 0.1, 1);
        scene.gt_info[im_id].push_back(gi);
        for (int e = UniformInt(rng, 0, 2); e > 0; --e) {
          const double score = Bernoulli(rng, 0.2) ? 0.5 : Uniform(rng, 0, 1);  // some ties
          estimates.push_back(
              {scene_id, im_id, g.obj_id, score, RandomEstimate(rng, info.at(g.obj_id), g.cam_from_model), -1});
        }
      }
      WriteDepth(rng, renderer, mesh_ids, scene.gt[im_id], k, DepthPath(root + "/test/" + SixDigits(scene_id), im_id));
    }
    WriteScene(scene, root + "/test/" + SixDigits(scene_id));
  }
  for (size_t i = estimates.size(); i > 1; --i)
    std::swap(estimates[i - 1], estimates[UniformInt(rng, 0, static_cast<int>(i) - 1)]);
  WriteResultsCsv(estimates, results);
}

void RunCli(std::vector<std::string> args) {
  CLI::App app{"ppc_eval"};
  app.require_subcommand(1);
  SetupScore(app);
  args.insert(args.begin(), "ppc_eval");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  app.parse(static_cast<int>(argv.size()), argv.data());
}

std::string Quote(const std::string& s) { return "'" + s + "'"; }

std::string Python() {
  if (const char* p = std::getenv("PPC_PYTHON")) return p;
  return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

int RunChecker(const std::string& root, const std::string& results, const std::string& json, const std::string& extra) {
  const std::string cmd = Python() + " " + Quote(testing::SourceDir() + "/tools/check_bop_metrics.py") + " --dataset " +
                          Quote(root) + " --split test --results " + Quote(results) + " --compare " + Quote(json) +
                          " " + extra;
  return std::system(cmd.c_str());
}

TEST_CASE("ScoreCommand.BopMetricsAgreeWithIndependentChecker", "[eval]") {
  std::map<std::string, double> sum;
  const char* env = std::getenv("PPC_CHECK_TRIALS");  // more random datasets for a longer check
  const int trials = env ? std::max(1, std::atoi(env)) : 3;
  for (int trial = 0; trial < trials; ++trial) {
    Rng rng = testing::SeededRng("ScoreCommand.BopMetricsAgreeWithIndependentChecker" + std::to_string(trial));
    testing::TempDir dir;
    const std::string root = dir.path(), results = dir.File("results.csv"), json = dir.File("scores.json");
    MakeRandomDataset(rng, root, results);
    RunCli({"score", "--dataset", root, "--split", "test", "--results", results, "--json", json, "--instances",
            dir.File("inst.csv"), "--vsd-dump", dir.File("dump"), "--bop", "on"});
    const std::string extra = "--vsd-dump " + Quote(dir.File("dump")) + " --instances " + Quote(dir.File("inst.csv"));
    CHECK(RunChecker(root, results, json, extra) == 0);
    nlohmann::json j = nlohmann::json::parse(std::ifstream(json));
    // One CSV row per scored instance, plus the header.
    std::ifstream inst(dir.File("inst.csv"));
    int lines = 0;
    for (std::string line; std::getline(inst, line);) ++lines;
    CHECK(lines == 1 + j["mean"]["instances"].get<int>());
    for (const char* key : {"ar_vsd", "ar_mssd", "ar_mspd", "ar"}) sum[key] += j["mean"][key].get<double>();
    // The checker notices one changed AR.
    j["1"]["ar_mssd"] = j["1"]["ar_mssd"].get<double>() + 1e-3;
    std::ofstream(dir.File("tampered.json")) << j.dump();
    CHECK(RunChecker(root, results, dir.File("tampered.json"), "--vsd-dump " + Quote(dir.File("dump"))) != 0);
  }
  // Mixed outcomes: neither everything nor nothing passes.
  for (const auto& [key, value] : sum) {
    INFO(key);
    CHECK(value / trials > 5.0);
    CHECK(value / trials < 95.0);
  }
}

TEST_CASE("ScoreCommand.BopMetricsUnavailable", "[eval]") {
  Rng rng = testing::SeededRng("ScoreCommand.BopMetricsUnavailable");
  testing::TempDir dir;
  const std::string root = dir.path(), results = dir.File("results.csv"), json = dir.File("scores.json");
  MakeRandomDataset(rng, root, results);
  RunCli({"score", "--dataset", root, "--split", "test", "--results", results, "--json", json, "--no-vsd"});
  nlohmann::json j = nlohmann::json::parse(std::ifstream(json));
  CHECK(j["mean"]["ar_vsd"].is_null());
  CHECK(j["mean"]["ar"].is_null());
  CHECK(j["mean"]["ar_mssd"].is_number());
  CHECK(RunChecker(root, results, json, "") == 0);  // MSSD / MSPD agree without VSD too
  // No depth folder: VSD null (with a warning), the rest scored.
  std::filesystem::rename(root + "/test/000002/depth", root + "/depth_away");
  RunCli(
      {"score", "--dataset", root, "--split", "test", "--results", results, "--json", json, "--out", dir.File("out")});
  j = nlohmann::json::parse(std::ifstream(json));
  CHECK(j["mean"]["ar_vsd"].is_null());
  CHECK(j["1"]["ar_mspd"].is_number());
  std::ifstream md(dir.File("out/scores.md"));
  const std::string table((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  CHECK_THAT(table, Contains("### AR_VSD (BOP19)") && Contains("| - |"));
  CHECK(std::filesystem::exists(dir.File("out/instances_results.csv")));
  // A missing depth image in an existing depth/ folder is an error naming it; nothing is written.
  std::filesystem::rename(root + "/depth_away", root + "/test/000002/depth");
  std::filesystem::remove(root + "/test/000002/depth/000001.png");
  REQUIRE_THROWS_WITH(
      RunCli({"score", "--dataset", root, "--split", "test", "--results", results, "--json", dir.File("never.json")}),
      Contains("000002/depth/000001.png"));
  CHECK_FALSE(std::filesystem::exists(dir.File("never.json")));
  // --bop on without scene_gt_info.json: an error naming the file; auto: null.
  std::filesystem::remove(root + "/test/000001/scene_gt_info.json");
  REQUIRE_THROWS_WITH(RunCli({"score", "--dataset", root, "--split", "test", "--results", results, "--bop", "on",
                              "--no-vsd", "--json", dir.File("never.json")}),
                      Contains("000001/scene_gt_info.json is missing"));
  CHECK_FALSE(std::filesystem::exists(dir.File("never.json")));
  RunCli({"score", "--dataset", root, "--split", "test", "--results", results, "--json", json, "--no-vsd"});
  CHECK(nlohmann::json::parse(std::ifstream(json))["mean"]["ar_mssd"].is_null());
  REQUIRE_THROWS_WITH(
      RunCli({"score", "--dataset", root, "--split", "test", "--results", results, "--mssd-th", "0.1,-1"}),
      Contains("positive"));
}

}  // namespace
}  // namespace ppc

// `ppc_eval score` against tools/check_score.py, an independent python implementation of the
// metric definitions, on random small BOP datasets with estimates placed just either side of every
// threshold (0.3-5 % away, so both sides are clear of rounding). The command line is parsed by the
// same SetupScore the ppc_eval executable registers.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/geometry/so3.h"
#include "core/io/bop/results_csv.h"
#include "core/io/bop/targets.h"
#include "core/io/mesh.h"
#include "core/metrics/pose_error.h"
#include "core/util/errors.h"
#include "eval/score_command.h"
#include "tests/support/synthetic_bop.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

using Catch::Matchers::Contains;

// Object 1 asymmetric, 2 with a discrete 180-deg symmetry about z, 3 with a continuous one about z.
ModelsInfo MakeModels(Rng& rng, testing::SyntheticBop* bop, std::map<int, Eigen::Matrix3Xd>* points) {
  for (int obj_id = 1; obj_id <= 3; ++obj_id) {
    Mesh m;
    const int n = 3 * UniformInt(rng, 60, 100);
    m.vertices.resize(3, n);
    const Eigen::Vector3d radii(Uniform(rng, 30, 60), Uniform(rng, 20, 50), Uniform(rng, 15, 40));
    for (int i = 0; i < n; ++i) m.vertices.col(i) = (RandomUnitVector(rng).cwiseProduct(radii)).cast<float>();
    m.faces.resize(3, n / 3);
    for (int f = 0; f < n / 3; ++f) m.faces.col(f) << 3 * f, 3 * f + 1, 3 * f + 2;
    m.colors = Eigen::Matrix3Xf::Constant(3, n, 0.5f);
    m.ComputeNormals();
    (*points)[obj_id] = m.vertices.cast<double>();
    ObjectInfo o;
    if (obj_id == 2) o.symmetries_discrete = {Rigid3d(ExpSO3(Eigen::Vector3d(0, 0, M_PI)), Eigen::Vector3d(0, 0, 0))};
    if (obj_id == 3) o.symmetries_continuous = {{Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, 5)}};
    bop->AddObject(obj_id, m, o);
  }
  return bop->models_info();
}

// Finds s in [0, hi] with f(s) = target by bisection (f(0) < target < f(hi) assumed; else hi).
template <class F>
double Bisect(F f, double target, double hi) {
  double lo = 0;
  if (f(hi) < target) return hi;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// An estimate of `gt` whose error for a randomly chosen metric lies 0.3-5 % off its threshold.
Rigid3d NearThreshold(
    Rng& rng, const ObjectInfo& info, const Eigen::Matrix3Xd& pts, const Intrinsics& k, const Rigid3d& gt) {
  const std::vector<Rigid3d> syms = info.SymmetryTransforms(1.0);
  const Rigid3d base = gt * syms[UniformInt(rng, 0, static_cast<int>(syms.size()) - 1)];
  const double side = Bernoulli(rng, 0.5) ? 1.0 : -1.0;
  const double factor = 1.0 + side * Uniform(rng, 0.003, 0.05);
  const Eigen::Vector3d w = RandomUnitVector(rng), u = RandomUnitVector(rng);
  const double mix = Uniform(rng, 0, 1);
  auto pose = [&](double s) {  // rotation s deg about w, translation s * mix mm along u
    return Rigid3d(ExpSO3(w * DegToRad(s)) * base.rotation, base.translation + s * mix * u);
  };
  switch (UniformInt(rng, 0, 4)) {
    case 0:  // ADD (pure translation: ADD = |offset|) or ADD-S
      if (info.IsSymmetric()) {
        const PointKdTree tree(pts);
        return pose(
            Bisect([&](double s) { return AddSError(tree, pts, pose(s), gt); }, 0.1 * info.diameter_mm * factor, 90));
      }
      return Rigid3d(base.rotation, base.translation + 0.1 * info.diameter_mm * factor * u);
    case 1:  // reproj(-s)
      return pose(Bisect([&](double s) { return ReprojSError(k, pts, syms, pose(s), gt); }, 5.0 * factor, 90));
    case 2:  // rotation near 5 deg, translation well inside
      return Rigid3d(ExpSO3(w * DegToRad(5.0 * factor)) * base.rotation, base.translation + Uniform(rng, 0, 40) * u);
    case 3:  // translation near 50 mm, rotation well inside
      return Rigid3d(ExpSO3(w * DegToRad(Uniform(rng, 0, 4))) * base.rotation, base.translation + 50.0 * factor * u);
    default:  // far off
      return Rigid3d(RandomRotation(rng), gt.translation + Eigen::Vector3d(Normal(rng, 0, 80), Normal(rng, 0, 80), 0));
  }
}

struct Generated {
  std::string root, results, targets;
};

Generated MakeRandomDataset(Rng& rng, const std::string& root) {
  std::map<int, Eigen::Matrix3Xd> points;
  testing::SyntheticBop bop(root);
  const ModelsInfo info = MakeModels(rng, &bop, &points);
  std::vector<PoseEstimate> estimates;
  std::vector<Target> targets;
  for (int scene_id = 1; scene_id <= 3; ++scene_id) {
    for (int im_id = 0; im_id < 4; ++im_id) {
      const double f = Uniform(rng, 500, 700);
      const Intrinsics k{f, f * Uniform(rng, 0.98, 1.02), Uniform(rng, 300, 340), Uniform(rng, 220, 260)};
      testing::SyntheticImage image(k);
      const int count = UniformInt(rng, 1, 4);
      std::map<int, int> per_object;
      for (int i = 0; i < count; ++i) {
        GtInstance g;
        g.obj_id = UniformInt(rng, 1, 3);
        g.cam_from_model =
            Rigid3d(RandomRotation(rng),
                    Eigen::Vector3d(Uniform(rng, -150, 150), Uniform(rng, -100, 100), Uniform(rng, 500, 1000)));
        image.gt.push_back(g);
        ++per_object[g.obj_id];
        if (!Bernoulli(rng, 0.85)) continue;  // this instance may get no estimate
        for (int e = UniformInt(rng, 1, 2); e > 0; --e) {
          const double score = Bernoulli(rng, 0.2) ? 0.5 : Uniform(rng, 0, 1);  // some ties
          estimates.push_back({scene_id, im_id, g.obj_id, score,
                               NearThreshold(rng, info.at(g.obj_id), points.at(g.obj_id), k, g.cam_from_model), -1});
        }
      }
      for (const auto& [obj_id, n] : per_object) {
        if (Bernoulli(rng, 0.7)) targets.push_back({scene_id, im_id, obj_id, n});
      }
      bop.AddImage("test", scene_id, im_id, image);
    }
  }
  bop.Write();
  // Shuffle the file order so scores, not positions, decide.
  for (size_t i = estimates.size(); i > 1; --i)
    std::swap(estimates[i - 1], estimates[UniformInt(rng, 0, static_cast<int>(i) - 1)]);
  Generated g{root, root + "/results.csv", root + "/targets.json"};
  WriteResultsCsv(estimates, g.results);
  WriteTargets(targets, g.targets);
  return g;
}

int RunCli(std::vector<std::string> args) {
  CLI::App app{"ppc_eval"};
  app.require_subcommand(1);
  SetupScore(app);
  args.insert(args.begin(), "ppc_eval");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  app.parse(static_cast<int>(argv.size()), argv.data());
  return 0;
}

std::string Quote(const std::string& s) { return "'" + s + "'"; }

// The Debian interpreter (python3-numpy from tools/install_deps.sh), not whatever python3 is first on PATH.
std::string Python() {
  if (const char* p = std::getenv("PPC_PYTHON")) return p;
  return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

int RunChecker(const Generated& g, const std::string& ppc_json, const std::string& extra) {
  const std::string cmd = Python() + " " + Quote(testing::SourceDir() + "/tools/check_score.py") + " --dataset " +
                          Quote(g.root) + " --split test --results " + Quote(g.results) + " --compare " +
                          Quote(ppc_json) + " " + extra;
  return std::system(cmd.c_str());
}

TEST_CASE("ScoreCommand.AgreesWithIndependentChecker", "[eval]") {
  std::map<std::string, double> recall_sum;
  const int trials = 3;
  for (int trial = 0; trial < trials; ++trial) {
    Rng rng = testing::SeededRng("ScoreCommand.AgreesWithIndependentChecker" + std::to_string(trial));
    testing::TempDir dir;
    const Generated g = MakeRandomDataset(rng, dir.path());
    const std::string json = dir.File("scores.json");
    RunCli({"score", "--dataset", g.root, "--split", "test", "--results", g.results, "--json", json});
    CHECK(RunChecker(g, json, "") == 0);
    nlohmann::json j = nlohmann::json::parse(std::ifstream(json));
    for (const auto& [key, value] : j["mean"].items()) {
      if (!value.is_null()) recall_sum[key] += value.get<double>();
    }
    CHECK(j["mean"]["ar"].is_null());  // no scene_gt_info.json: BOP metrics reported null (auto)
    // The checker notices a single changed recall.
    j["mean"]["reproj_s_5px"] = j["mean"]["reproj_s_5px"].get<double>() + 1e-9;
    std::ofstream(dir.File("tampered.json")) << j.dump();
    CHECK(RunChecker(g, dir.File("tampered.json"), "") != 0);
    RunCli({"score", "--dataset", g.root, "--split", "test", "--results", g.results, "--targets", g.targets, "--json",
            json, "--table", "csv"});
    CHECK(RunChecker(g, json, "--targets " + Quote(g.targets)) == 0);
    RunCli({"score", "--dataset", g.root, "--split", "test", "--results", g.results, "--obj", "1,3", "--symmetric", "1",
            "--json", json, "--table", "latex"});
    CHECK(RunChecker(g, json, "--objects 1,3 --symmetric 1") == 0);
  }
  // Recalls are mixed (estimates straddle the thresholds), neither all 0 nor all 100.
  for (const char* key : {"add_s_0.1d", "add_0.1d", "reproj_5px", "reproj_s_5px", "cm5_deg5", "cm5_deg5_s"}) {
    INFO(key);
    CHECK(recall_sum[key] / trials > 2.0);
    CHECK(recall_sum[key] / trials < 98.0);
  }
}

TEST_CASE("ScoreCommand.OutputsAndBadInput", "[eval]") {
  Rng rng = testing::SeededRng("ScoreCommand.OutputsAndBadInput");
  testing::TempDir dir;
  const Generated g = MakeRandomDataset(rng, dir.path());
  const std::string out = dir.File("out");
  std::filesystem::copy_file(g.results, dir.File("refined.csv"));
  RunCli({"score", "--dataset", g.root, "--split", "test", "--results", g.results, "--results", dir.File("refined.csv"),
          "--out", out});
  for (const char* f : {"scores.json", "scores.md", "scores.tex", "scores.csv"}) {
    CHECK(std::filesystem::exists(out + "/" + f));
  }
  const std::string bad = dir.File("bad.csv");
  WriteResultsCsv({PoseEstimate{1, 0, 9, 1.0, Rigid3d(), -1}}, bad);
  const std::string json = dir.File("bad.json");
  REQUIRE_THROWS_WITH(RunCli({"score", "--dataset", g.root, "--split", "test", "--results", g.results, "--results", bad,
                              "--json", json, "--out", dir.File("out2")}),
                      Contains("bad.csv: line 2 (scene 1, image 0): field 'obj_id': object 9 has no model"));
  CHECK_FALSE(std::filesystem::exists(json));  // nothing written
  CHECK_FALSE(std::filesystem::exists(dir.File("out2")));
  // The deprecated --objects still selects objects.
  const std::string alias = dir.File("alias.json");
  RunCli({"score", "--dataset", g.root, "--split", "test", "--results", g.results, "--objects", "2", "--json", alias});
  const nlohmann::json a = nlohmann::json::parse(std::ifstream(alias));
  CHECK(a.size() == 2);  // object 2 and the mean
  CHECK(a.contains("2"));
  REQUIRE_THROWS_WITH(RunCli({"score", "--dataset", g.root, "--split", "val", "--results", g.results}),
                      Contains("no split folder"));
  REQUIRE_THROWS_WITH(
      RunCli({"score", "--dataset", g.root, "--split", "test", "--results", g.results, "--table", "html"}),
      Contains("--table: expected one of md, latex, csv, got 'html'"));
}

}  // namespace
}  // namespace ppc

#include "eval/sweep_command.h"

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <sstream>

#include "core/cli/cli_app.h"
#include "core/geometry/reprojection.h"
#include "core/geometry/so3.h"
#include "core/io/bop/dataset.h"
#include "core/io/bop/frame_images.h"
#include "core/io/image.h"
#include "core/plot/plot.h"
#include "core/refine/oracle_error.h"
#include "core/util/check.h"
#include "core/util/config.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "core/util/logging.h"
#include "eval/eval_objects.h"

namespace ppc {
namespace {

constexpr int kMaxSweepPoints = 100001;  // poses per frame (each rendered): 2 range / step + 1

struct FrameSpec {
  int scene_id, im_id, obj_id;
};

FrameSpec ParseFrame(const std::string& text) {
  FrameSpec f{};
  char c1 = 0, c2 = 0;
  std::istringstream is(text);
  if (!(is >> f.scene_id >> c1 >> f.im_id >> c2 >> f.obj_id) || c1 != ':' || c2 != ':' || !(is >> std::ws).eof() ||
      f.scene_id < 0 || f.im_id < 0 || f.obj_id < 1) {
    throw UsageError("--frames: expected scene:im:obj (non-negative ids, obj >= 1), got '" + text + "'");
  }
  return f;
}

Eigen::Vector3d Axis(SweepAxis axis) {
  if (axis == SweepAxis::kX) return Eigen::Vector3d::UnitX();
  if (axis == SweepAxis::kY) return Eigen::Vector3d::UnitY();
  return Eigen::Vector3d::UnitZ();
}

void SweepFrame(const SweepCommandOptions& args,
                const EvalConfig& config,
                const BopDataset& dataset,
                const FrameSpec& spec,
                EvalObject& object) {
  const Scene& scene = dataset.LoadScene(args.split, spec.scene_id);
  const auto gt_it = scene.gt.find(spec.im_id);
  const GtInstance* gt = nullptr;
  if (gt_it != scene.gt.end()) {
    for (const GtInstance& g : gt_it->second) {
      if (g.obj_id == spec.obj_id && gt == nullptr) gt = &g;
    }
  }
  if (gt == nullptr) {
    throw IoError(fmt::format("scene {} image {}: no ground truth of object {} in {}", spec.scene_id, spec.im_id,
                              spec.obj_id, dataset.SceneDir(args.split, spec.scene_id)));
  }
  const Intrinsics k = FrameCamera(scene, dataset.SceneDir(args.split, spec.scene_id), spec.im_id).k;
  const cv::Mat rgb =
      ReadFrameRgb(dataset.RgbPath(args.split, spec.scene_id, spec.im_id), k, DatasetImageSize(dataset.root()));
  std::vector<double> angles;
  std::vector<Rigid3d> poses;
  const bool depth = args.axis == SweepAxis::kDepth;
  for (double a = -args.range_deg; a <= args.range_deg + 1e-9; a += args.step_deg) {
    angles.push_back(a);
    if (depth) {  // t scaled by 1 + a %: the centre's projection stays, the object moves along its ray
      poses.emplace_back(gt->cam_from_model.rotation, gt->cam_from_model.translation * (1.0 + a / 100.0));
    } else {
      poses.emplace_back(ExpSO3(Axis(args.axis) * DegToRad(a)) * gt->cam_from_model.rotation,
                         gt->cam_from_model.translation);
    }
  }
  std::unique_ptr<ErrorFunction> fn;
  if (object.critic) {
    fn = MakeCriticError(object, rgb, k, &gt->cam_from_model);
  } else {
    fn = std::make_unique<OracleErrorFunction>(
        k, object.points, object.model.diameter_mm, gt->cam_from_model, std::vector<Rigid3d>{},
        OracleErrorOptions{config.refine.zoom_scale, config.refine.reference_patch_size, config.oracle.max_points});
  }
  const std::vector<double> estimated = fn->Evaluate(poses);
  std::vector<double> truth;
  std::string csv = std::string(depth ? "depth_pct" : "angle_deg") + ",estimated_px,true_px\n";
  for (size_t i = 0; i < poses.size(); ++i) {
    truth.push_back(PatchReprojectionErrorPx(k, object.points, object.model.diameter_mm, config.refine.zoom_scale,
                                             config.refine.reference_patch_size, poses[i], gt->cam_from_model));
    csv += fmt::format("{:.6g},{:.6g},{:.6g}\n", angles[i], estimated[i], truth[i]);
  }
  const std::string stem = fmt::format("{}/sweep_{:06d}_{:06d}_{:06d}{}", args.out, spec.scene_id, spec.im_id,
                                       spec.obj_id, depth ? "_depth" : "");
  WriteFileAtomic(stem + ".csv", csv);
  const size_t best = std::min_element(estimated.begin(), estimated.end()) - estimated.begin();
  PlotContent plot;
  plot.series = {{args.critics == "oracle" ? "estimated (oracle)" : "estimated (critic)", angles, estimated,
                  cv::Scalar(30, 90, 200)},
                 {"true eq. (1)", angles, truth, cv::Scalar(0, 0, 0)}};
  plot.markers = {{angles[best], estimated[best],
                   fmt::format("est. min {:+.{}f} {}", angles[best], depth ? 1 : 0, depth ? "%" : "deg"),
                   cv::Scalar(200, 30, 30)}};
  const std::string what = depth ? "depth along the ray" : "rotation about camera " + EnumName(args.axis) + " axis";
  PlotSpec spec_png;
  spec_png.title = fmt::format("scene {} image {} object {}: {}", spec.scene_id, spec.im_id, spec.obj_id, what);
  spec_png.x_label = depth ? "depth change (%)" : "rotation (deg)";
  spec_png.y_label = fmt::format("error (px, {} patch)", config.refine.reference_patch_size);
  WritePlotPng({DrawPlot(spec_png, plot)}, stem + ".png");
  std::cout << fmt::format("ppc_eval sweep {}: estimated minimum at {:+.1f} {} ({:.2f} px), true error there {:.2f} px",
                           stem, angles[best], depth ? "%" : "deg", estimated[best], truth[best])
            << std::endl;
}

}  // namespace

void SweepCommandOptions::Check() const {
  PPC_CHECK_MSG(!dataset.empty(), "--dataset is required");
  PPC_CHECK_MSG(!out.empty(), "--out is required");
  PPC_CHECK_MSG(!frames.empty(), "--frames is required");
  PPC_CHECK_MSG(axis != SweepAxis::kDepth || range_deg < 100.0,
                "--axis depth: --range-deg (in percent) must be below 100");
  PPC_CHECK_GT(range_deg, 0.0);
  PPC_CHECK_GT(step_deg, 0.0);
  const double points = 2.0 * range_deg / step_deg + 1.0;  // checked before anything is allocated
  PPC_CHECK_MSG(points <= kMaxSweepPoints, fmt::format("--range-deg {:g} and --step-deg {:g} make {:.3g} sweep points, "
                                                       "more than {}; take a larger step",
                                                       range_deg, step_deg, points, kMaxSweepPoints));
  PPC_CHECK_MSG(axis == SweepAxis::kDepth || range_deg <= 180.0,
                "--range-deg is a half range of rotation: at most 180 degrees");
  for (const std::string& f : frames) ParseFrame(f);
}

int RunSweep(const SweepCommandOptions& options) {
  options.Check();
  const EvalConfig config = LoadOptions<EvalConfig>(options.config, options.overrides);
  EnsureDirectory(options.out);
  WriteResolvedConfig(config, options.out + "/resolved_config.yaml");
  const BopDataset dataset(options.dataset);
  std::vector<FrameSpec> specs;
  std::vector<int> ids;
  for (const std::string& f : options.frames) {
    specs.push_back(ParseFrame(f));
    if (std::find(ids.begin(), ids.end(), specs.back().obj_id) == ids.end()) ids.push_back(specs.back().obj_id);
  }
  std::unique_ptr<Renderer> renderer;
  if (options.critics != "oracle") renderer = std::make_unique<Renderer>(config.renderer);
  std::map<int, EvalObject> objects = LoadEvalObjects(dataset, ids, options.critics, config, renderer.get());
  for (const FrameSpec& s : specs) SweepFrame(options, config, dataset, s, objects.at(s.obj_id));
  return 0;
}

void SetupSweep(CLI::App& app) {
  auto opt = std::make_shared<SweepCommandOptions>();
  CLI::App* sub = app.add_subcommand("sweep", "estimated vs true error along a rotation (paper fig. 1)");
  sub->add_option("--config", opt->config, "YAML config (configs/eval/*.yaml)");
  sub->add_option("--set", opt->overrides, "config override key.path=value (repeatable)");
  sub->add_option("--dataset", opt->dataset, "BOP dataset root")->required();
  sub->add_option("--split", opt->split, "split folder");
  sub->add_option("--critics", opt->critics,
                  "folder of obj_XXXXXX/ critics, 'generic' (the shipped critic), a checkpoint file, or 'oracle'");
  sub->add_option("--frames", opt->frames, "scene:im:obj (repeatable / comma separated)")->required()->delimiter(',');
  AddEnumOption(sub, "--axis", &opt->axis, "camera axis of the rotation, or depth (along the ray)");
  sub->add_option("--range-deg", opt->range_deg, "half range, degrees (depth: percent)");
  sub->add_option("--step-deg", opt->step_deg, "step, degrees (depth: percent)");
  sub->add_option("--out", opt->out, "output folder")->required();
  sub->callback([opt]() {
    CheckCommandLine(*opt);
    RunSweep(*opt);
  });
}

}  // namespace ppc

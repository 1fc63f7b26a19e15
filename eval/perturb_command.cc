#include "eval/perturb_command.h"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include <iostream>
#include <map>
#include <memory>

#include "core/cli/cli_app.h"
#include "core/geometry/so3.h"
#include "core/io/bop/dataset.h"
#include "core/io/bop/results_csv.h"
#include "core/util/errors.h"
#include "core/util/logging.h"

namespace ppc {
namespace {

double Magnitude(double m, bool jitter, Rng& rng) { return jitter ? std::abs(Normal(rng, m, 0.25 * m)) : m; }

}  // namespace

void PerturbOptions::Check() const {
  if (dataset.empty()) throw UsageError("ppc_eval perturb: --dataset is required");
  if (out.empty()) throw UsageError("ppc_eval perturb: --out is required");
  if (!(rot_deg >= 0.0)) throw UsageError(fmt::format("ppc_eval perturb: --rot-deg must be >= 0, got {}", rot_deg));
  if (!(lateral_frac >= 0.0)) {
    throw UsageError(fmt::format("ppc_eval perturb: --lateral-frac must be >= 0, got {}", lateral_frac));
  }
  if (!(depth_frac >= 0.0 && depth_frac < 1.0)) {
    throw UsageError(fmt::format("ppc_eval perturb: --depth-frac must be in [0, 1), got {}", depth_frac));
  }
}

Rigid3d PerturbPose(const Rigid3d& gt, double diameter_mm, const PerturbOptions& options, Rng& rng) {
  Rigid3d pose = gt;
  const double angle = DegToRad(Magnitude(options.rot_deg, options.jitter, rng));
  pose.rotation = ExpSO3(RandomUnitVector(rng) * angle) * gt.rotation;
  const double phi = Uniform(rng, 0.0, 2.0 * M_PI);
  const double lateral = Magnitude(options.lateral_frac, options.jitter, rng) * diameter_mm;
  pose.translation.x() += lateral * std::cos(phi);
  pose.translation.y() += lateral * std::sin(phi);
  const double sign = Bernoulli(rng, 0.5) ? 1.0 : -1.0;
  const double depth = Magnitude(options.depth_frac, options.jitter, rng);
  // Scale along the line of sight so the lateral offset in the image is kept.
  pose.translation *= 1.0 + sign * std::min(depth, 0.9);
  return pose;
}

void SetupPerturb(CLI::App& app) {
  auto options = std::make_shared<PerturbOptions>();
  CLI::App* sub = app.add_subcommand("perturb", "proposals from perturbed ground truth (BOP CSV)");
  sub->add_option("--dataset", options->dataset, "BOP dataset root")->required();
  sub->add_option("--split", options->split, "split folder (test, train, ...)");
  sub->add_option("--out", options->out, "output results CSV (- : standard output)")->required();
  sub->add_option("--obj", options->objects, "object ids, comma separated (default: all)")
      ->delimiter(',')
      ->check(IntInRange(1, 999999));
  // Deprecated spelling, kept so that older scripts still run (docs/cli.md).
  sub->add_option("--objects", options->objects)->delimiter(',')->group("")->check(IntInRange(1, 999999));
  sub->add_option("--rot-deg", options->rot_deg, "rotation error, degrees");
  sub->add_option("--lateral-frac", options->lateral_frac, "lateral error / diameter");
  sub->add_option("--depth-frac", options->depth_frac, "relative depth error");
  sub->add_flag("--jitter", options->jitter, "draw magnitudes from |N(m, 0.25 m)|");
  sub->add_option("--seed", options->seed, "random seed")->check(SeedValue());
  sub->callback([options] { RunPerturb(*options); });
}

int RunPerturb(const PerturbOptions& options) {
  options.Check();
  const BopDataset dataset(options.dataset);
  std::map<int, int> instances_of;  // requested obj_id -> instances perturbed
  for (const int id : options.objects) {
    dataset.object_info(id);  // IoError naming models_info.json for an unknown object
    instances_of[id] = 0;
  }
  std::vector<PoseEstimate> out;
  for (const int scene_id : dataset.SceneIds(options.split)) {
    const Scene& scene = dataset.LoadScene(options.split, scene_id);
    for (const auto& [im_id, instances] : scene.gt) {
      for (size_t i = 0; i < instances.size(); ++i) {
        const GtInstance& inst = instances[i];
        if (!options.objects.empty() &&
            std::find(options.objects.begin(), options.objects.end(), inst.obj_id) == options.objects.end()) {
          continue;
        }
        Rng rng(DeriveSeed(options.seed, static_cast<uint64_t>(scene_id), static_cast<uint64_t>(im_id), i));
        PoseEstimate e;
        e.scene_id = scene_id;
        e.im_id = im_id;
        e.obj_id = inst.obj_id;
        e.score = 1.0;
        e.cam_from_model = PerturbPose(inst.cam_from_model, dataset.object_info(inst.obj_id).diameter_mm, options, rng);
        out.push_back(e);
        ++instances_of[inst.obj_id];
      }
    }
  }
  std::ostream& summary = SummaryStream({options.out});
  for (const auto& [id, count] : instances_of) {
    if (count == 0) {
      throw IoError(
          fmt::format("ppc_eval perturb: split '{}' of {} has no ground-truth instance of object {} "
                      "(--obj); nothing to perturb",
                      options.split, options.dataset, id));
    }
  }
  if (out.empty()) {
    throw IoError(fmt::format("ppc_eval perturb: split '{}' of {} has no ground-truth instances", options.split,
                              options.dataset));
  }
  WriteResultsCsv(out, options.out);
  summary << fmt::format("ppc_eval perturb: {} proposals ({:.1f} deg, {:.1f} % lateral, {:.1f} % depth) -> {}",
                         out.size(), options.rot_deg, 100 * options.lateral_frac, 100 * options.depth_frac, options.out)
          << std::endl;
  return 0;
}

}  // namespace ppc

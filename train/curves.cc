#include "train/curves.h"

#include <algorithm>

#include "core/plot/plot.h"
#include "core/util/check.h"

namespace ppc {

void WriteTrainingCurves(const std::vector<EpochRecord>& records, const std::string& path) {
  PPC_CHECK(!records.empty());
  PlotSeries loss{"train loss x100", {}, {}, {200, 60, 40}, PlotStyle::kLinePoints};
  PlotSeries mae{"val MAE / 10 px", {}, {}, {40, 120, 220}, PlotStyle::kLinePoints};
  PlotSeries rho{"val Spearman", {}, {}, {40, 160, 40}, PlotStyle::kLinePoints};
  PlotSeries rho_near{"val Spearman (<10 px)", {}, {}, {160, 40, 160}, PlotStyle::kLinePoints};
  for (const EpochRecord& r : records) {
    for (PlotSeries* s : {&loss, &mae, &rho, &rho_near}) s->x.push_back(r.epoch);
    loss.y.push_back(100.0 * r.train_loss);
    mae.y.push_back(r.val_mae_px / 10.0);
    rho.y.push_back(r.val_spearman);
    rho_near.y.push_back(r.val_spearman_near);
  }
  // One epoch still gets an x axis of one epoch's width.
  const PlotRange epochs{static_cast<double>(records.front().epoch),
                         static_cast<double>(std::max(records.back().epoch, records.front().epoch + 1))};
  PlotSpec left{"training loss and validation MAE", "epoch", "loss and MAE", epochs, {}, 560, 420};
  PlotSpec right{"validation rank correlation", "epoch", "Spearman", epochs, {-0.2, 1.0}, 560, 420};
  WritePlotPng({DrawPlot(left, {{loss, mae}, {}, {}}), DrawPlot(right, {{rho, rho_near}, {}, {}})}, path);
}

void WriteValScatter(const std::vector<ValPrediction>& predictions, const std::string& title, const std::string& path) {
  constexpr double kMax = 60.0;  // px: both axes clipped here
  PlotContent content;
  const std::vector<std::pair<ProposalKind, cv::Scalar>> kinds = {{ProposalKind::kRotation, {200, 60, 40}},
                                                                  {ProposalKind::kLateral, {40, 160, 40}},
                                                                  {ProposalKind::kDepth, {40, 120, 220}},
                                                                  {ProposalKind::kJoint, {160, 40, 160}}};
  for (const auto& [kind, colour] : kinds) {
    PlotSeries s{"", {}, {}, colour, PlotStyle::kPoints};
    for (const ValPrediction& p : predictions) {
      if (p.kind != kind) continue;
      s.x.push_back(p.true_px);
      s.y.push_back(p.predicted_px);
    }
    s.label = EnumName(kind) + " (" + std::to_string(s.x.size()) + ")";
    content.series.push_back(s);
  }
  content.segments = {{0, 0, kMax, kMax, {120, 120, 120}},  // predicted = true
                      {10, 0, 10, kMax, {220, 40, 40}}};    // the 10 px near range
  const PlotSpec spec{title,
                      "true eq. (1) error, px (clipped at 60; red line: the 10 px near range)",
                      "predicted, px",
                      {0, kMax},
                      {0, kMax},
                      700,
                      600};
  WritePlotPng({DrawPlot(spec, content)}, path);
}

}  // namespace ppc

#include "core/training/val_metrics.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "core/util/check.h"

namespace ppc {
namespace {

std::vector<double> Ranks(const std::vector<double>& v) {
  std::vector<size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&v](size_t a, size_t b) { return v[a] < v[b]; });
  std::vector<double> rank(v.size());
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    const double mean_rank = 0.5 * static_cast<double>(i + j);
    for (size_t k = i; k <= j; ++k) rank[order[k]] = mean_rank;
    i = j + 1;
  }
  return rank;
}

}  // namespace

double SpearmanRho(const std::vector<double>& a, const std::vector<double>& b) {
  PPC_CHECK_EQ(a.size(), b.size());
  PPC_CHECK_GE(a.size(), 2u);
  const std::vector<double> ra = Ranks(a), rb = Ranks(b);
  const double n = static_cast<double>(a.size());
  const double ma = std::accumulate(ra.begin(), ra.end(), 0.0) / n;
  const double mb = std::accumulate(rb.begin(), rb.end(), 0.0) / n;
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < ra.size(); ++i) {
    sab += (ra[i] - ma) * (rb[i] - mb);
    saa += (ra[i] - ma) * (ra[i] - ma);
    sbb += (rb[i] - mb) * (rb[i] - mb);
  }
  if (saa <= 0 || sbb <= 0) return 0.0;
  return sab / std::sqrt(saa * sbb);
}

ValMetrics ComputeValMetrics(const std::vector<double>& predicted,
                             const std::vector<double>& target,
                             const std::vector<double>& truth,
                             double near_px) {
  PPC_CHECK_EQ(predicted.size(), target.size());
  PPC_CHECK_EQ(predicted.size(), truth.size());
  ValMetrics m;
  m.count = static_cast<int>(predicted.size());
  for (size_t i = 0; i < predicted.size(); ++i) m.mae_px += std::abs(predicted[i] - target[i]);
  m.mae_px /= std::max(1, m.count);
  if (m.count >= 2) m.spearman = SpearmanRho(predicted, truth);
  std::vector<double> p_near, t_near;
  for (size_t i = 0; i < predicted.size(); ++i)
    if (truth[i] < near_px) {
      p_near.push_back(predicted[i]);
      t_near.push_back(truth[i]);
    }
  m.count_near = static_cast<int>(p_near.size());
  if (m.count_near >= 2) m.spearman_near = SpearmanRho(p_near, t_near);
  return m;
}

std::map<ProposalKind, KindNearRho> NearSpearmanByKind(const std::vector<ValPrediction>& predictions, double near_px) {
  std::map<ProposalKind, std::pair<std::vector<double>, std::vector<double>>> near;
  for (const ValPrediction& p : predictions)
    if (p.true_px < near_px) {
      near[p.kind].first.push_back(p.predicted_px);
      near[p.kind].second.push_back(p.true_px);
    }
  std::map<ProposalKind, KindNearRho> out;
  for (const auto& [kind, pt] : near) {
    KindNearRho& r = out[kind];
    r.count = static_cast<int>(pt.first.size());
    if (r.count >= 2) r.spearman = SpearmanRho(pt.first, pt.second);
  }
  return out;
}

FrameRanking ComputeFrameRanking(const std::vector<ValPrediction>& predictions, double near_px, double min_gap_px) {
  std::map<int, std::vector<const ValPrediction*>> frames;
  for (const ValPrediction& p : predictions)
    if (p.group >= 0) frames[p.group].push_back(&p);
  FrameRanking r;
  double rho_sum = 0, ordered = 0;
  for (const auto& [group, ps] : frames) {
    std::vector<double> pred, truth;
    for (const ValPrediction* p : ps) {
      pred.push_back(p->predicted_px);
      truth.push_back(p->true_px);
    }
    if (ps.size() >= 2 &&
        *std::min_element(truth.begin(), truth.end()) < *std::max_element(truth.begin(), truth.end())) {
      rho_sum += SpearmanRho(pred, truth);
      ++r.frames;
    }
    for (size_t i = 0; i < ps.size(); ++i)
      for (size_t j = i + 1; j < ps.size(); ++j) {
        const ValPrediction &a = *ps[i], &b = *ps[j];
        if (a.true_px >= near_px || b.true_px >= near_px || std::abs(a.true_px - b.true_px) <= min_gap_px) continue;
        ++r.pairs_near;
        const double agree = (a.predicted_px - b.predicted_px) * (a.true_px - b.true_px);
        ordered += agree > 0 ? 1.0 : agree == 0 ? 0.5 : 0.0;
      }
  }
  if (r.frames > 0) r.spearman = rho_sum / r.frames;
  if (r.pairs_near > 0) r.pair_order_near = ordered / r.pairs_near;
  return r;
}

}  // namespace ppc

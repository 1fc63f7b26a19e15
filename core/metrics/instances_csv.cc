#include "core/metrics/instances_csv.h"

#include <fmt/format.h>
#include <cmath>

#include "core/util/check.h"

namespace ppc {
namespace {

std::string Number(double v) { return std::isfinite(v) ? fmt::format("{:.17g}", v) : std::string(); }

std::string Header(const std::vector<double>& vsd_taus) {
  std::string h =
      "scene_id,im_id,obj_id,gt_id,est_line,visib_fract,bop_valid,add,adi,reproj,reproj_s,rot_deg,trans_mm,"
      "mssd,mspd";
  for (double tau : vsd_taus) h += fmt::format(",vsd_{:g}", tau);
  for (Metric m : kAllMetrics) h += std::string(",pass_") + MetricKey(m);
  return h + ",mssd_passed,mspd_passed,vsd_passed\n";
}

}  // namespace

std::string InstancesCsv(const RecallTable& table, const std::vector<double>& vsd_taus) {
  std::string out = Header(vsd_taus);
  for (const InstanceRecord& r : table.instances) {
    PPC_CHECK(r.vsd.empty() || r.vsd.size() == vsd_taus.size());
    out += fmt::format("{},{},{},{},{},{},{}", r.scene_id, r.im_id, r.obj_id, r.gt_id, r.est_line,
                       r.visib_fract < 0 ? std::string() : Number(r.visib_fract), r.bop_valid ? 1 : 0);
    for (double v : {r.add_mm, r.adi_mm, r.reproj_px, r.reproj_s_px, r.rot_deg, r.trans_mm, r.mssd_mm, r.mspd_px}) {
      out += "," + Number(v);
    }
    for (size_t i = 0; i < vsd_taus.size(); ++i) out += "," + (r.vsd.empty() ? std::string() : Number(r.vsd[i]));
    for (bool p : r.passed) out += p ? ",1" : ",0";
    const bool bop = table.bop_scored;
    out += bop ? fmt::format(",{},{}", r.mssd_passed, r.mspd_passed) : std::string(",,");
    out += table.vsd_scored ? fmt::format(",{}\n", r.vsd_passed) : std::string(",\n");
  }
  return out;
}

}  // namespace ppc

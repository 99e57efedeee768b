#include "batch/atlas_detection.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "sim/simulation.h"

namespace snakesim {

namespace {

struct DetectionStat {
  int runs = 0, isolated = 0, wrong = 0, missed = 0, alarmed = 0, finite_after = 0;
  double sum_after = 0.;
  std::vector<double> delays;
  void add(const AtlasRow& r, int joint, int code) {
    const Metrics& m = r.metrics;
    ++runs;
    const double delay = m.get("detect_delay");
    if (!std::isfinite(delay)) {
      ++missed;
    } else {
      delays.push_back(delay);
      const bool right = m.get("detected_joint") == joint && m.get("detected_mode") == code;
      (right ? isolated : wrong) += 1;
    }
    alarmed += m.get("false_alarms") > 0. ? 1 : 0;
    const double after = m.get("mean_err_pos_after_failure");
    if (std::isfinite(after)) sum_after += after, ++finite_after;
  }
};

std::string Seconds(double v) { return std::isfinite(v) ? fmt::format("{:.3g}", v) : "–"; }

double Median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t k = v.size() / 2;
  return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
}

}  // namespace

std::string AtlasDetectionTable(const std::vector<AtlasRow>& rows, const std::string& controller,
                                const std::string& detector, const std::string& mode,
                                const std::vector<int>& joints) {
  const std::optional<FailureMode> fm = ValueOf(FailureModes(), mode);
  const int code = fm ? FaultCode(*fm) : -1;
  std::vector<DetectionStat> per(joints.size());
  DetectionStat all;
  for (const AtlasRow& r : rows) {
    if (r.c.controller != controller || r.c.detector != detector || r.c.mode != mode ||
        r.c.joints.size() != 1)
      continue;
    const auto it = std::find(joints.begin(), joints.end(), r.c.joints[0]);
    if (it == joints.end()) continue;
    per[static_cast<size_t>(it - joints.begin())].add(r, r.c.joints[0], code);
    all.add(r, r.c.joints[0], code);
  }
  if (all.runs == 0) return "";
  std::string md = fmt::format(
      "#### Detection (detector `{}`, mode `{}`)\n\n"
      "isolated: the first declaration after the failure named the joint and the mode; wrong: another joint "
      "or mode; missed: nothing declared. detect_delay over the runs that declared anything.\n\n"
      "| joint | runs | isolated | wrong | missed | detect_delay median [s] | worst [s] | runs with a false "
      "alarm | mean_err_pos_after_failure [m] |\n|---|---|---|---|---|---|---|---|---|\n",
      detector, mode);
  const auto line = [&](const std::string& label, const DetectionStat& s) {
    const double worst =
        s.delays.empty() ? std::nan("") : *std::max_element(s.delays.begin(), s.delays.end());
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", label, s.runs, s.isolated, s.wrong,
                      s.missed, Seconds(Median(s.delays)), Seconds(worst), s.alarmed,
                      s.finite_after ? fmt::format("{:.3g}", s.sum_after / s.finite_after) : "–");
  };
  for (size_t i = 0; i < joints.size(); ++i)
    if (per[i].runs > 0) line(std::to_string(joints[i]), per[i]);
  line("all", all);
  return md + "\n";
}

std::string AtlasBaselineAlarms(const std::vector<AtlasRow>& rows, const std::string& controller,
                                const std::string& detector) {
  int runs = 0, alarmed = 0;
  for (const AtlasRow& r : rows)
    if (r.c.controller == controller && r.c.detector == detector && r.c.joints.empty())
      ++runs, alarmed += r.metrics.get("false_alarms") > 0. ? 1 : 0;
  return fmt::format("{}/{}", alarmed, runs);
}

}  // namespace snakesim

#include "sim/diagnosis_metrics.h"

#include <algorithm>
#include <limits>

#include "sim/metrics.h"

namespace snakesim {

const std::vector<std::string>& DiagnosisMetricNames() {
  static const std::vector<std::string> names = {"detect_delay",
                                                 "detected_joint",
                                                 "detected_mode",
                                                 "false_alarms",
                                                 "first_false_alarm",
                                                 "time_undetected",
                                                 "max_detector_statistic"};
  return names;
}

void DiagnosisMetricsAccumulator::integrate_to(double t) {
  if (!have_row_) return;
  const double dt = t - t_prev_;
  if (undetected_) time_undetected_ += dt;
}

void DiagnosisMetricsAccumulator::add(double t, const JointMask& failed, const JointMask& known,
                                      const std::vector<int>& known_mode, double err_pos, double statistic) {
  integrate_to(t);
  if (statistic >= 0.) max_statistic_ = std::max(max_statistic_, statistic);
  const size_t joints = failed.size();
  failed_prev_.resize(joints, false);
  known_prev_.resize(joints, false);
  undetected_ = false;
  for (size_t j = 0; j < joints; ++j) {
    const bool k = j < known.size() && known[j];
    if (failed[j] && onset_ < 0.) onset_ = t;
    if (failed[j] && !k) undetected_ = true;
    if (k && !known_prev_[j]) {  // a declaration at t
      if (!failed[j]) {
        ++false_alarms_;
        if (first_false_alarm_ < 0.) first_false_alarm_ = t;
      }
      if (onset_ >= 0. && detect_t_ < 0.) {
        detect_t_ = t;
        detected_joint_ = static_cast<int>(j) + 1;
        detected_mode_ = j < known_mode.size() && known_mode[j] > 0 ? known_mode[j] : 1;
      }
    }
    known_prev_[j] = k;
    failed_prev_[j] = failed[j];
  }
  err_pos_ = err_pos;
  t_prev_ = t;
  have_row_ = true;
}

void DiagnosisMetricsAccumulator::finish(double t_f, Metrics& m) const {
  DiagnosisMetricsAccumulator a = *this;
  a.integrate_to(t_f);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool detected = detect_t_ >= 0.;
  m.set("detect_delay", detected ? detect_t_ - onset_ : nan);
  m.set("detected_joint", detected ? detected_joint_ : nan);
  m.set("detected_mode", detected ? detected_mode_ : nan);
  m.set("false_alarms", false_alarms_);
  m.set("first_false_alarm", first_false_alarm_ >= 0. ? first_false_alarm_ : nan);
  m.set("time_undetected", a.time_undetected_);
  m.set("max_detector_statistic", max_statistic_ >= 0. ? max_statistic_ : nan);
}

}  // namespace snakesim

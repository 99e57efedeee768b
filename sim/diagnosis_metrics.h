#pragma once
// The diagnosis metrics of a run (issue 23), from the rows' true failures (TraceRow::failed) and what the
// controller was told (TraceRow::known); appended to MetricNames() (sim/metrics.h):
//   detect_delay     time from the first failure's onset to the first declaration at or after it [s] (0 with
//                    the oracle; NaN if nothing was declared after it)
//   detected_joint   that declaration's joint (1-based; the failed one if isolation was right), NaN if none
//   detected_mode    the mode it declared, as the trace's failed_i code (1 free, 2 locked), NaN if none
//   false_alarms     declarations of a joint that had not failed at the time (before the failure or of the
//                    wrong joint), a count;  first_false_alarm: the time of the first [s], NaN if none
//   time_undetected  time during which some joint had failed and was not declared [s]
//   (mean_err_pos_after_failure, the tracking cost after the failure, is sim/metrics.h's, with the rest of
//   the tracking metrics)
//   max_detector_statistic  the largest CUSUM statistic g_j of the residual detector over the run (sim/
//                    diagnosis.h, eq. D5) [nats], NaN without it: on a healthy run, the margin to
//                    diagnosis.threshold
// Time integrals use the rectangle rule at the control step, as MetricsAccumulator's.
#include <string>
#include <vector>

#include "sim/joint_mask.h"

namespace snakesim {

struct Metrics;

// The keys, in MetricNames() order.
const std::vector<std::string>& DiagnosisMetricNames();

class DiagnosisMetricsAccumulator {
 public:
  // One row at t: its true failures, what was known (and as which mode: FaultCode, 0 = none; empty: free),
  // its head position error e_p [m] and the detector's largest statistic (NaN without one).
  void add(double t, const JointMask& failed, const JointMask& known, const std::vector<int>& known_mode,
           double err_pos, double statistic);
  // Sets the keys of DiagnosisMetricNames() in m, integrating the last row to t_f.
  void finish(double t_f, Metrics& m) const;

 private:
  void integrate_to(double t);

  bool have_row_ = false;
  double t_prev_ = 0.;
  JointMask failed_prev_, known_prev_;
  bool undetected_ = false;  // the pending row had a failed joint not declared
  double err_pos_ = 0.;      // the pending row's e_p
  double onset_ = -1.;       // the first failure's onset (−1: none yet)
  double detect_t_ = -1.;
  int detected_joint_ = -1, detected_mode_ = 0;
  int false_alarms_ = 0;
  double first_false_alarm_ = -1.;
  double time_undetected_ = 0.;
  double max_statistic_ = -1.;  // (−1: no detector)
};

}  // namespace snakesim

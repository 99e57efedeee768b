#pragma once
// Run metrics, accumulated row by row over a run (one row per control step, sim/simulation.h).
//   Errors against the head reference: e_x = x_h − x_h^r, e_y = y_h − y_h^r, e_θ = wrap(θ_1 − θ_h^r) ∈ (−π,
//   π], e_p = ‖p_h − p_h^r‖.  max_err_* = max_t |e_*|, mean_err_* = (1/t_f) ∫ |e_*| dt, t_max_err_theta: the
//   time of max_err_theta; max_err_theta_after_10s: max over t ≥ 10 s. e_p = (1/L) ∫_0^{t_f} ‖p_h − p_h^r‖
//   dt,  e_o = (1/L) ∫_0^{t_f} |e_θ| dt,  L = |x_h(t_f) − x_h(0)|
//                                                                               (paper eqs. 19-20)
//   (the paper's L = |x_h(t_f)| with the head starting at the origin). Time integrals use the rectangle rule
//   at the control step: row k's value holds over [t_k, t_{k+1}).
//   mean_err_pos_after_failure = (1/(t_f − t_1)) ∫_{t_1}^{t_f} e_p dt with t_1 the first control step with a
//   failed joint (NaN without one): the failed run's side of the recovery criterion (batch/recovery.h).
//   final_err_pos: e_p at the last logged control step.
//   head_travel: path length of the head; forward_progress: head displacement along the initial heading.
//   max_tau_norm = max_t ‖τ(t)‖ (applied torque), max_abs_phi = max_{t,i} |φ_i(t)|.
//   failed_joints: the 1-based joints that were failed at any control step.
//   Estimation error of the estimate the controller used (0 with the truth estimator), over the rows:
//   contact_time: time with any contact force on a link (obstacles or other links, sim/world.h) [s];
//   max_contact_force = max_{t,i} contact_force_i [N].
//   Then the diagnosis metrics of sim/diagnosis_metrics.h (detect_delay, ..., max_detector_statistic).
//   rms_est_err_pos = √(mean_t ‖p̂_h − p_h‖²) [m], rms_est_err_phi = √(mean_{t,i} wrap(φ̂_i − φ_i)²) [rad].
#include <string>
#include <utility>
#include <vector>

#include "sim/diagnosis_metrics.h"
#include "sim/simulation.h"

namespace snakesim {

struct Metrics {
  std::vector<std::pair<std::string, double>> values;  // in output order
  bool diverged = false;
  std::string divergence;          // message when diverged
  std::vector<int> failed_joints;  // 1-based, ever failed during the run

  double get(const std::string& key) const;  // NaN if absent
  void set(const std::string& key, double v);
};

// Every key MetricsAccumulator::finish sets, in its order (the columns of a sweep).
const std::vector<std::string>& MetricNames();

class MetricsAccumulator {
 public:
  // Also the means of e_p from each time of `starts` (the first control step at t >= start) to the end, for
  // window_means: the healthy run's side of the recovery criterion. Before the first add().
  void set_windows(std::vector<double> starts);
  // (1/(t_f − t_k)) ∫_{t_k}^{t_f} e_p dt for each window k, in the order given (NaN for one not reached).
  std::vector<double> window_means(double t_f) const;
  void add(const TraceRow& row);
  Metrics finish(const Simulation& sim) const;
  // The same from the end of a run: its time, final true state, control steps and divergence.
  Metrics finish(double t_f, const State& x_f, long steps, bool diverged,
                 const std::string& divergence) const;

 private:
  // Integrates the pending row's errors over [t_prev, t).
  void integrate_to(double t);

  long rows_ = 0;
  bool have_start_ = false;
  double x0_ = 0., y0_ = 0., heading0_ = 0.;
  double last_x_ = 0., last_y_ = 0.;
  double travel_ = 0.;
  double max_tau_norm_ = 0., max_abs_phi_ = 0.;
  // Errors of the last row, waiting for the next row's time to be integrated.
  double t_prev_ = 0., ex_ = 0., ey_ = 0., eth_ = 0., ep_ = 0.;
  double max_ex_ = 0., max_ey_ = 0., max_eth_ = 0., t_max_eth_ = 0., max_eth_10_ = 0., max_ep_ = 0.;
  double int_ex_ = 0., int_ey_ = 0., int_eth_ = 0., int_ep_ = 0.;
  // ∫ e_p dt up to the first failed control step t_fail_ (fail_seen_), and up to each window's start.
  bool fail_seen_ = false;
  double t_fail_ = 0., int_ep_fail_ = 0.;
  std::vector<double> window_start_, window_t_, window_int_;  // window_t_ < 0: not reached yet
  std::vector<bool> ever_failed_;
  bool in_contact_ = false;  // the pending row had a contact
  double contact_time_ = 0., max_contact_force_ = 0.;
  double sum_est_pos2_ = 0., sum_est_phi2_ = 0.;
  long est_rows_ = 0, est_phi_count_ = 0;
  DiagnosisMetricsAccumulator diagnosis_;  // detect_delay, false_alarms, ... (sim/diagnosis_metrics.h)
};

}  // namespace snakesim

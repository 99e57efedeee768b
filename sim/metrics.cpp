#include "sim/metrics.h"

#include <cmath>
#include <limits>
#include <utility>

#include "sim/angles.h"
#include "sim/diagnosis_metrics.h"

namespace snakesim {

double Metrics::get(const std::string& key) const {
  for (const auto& kv : values)
    if (kv.first == key) return kv.second;
  return std::numeric_limits<double>::quiet_NaN();
}

void Metrics::set(const std::string& key, double v) {
  for (auto& kv : values)
    if (kv.first == key) {
      kv.second = v;
      return;
    }
  values.emplace_back(key, v);
}

void MetricsAccumulator::integrate_to(double t) {
  if (rows_ == 0) return;
  const double dt = t - t_prev_;
  int_ex_ += ex_ * dt;
  int_ey_ += ey_ * dt;
  int_eth_ += eth_ * dt;
  int_ep_ += ep_ * dt;
  if (in_contact_) contact_time_ += dt;
}

void MetricsAccumulator::set_windows(std::vector<double> starts) {
  window_start_ = std::move(starts);
  window_t_.assign(window_start_.size(), -1.);
  window_int_.assign(window_start_.size(), 0.);
}

std::vector<double> MetricsAccumulator::window_means(double tf) const {
  MetricsAccumulator a = *this;
  a.integrate_to(tf);
  std::vector<double> out;
  for (size_t k = 0; k < window_start_.size(); ++k)
    out.push_back(window_t_[k] >= 0. && tf > window_t_[k] ? (a.int_ep_ - window_int_[k]) / (tf - window_t_[k])
                                                          : std::numeric_limits<double>::quiet_NaN());
  return out;
}

void MetricsAccumulator::add(const TraceRow& row) {
  const double x = row.x.q(0), y = row.x.q(1);
  if (!have_start_) {
    x0_ = last_x_ = x;
    y0_ = last_y_ = y;
    heading0_ = row.x.q(2);
    have_start_ = true;
  }
  travel_ += std::hypot(x - last_x_, y - last_y_);
  last_x_ = x;
  last_y_ = y;
  max_tau_norm_ = std::max(max_tau_norm_, row.tau_norm);
  const int n = row.x.links();
  if (n > 1) max_abs_phi_ = std::max(max_abs_phi_, row.x.q.tail(n - 1).cwiseAbs().maxCoeff());

  integrate_to(row.t);
  t_prev_ = row.t;
  // The integral so far covers [0, row.t): where the windows and the time after the failure start.
  for (size_t k = 0; k < window_start_.size(); ++k)
    if (window_t_[k] < 0. && row.t >= window_start_[k]) window_t_[k] = row.t, window_int_[k] = int_ep_;
  if (!fail_seen_)
    for (bool f : row.failed)
      if (f) {
        fail_seen_ = true, t_fail_ = row.t, int_ep_fail_ = int_ep_;
        break;
      }
  ex_ = std::abs(x - row.ref.w(0));
  ey_ = std::abs(y - row.ref.w(1));
  eth_ = std::abs(WrapAngle(row.x.q(2) - row.ref.w(2)));
  ep_ = std::hypot(x - row.ref.w(0), y - row.ref.w(1));
  const double fc = row.contact_force.size() > 0 ? row.contact_force.maxCoeff() : 0.;
  in_contact_ = fc > 0.;
  max_contact_force_ = std::max(max_contact_force_, fc);
  max_ex_ = std::max(max_ex_, ex_);
  max_ey_ = std::max(max_ey_, ey_);
  max_ep_ = std::max(max_ep_, ep_);
  if (eth_ > max_eth_ || rows_ == 0) {
    max_eth_ = eth_;
    t_max_eth_ = row.t;
  }
  if (row.t >= 10.) max_eth_10_ = std::max(max_eth_10_, eth_);
  diagnosis_.add(row.t, row.failed, row.known, row.known_mode, ep_, row.detector_statistic);

  if (row.estimate.q.size() == row.x.q.size()) {
    sum_est_pos2_ += (row.estimate.q.head(2) - row.x.q.head(2)).squaredNorm();
    for (int i = 3; i < row.x.q.size(); ++i) {
      const double e = WrapAngle(row.estimate.q(i) - row.x.q(i));
      sum_est_phi2_ += e * e;
      ++est_phi_count_;
    }
    ++est_rows_;
  }
  if (ever_failed_.size() < row.failed.size()) ever_failed_.resize(row.failed.size(), false);
  for (size_t i = 0; i < row.failed.size(); ++i)
    if (row.failed[i]) ever_failed_[i] = true;
  ++rows_;
}

const std::vector<std::string>& MetricNames() {
  static const std::vector<std::string> names = {"duration",
                                                 "control_steps",
                                                 "max_err_x",
                                                 "max_err_y",
                                                 "max_err_pos",
                                                 "max_err_theta",
                                                 "t_max_err_theta",
                                                 "max_err_theta_after_10s",
                                                 "mean_err_x",
                                                 "mean_err_y",
                                                 "mean_err_pos",
                                                 "mean_err_theta",
                                                 "mean_err_pos_after_failure",
                                                 "e_p",
                                                 "e_o",
                                                 "L",
                                                 "final_err_pos",
                                                 "max_tau_norm",
                                                 "max_abs_phi",
                                                 "head_travel",
                                                 "forward_progress",
                                                 "final_x_h",
                                                 "final_y_h",
                                                 "final_theta_1",
                                                 "rms_est_err_pos",
                                                 "rms_est_err_phi",
                                                 "contact_time",
                                                 "max_contact_force",
                                                 "diverged_at"};
  static const std::vector<std::string> all = [] {
    std::vector<std::string> v = names;
    for (const std::string& k : DiagnosisMetricNames()) v.push_back(k);
    return v;
  }();
  return all;
}

Metrics MetricsAccumulator::finish(const Simulation& sim) const {
  return finish(sim.time(), sim.true_state(), sim.steps(), sim.diverged(), sim.divergence_message());
}

Metrics MetricsAccumulator::finish(double tf, const State& xf, long steps, bool diverged,
                                   const std::string& divergence) const {
  Metrics m;
  // The last row's errors hold until t_f (rectangle rule).
  MetricsAccumulator a = *this;
  a.integrate_to(tf);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double T = rows_ > 0 ? tf : nan;
  const double L = std::abs(xf.q(0) - x0_);

  m.set("duration", tf);
  m.set("control_steps", static_cast<double>(steps));
  m.set("max_err_x", rows_ > 0 ? max_ex_ : nan);
  m.set("max_err_y", rows_ > 0 ? max_ey_ : nan);
  m.set("max_err_pos", rows_ > 0 ? max_ep_ : nan);
  m.set("max_err_theta", rows_ > 0 ? max_eth_ : nan);
  m.set("t_max_err_theta", rows_ > 0 ? t_max_eth_ : nan);
  m.set("max_err_theta_after_10s", tf > 10. ? max_eth_10_ : nan);
  m.set("mean_err_x", a.int_ex_ / T);
  m.set("mean_err_y", a.int_ey_ / T);
  m.set("mean_err_pos", a.int_ep_ / T);
  m.set("mean_err_theta", a.int_eth_ / T);
  m.set("mean_err_pos_after_failure",
        fail_seen_ && tf > t_fail_ ? (a.int_ep_ - int_ep_fail_) / (tf - t_fail_) : nan);
  m.set("e_p", a.int_ep_ / L);
  m.set("e_o", a.int_eth_ / L);
  m.set("L", L);
  m.set("final_err_pos", rows_ > 0 ? ep_ : nan);
  m.set("max_tau_norm", max_tau_norm_);
  m.set("max_abs_phi", max_abs_phi_);
  const double dx = xf.q(0) - x0_, dy = xf.q(1) - y0_;
  m.set("head_travel", travel_ + std::hypot(xf.q(0) - last_x_, xf.q(1) - last_y_));
  m.set("forward_progress", dx * std::cos(heading0_) + dy * std::sin(heading0_));
  m.set("final_x_h", xf.q(0));
  m.set("final_y_h", xf.q(1));
  m.set("final_theta_1", xf.q(2));
  m.set("rms_est_err_pos", est_rows_ > 0 ? std::sqrt(sum_est_pos2_ / est_rows_) : nan);
  m.set("rms_est_err_phi", est_phi_count_ > 0 ? std::sqrt(sum_est_phi2_ / est_phi_count_) : nan);
  m.set("contact_time", a.contact_time_);
  m.set("max_contact_force", max_contact_force_);
  for (size_t i = 0; i < ever_failed_.size(); ++i)
    if (ever_failed_[i]) m.failed_joints.push_back(static_cast<int>(i) + 1);
  m.diverged = diverged;
  m.divergence = divergence;
  m.set("diverged_at", diverged ? tf : nan);
  a.diagnosis_.finish(tf, m);
  return m;
}

}  // namespace snakesim

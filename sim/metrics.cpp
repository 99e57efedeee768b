#include "sim/metrics.h"

#include <cmath>
#include <limits>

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
  ++rows_;
}

Metrics MetricsAccumulator::finish(const Simulation& sim) const {
  Metrics m;
  const State& xf = sim.true_state();
  m.set("duration", sim.time());
  m.set("control_steps", static_cast<double>(sim.steps()));
  const double dx = xf.q(0) - x0_, dy = xf.q(1) - y0_;
  m.set("head_travel", travel_ + std::hypot(xf.q(0) - last_x_, xf.q(1) - last_y_));
  m.set("forward_progress", dx * std::cos(heading0_) + dy * std::sin(heading0_));
  m.set("final_x_h", xf.q(0));
  m.set("final_y_h", xf.q(1));
  m.set("final_theta_1", xf.q(2));
  m.set("max_tau_norm", max_tau_norm_);
  m.set("max_abs_phi", max_abs_phi_);
  m.diverged = sim.diverged();
  m.divergence = sim.divergence_message();
  m.set("diverged_at", m.diverged ? sim.time() : std::numeric_limits<double>::quiet_NaN());
  return m;
}

}  // namespace snakesim

#include "sim/diagnosis.h"

#include <algorithm>
#include <cmath>

#include "sim/ekf.h"

namespace snakesim {

std::vector<std::string> HypothesisColumns(int n) {
  std::vector<std::string> c = {"p_healthy"};
  for (int j = 1; j < n; ++j) c.push_back("p_free_" + std::to_string(j));
  for (int j = 1; j < n; ++j) c.push_back("p_locked_" + std::to_string(j));
  return c;
}

ResidualDetector::ResidualDetector(int n, const DiagnosisOptions& options) : n_(n), options_(options) {
  reset();
}

void ResidualDetector::reset() {
  const int count = hypotheses();
  g_.setZero(count);
  lock_angle_.setZero(count);
  delta_.assign(count, Eigen::VectorXd::Zero(2 * (n_ + 2)));
  above_since_.assign(count, -1.);
  locked_declared_.assign(n_ - 1, false);
  p_.setZero(count + 1);
  p_(0) = 1.;
  kappa_ = nis_mean_ = 1.;
  settle_until_ = -1.;
  have_time_ = false;
  t_prev_ = 0.;
  state_ = DiagnosisState::kNominal;
}

// Hypothesis h's input over the last period (D1 for a free joint, D8 for a lock) added to dm_ = F δ_h, then
// its LLR (D4) and δ_h⁺ (D3). z_ (whitened innovation), kz_ (= K ν) and κ are this step's.
double ResidualDetector::step_hypothesis(int h, const SnakeEkf& ekf, const Eigen::VectorXd& tau) {
  const int joints = n_ - 1, k = n_ + 2, j = h % joints;
  const bool locked = h >= joints;
  const std::vector<int>& rows = ekf.measured_rows();
  const int m = static_cast<int>(rows.size());
  const auto L = ekf.core().innovation_factor().topLeftCorner(m, m).triangularView<Eigen::Lower>();
  const Eigen::MatrixXd& Mt = ekf.core().gain_factor();  // K = Mᵀ L⁻¹ (D3)
  const Eigen::Ref<const Eigen::MatrixXd> M = ekf.input_matrix();
  const double dt = ekf.last_period();
  ekf.transition_times(delta_[h], dm_);  // F δ (D2)
  double u = -tau(j);                    // D1: the torque that does not reach the plant
  const int angle = 3 + j, rate = k + 3 + j;
  if (locked) {  // D8: the input that holds the hypothesis' prior rate at 0
    const double prior_rate = ekf.eta()(rate) - kz_(rate);
    u = -(prior_rate + dm_(rate)) / (dt * M(3 + j, j));
  }
  dm_.head(k) += (0.5 * dt * dt * u) * M.col(j);
  dm_.tail(k) += (dt * u) * M.col(j);
  if (locked) dm_(angle) = lock_angle_(h) - (ekf.eta()(angle) - kz_(angle));  // D9: held at φ*_j
  mu_.resize(m);
  for (int i = 0; i < m; ++i) mu_(i) = dm_(rows[i]);  // μ = C δ⁻
  w_ = mu_;
  L.solveInPlace(w_);                                                 // w = L⁻¹ μ
  const double ell = (w_.dot(z_) - 0.5 * w_.squaredNorm()) / kappa_;  // D4
  delta_[h] = dm_;
  delta_[h].noalias() -= Mt.leftCols(m) * w_;  // δ⁺ = δ⁻ − K μ = δ⁻ − Mᵀ w (D3)
  if (locked) {                                // D10: the constrained coordinates take no correction
    delta_[h](angle) = lock_angle_(h) - ekf.eta()(angle);
    delta_[h](rate) = -ekf.eta()(rate);
  }
  return ell;
}

Declaration ResidualDetector::update(double t, const SnakeEkf& ekf, const Eigen::VectorXd& tau,
                                     const JointMask& declared) {
  const int joints = n_ - 1;
  const auto is_declared = [&](int j) { return j < static_cast<int>(declared.size()) && declared[j]; };
  const bool any_declared = std::any_of(declared.begin(), declared.end(), [](bool b) { return b; });
  if (!ekf.predicted() || tau.size() != joints) {
    update_probabilities(declared);
    state_ = any_declared ? DiagnosisState::kDeclared : DiagnosisState::kNominal;
    return Declaration{};
  }
  const bool first = !have_time_;
  const double dt = have_time_ ? t - t_prev_ : ekf.last_period();
  have_time_ = true;
  t_prev_ = t;
  const int m = static_cast<int>(ekf.measured_rows().size());
  const auto L = ekf.core().innovation_factor().topLeftCorner(m, m).triangularView<Eigen::Lower>();
  z_ = ekf.innovation();
  L.solveInPlace(z_);
  kz_.noalias() = ekf.core().gain_factor().leftCols(m) * z_;  // K ν = Mᵀ L⁻¹ ν: the correction just made
  // κ (D4): the EWMA of NIS/m over nis_window.
  const double a = std::min(1., dt / std::max(options_.nis_window, dt));
  nis_mean_ += a * (z_.squaredNorm() / m - nis_mean_);
  kappa_ = std::max(1., nis_mean_);
  const bool settling = t < settle_until_ - 1e-9;  // after a declaration: every statistic held at 0
  for (int h = 0; h < hypotheses(); ++h) {
    const int j = h % joints;
    if (is_declared(j) || settling) {
      g_(h) = 0.;
      delta_[h].setZero();
      above_since_[h] = -1.;
      continue;
    }
    if (first && h >= joints) lock_angle_(h) = ekf.eta()(3 + j) - kz_(3 + j);  // the prior's, at the start
    g_(h) += step_hypothesis(h, ekf, tau);
    if (g_(h) <= 0.) {  // D5: the most likely onset is now
      g_(h) = 0.;
      delta_[h].setZero();
    }
    if (g_(h) >= threshold(h)) {
      if (above_since_[h] < 0.) above_since_[h] = t;
    } else {
      above_since_[h] = -1.;
    }
  }
  const Declaration d = decide(t, declared, any_declared);
  // D9: a locked hypothesis restarted (g = 0) holds the joint where the nominal mean (after the handover,
  // D7) has it now.
  for (int h = joints; h < hypotheses(); ++h)
    if (g_(h) == 0.) lock_angle_(h) = ekf.eta()(3 + h - joints) + (d ? handover_(3 + h - joints) : 0.);
  return d;
}

// Confirmation by the dwell, isolation and classification by the likelihood (after the statistics' update
// at t): the joint and mode declared now, or joint −1.
Declaration ResidualDetector::decide(double t, const JointMask& declared, bool any_declared) {
  const int joints = n_ - 1;
  // Once any statistic has stayed over its threshold for the dwell, the most probable hypothesis over its
  // threshold (largest g_h − thr_h, D6) is declared (a neighbour's signature, or the same joint's other
  // mode, is correlated with the fault's and may cross first).
  int largest = -1;
  bool suspect = false, confirmed = false;
  for (int h = 0; h < hypotheses(); ++h) {
    if (above_since_[h] < 0.) continue;
    suspect = true;
    if (t - above_since_[h] >= dwell(h) - 1e-9) confirmed = true;
    if (largest < 0 || g_(h) - threshold(h) > g_(largest) - threshold(largest))
      largest = h;  // D6's largest p
  }
  update_probabilities(declared);
  if (confirmed) {
    // The nominal model changes (joint j free or locked from now on): it takes the hypothesis' mean, and
    // every statistic restarts against it (D7).
    handover_ = delta_[largest];
    settle_until_ = t + options_.settle;
    locked_declared_[largest % joints] = largest >= joints;
    p_(1 + largest) = 1.;
    p_(1 + (largest + joints) % hypotheses()) = 0.;
    g_.setZero();
    for (Eigen::VectorXd& d : delta_) d.setZero();
    std::fill(above_since_.begin(), above_since_.end(), -1.);
    state_ = DiagnosisState::kDeclared;
    return Declaration{largest % joints, largest >= joints ? FailureMode::kLocked : FailureMode::kFree};
  }
  state_ = suspect        ? DiagnosisState::kSuspect
           : any_declared ? DiagnosisState::kDeclared
                          : DiagnosisState::kNominal;
  return Declaration{};
}

void ResidualDetector::update_probabilities(const JointMask& declared) {
  // D6, in a form that cannot overflow: divide through by e^{max(0, g_max − h)}.
  const int joints = n_ - 1;
  const auto is_declared = [&](int h) {
    const int j = h % joints;
    return j < static_cast<int>(declared.size()) && declared[j];
  };
  double top = 0.;
  for (int h = 0; h < hypotheses(); ++h)
    if (!is_declared(h)) top = std::max(top, g_(h) - threshold(h));
  double sum = std::exp(-top);
  for (int h = 0; h < hypotheses(); ++h)
    if (!is_declared(h)) sum += std::exp(g_(h) - threshold(h) - top);
  p_(0) = std::exp(-top) / sum;
  for (int h = 0; h < hypotheses(); ++h) {
    // A declared joint: its declared mode reads 1 (a status word's or the free one's: free).
    const bool as_locked = locked_declared_[h % joints];
    p_(1 + h) = !is_declared(h)              ? std::exp(g_(h) - threshold(h) - top) / sum
                : (h >= joints) == as_locked ? 1.
                                             : 0.;
  }
  for (int j = 0; j < joints; ++j)
    if (j >= static_cast<int>(declared.size()) || !declared[j]) locked_declared_[j] = false;  // taken back
}

}  // namespace snakesim

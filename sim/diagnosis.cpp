#include "sim/diagnosis.h"

#include <algorithm>
#include <cmath>

#include "sim/ekf.h"

namespace snakesim {

std::vector<std::string> HypothesisColumns(int n) {
  std::vector<std::string> c = {"p_healthy"};
  for (int j = 1; j < n; ++j) c.push_back("p_free_" + std::to_string(j));
  return c;
}

ResidualDetector::ResidualDetector(int n, const DiagnosisOptions& options) : n_(n), options_(options) {
  reset();
}

void ResidualDetector::reset() {
  const int joints = n_ - 1;
  g_.setZero(joints);
  delta_.assign(joints, Eigen::VectorXd::Zero(2 * (n_ + 2)));
  above_since_.assign(joints, -1.);
  p_.setZero(joints + 1);
  p_(0) = 1.;
  kappa_ = nis_mean_ = 1.;
  have_time_ = false;
  t_prev_ = 0.;
  state_ = DiagnosisState::kNominal;
}

int ResidualDetector::update(double t, const SnakeEkf& ekf, const Eigen::VectorXd& tau,
                             const JointMask& declared) {
  const int joints = n_ - 1, k = n_ + 2;
  const auto is_declared = [&](int j) { return j < static_cast<int>(declared.size()) && declared[j]; };
  const bool any_declared = std::any_of(declared.begin(), declared.end(), [](bool b) { return b; });
  if (!ekf.predicted() || tau.size() != joints) {
    update_probabilities(declared);
    state_ = any_declared ? DiagnosisState::kDeclared : DiagnosisState::kNominal;
    return -1;
  }
  const double dt = have_time_ ? t - t_prev_ : ekf.last_period();
  have_time_ = true;
  t_prev_ = t;
  const std::vector<int>& rows = ekf.measured_rows();
  const int m = static_cast<int>(rows.size());
  const auto L = ekf.core().innovation_factor().topLeftCorner(m, m).triangularView<Eigen::Lower>();
  const Eigen::MatrixXd& Mt = ekf.core().gain_factor();  // K = Mᵀ L⁻¹ (D3)
  z_ = ekf.innovation();
  L.solveInPlace(z_);
  // κ (D4): the EWMA of NIS/m over nis_window.
  const double a = std::min(1., dt / std::max(options_.nis_window, dt));
  nis_mean_ += a * (z_.squaredNorm() / m - nis_mean_);
  kappa_ = std::max(1., nis_mean_);
  const Eigen::Ref<const Eigen::MatrixXd> M = ekf.input_matrix();
  const double h = ekf.last_period();
  mu_.resize(m);
  for (int j = 0; j < joints; ++j) {
    if (is_declared(j)) {
      g_(j) = 0.;
      delta_[j].setZero();
      above_since_[j] = -1.;
      continue;
    }
    ekf.transition_times(delta_[j], dm_);  // δ⁻ = F δ + Γ_j (D1, D2)
    const double u = -tau(j);
    dm_.head(k) += (0.5 * h * h * u) * M.col(j);
    dm_.tail(k) += (h * u) * M.col(j);
    for (int i = 0; i < m; ++i) mu_(i) = dm_(rows[i]);  // μ = C δ⁻
    w_ = mu_;
    L.solveInPlace(w_);                                                 // w = L⁻¹ μ
    const double ell = (w_.dot(z_) - 0.5 * w_.squaredNorm()) / kappa_;  // D4
    delta_[j] = dm_;
    delta_[j].noalias() -= Mt.leftCols(m) * w_;  // δ⁺ = δ⁻ − K μ = δ⁻ − Mᵀ w (D3)
    g_(j) += ell;
    if (g_(j) <= 0.) {  // D5: the most likely onset is now
      g_(j) = 0.;
      delta_[j].setZero();
    }
    if (g_(j) >= options_.threshold) {
      if (above_since_[j] < 0.) above_since_[j] = t;
    } else {
      above_since_[j] = -1.;
    }
  }
  return decide(t, declared, any_declared);
}

// Confirmation by the dwell, isolation by the likelihood (after the statistics' update at t): the joint
// declared now, or −1.
int ResidualDetector::decide(double t, const JointMask& declared, bool any_declared) {
  const int joints = n_ - 1;
  // Once any statistic has stayed over the threshold
  // for the dwell, the largest one is declared (a neighbour's signature is correlated with the failed
  // joint's and may cross first).
  int declare = -1, largest = -1;
  bool suspect = false, confirmed = false;
  for (int j = 0; j < joints; ++j) {
    if (above_since_[j] < 0.) continue;
    suspect = true;
    if (t - above_since_[j] >= options_.dwell - 1e-9) confirmed = true;
    if (largest < 0 || g_(j) > g_(largest)) largest = j;
  }
  if (confirmed) declare = largest;
  update_probabilities(declared);
  if (declare >= 0) {
    // The nominal model changes (τ_j = 0 from now on): it takes the hypothesis' mean, and every statistic
    // restarts against it (D7).
    handover_ = delta_[declare];
    p_(1 + declare) = 1.;
    g_.setZero();
    for (Eigen::VectorXd& d : delta_) d.setZero();
    std::fill(above_since_.begin(), above_since_.end(), -1.);
    state_ = DiagnosisState::kDeclared;
    return declare;
  }
  state_ = suspect        ? DiagnosisState::kSuspect
           : any_declared ? DiagnosisState::kDeclared
                          : DiagnosisState::kNominal;
  return -1;
}

void ResidualDetector::update_probabilities(const JointMask& declared) {
  // D6, in a form that cannot overflow: divide through by e^{max(0, g_max − h)}.
  const int joints = n_ - 1;
  const auto is_declared = [&](int j) { return j < static_cast<int>(declared.size()) && declared[j]; };
  double top = 0.;
  for (int j = 0; j < joints; ++j)
    if (!is_declared(j)) top = std::max(top, g_(j) - options_.threshold);
  double sum = std::exp(-top);
  for (int j = 0; j < joints; ++j)
    if (!is_declared(j)) sum += std::exp(g_(j) - options_.threshold - top);
  p_(0) = std::exp(-top) / sum;
  for (int j = 0; j < joints; ++j)
    p_(1 + j) = is_declared(j) ? 1. : std::exp(g_(j) - options_.threshold - top) / sum;
}

}  // namespace snakesim

#include "sim/cost_descent_controller.h"

#include <algorithm>
#include <cmath>

#include "sim/angles.h"

namespace snakesim {

CostDescentController::CostDescentController(const RobotParams& robot, const FrictionParams& friction,
                                             const ControllerGains& gains)
    : model_(robot, friction) {
  const int n = robot.n, k = n + 2;
  dphi_.resize(n - 1);
  r_.resize(k);
  tau_full_.resize(k);
  H_.resize(k, k);
  unactuated_.reserve(k);
  set_gains(gains);
}

void CostDescentController::set_gains(const ControllerGains& g) {
  gains_ = g;
  K_phi_ = g.K_phi_for(model_.n());
}

void CostDescentController::errors(double t, const State& x, const RefSample& ref, Eigen::Vector3d& s,
                                   Eigen::VectorXd& dphi) const {
  Eigen::Vector3d e_w = ref.w - x.q.head<3>();
  e_w(2) = WrapAngle(e_w(2));
  s = (ref.wd - x.qd.head<3>()) + gains_.K_w1.cwiseProduct(e_w);
  // δ = φ̇ʳ − φ̇ with φ̇ʳ of paper eq. 14.
  const int n = model_.n();
  SerpenoidRatesInto(gains_.serpenoid, n, t, SerpenoidRate::kPaperEq14, dphi);
  dphi -= x.qd.tail(n - 1);
}

double CostDescentController::cost(double t, const State& x, const RefSample& ref) const {
  Eigen::Vector3d s;
  Eigen::VectorXd dphi(model_.n() - 1);
  errors(t, x, ref, s, dphi);
  return s.dot(gains_.K_w2.cwiseProduct(s)) + dphi.dot(K_phi_.cwiseProduct(dphi));
}

Eigen::VectorXd CostDescentController::cost_gradient(double t, const State& x, const RefSample& ref) const {
  const int n = model_.n(), k = n + 2;
  Eigen::Vector3d s;
  Eigen::VectorXd dphi(n - 1);
  errors(t, x, ref, s, dphi);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(2 * k);
  const Eigen::Vector3d K2s = gains_.K_w2.cwiseProduct(s);
  g.head<3>() = -2. * gains_.K_w1.cwiseProduct(K2s);  // ∂V/∂w
  g.segment<3>(k) = -2. * K2s;                        // ∂V/∂ẇ
  g.tail(n - 1) = -2. * K_phi_.cwiseProduct(dphi);    // ∂V/∂φ̇
  return g;
}

const ControlOutput& CostDescentController::compute(double t, const State& x, const RefSample& ref,
                                                    const KnownFaults& known) {
  const int n = model_.n(), k = n + 2, nj = n - 1;
  Eigen::Vector3d s;
  errors(t, x, ref, s, dphi_);
  ControlOutput& out = out_;
  out.V = s.dot(gains_.K_w2.cwiseProduct(s)) + dphi_.dot(K_phi_.cwiseProduct(dphi_));
  out.tau.setZero(nj);

  // R: the coordinates not locked (all of them when nothing is: the paper's computation); U ⊂ R, in R's
  // numbering, the unactuated ones (x_h, y_h, θ_1 and the joints that are free or cannot act).
  const bool locked = known.any_locked();
  kept_.clear();
  for (int i = 0; i < k; ++i)
    if (i < 3 || !known.is_locked(i - 3)) kept_.push_back(i);
  const int r = static_cast<int>(kept_.size());
  unactuated_ = {0, 1, 2};
  for (int a = 3; a < r; ++a)
    if (!known.actuated(kept_[a] - 3)) unactuated_.push_back(a);
  if (static_cast<int>(unactuated_.size()) == r) return out;  // no joint left to drive

  // r = H⁻¹h + g, g = −(∂V/∂q̇)ᵀ; then τ = [H (I − P_U) r]_A (header); restricted to R with locked joints,
  // at the constrained state φ_L = φ_L*, φ̇_L = 0 (eq. L7).
  const Eigen::VectorXd* q = &x.q;
  const Eigen::VectorXd* qd = &x.qd;
  if (locked) {
    q_c_ = x.q;
    qd_c_ = x.qd;
    for (int j = 0; j < nj; ++j)
      if (known.is_locked(j)) q_c_(3 + j) = known.lock_angle(j), qd_c_(3 + j) = 0.;
    q = &q_c_, qd = &qd_c_;
  }
  model_.H_and_h(*q, *qd, H_, r_);
  Eigen::MatrixXd* H = &H_;
  Eigen::VectorXd* rr = &r_;
  if (locked) {
    H_RR_.resize(r, r);
    r_R_.resize(r);
    for (int a = 0; a < r; ++a) {
      r_R_(a) = r_(kept_[a]);
      for (int b = 0; b < r; ++b) H_RR_(a, b) = H_(kept_[a], kept_[b]);
    }
    H = &H_RR_, rr = &r_R_;
  }
  chol_.compute(*H);
  chol_.solveInPlace(*rr);
  for (int a = 0; a < r; ++a) {
    const int i = kept_[a];
    (*rr)(a) += i < 3 ? 2. * (gains_.K_w2(i) * s(i)) : 2. * (K_phi_(i - 3) * dphi_(i - 3));
  }
  project_out(*H, *rr, tau_full_);

  // The actuated joints' rows (3 + j, less the locked joints before j), divided by a known torque scale,
  // clamped to the limit.
  const double lim = gains_.torque_limit;
  for (int j = 0; j < nj; ++j) {
    if (!known.actuated(j)) continue;
    const int row =
        locked ? static_cast<int>(std::lower_bound(kept_.begin(), kept_.end(), 3 + j) - kept_.begin())
               : 3 + j;
    const double scale = known.scale(j);
    out.tau(j) = std::clamp(scale == 1. ? tau_full_(row) : tau_full_(row) / scale, -lim, lim);
  }
  return out;
}

void CostDescentController::project_out(const Eigen::MatrixXd& H, Eigen::VectorXd& r, Eigen::VectorXd& tau) {
  // Q: orthonormal columns spanning H_U = H[:, U] (CGS2), then r ← (I − Q Qᵀ) r, τ = H r.
  const int u = static_cast<int>(unactuated_.size());
  Q_.resize(H.rows(), u);
  for (int i = 0; i < u; ++i) {
    auto qi = Q_.col(i);
    qi = H.col(unactuated_[i]);
    for (int pass = 0; pass < 2; ++pass)
      for (int j = 0; j < i; ++j) qi -= Q_.col(j).dot(qi) * Q_.col(j);
    qi /= qi.norm();
  }
  for (int i = 0; i < u; ++i) r -= Q_.col(i).dot(r) * Q_.col(i);
  tau.noalias() = H * r;
}

}  // namespace snakesim

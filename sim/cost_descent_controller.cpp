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
                                                    const JointMask& failed) {
  const int n = model_.n(), k = n + 2, nj = n - 1;
  Eigen::Vector3d s;
  errors(t, x, ref, s, dphi_);
  ControlOutput& out = out_;
  out.V = s.dot(gains_.K_w2.cwiseProduct(s)) + dphi_.dot(K_phi_.cwiseProduct(dphi_));
  out.tau.setZero(nj);

  // An empty mask means no joint has failed.
  auto is_failed = [&failed](int j) { return j < static_cast<int>(failed.size()) && failed[j]; };
  unactuated_ = {0, 1, 2};
  for (int j = 0; j < nj; ++j)
    if (is_failed(j)) unactuated_.push_back(3 + j);
  const int u = static_cast<int>(unactuated_.size());
  if (u == k) return out;  // every joint failed

  // r = H⁻¹h + g, g = −(∂V/∂q̇)ᵀ; then τ = [H (I − P_U) r]_A (header).
  model_.H_and_h(x.q, x.qd, H_, r_);
  chol_.compute(H_);
  chol_.solveInPlace(r_);
  r_.head<3>() += 2. * gains_.K_w2.cwiseProduct(s);
  r_.tail(nj) += 2. * K_phi_.cwiseProduct(dphi_);
  // Q: orthonormal columns spanning H_U = H[:, U] (CGS2), then r ← (I − Q Qᵀ) r.
  Q_.resize(k, u);
  for (int i = 0; i < u; ++i) {
    auto qi = Q_.col(i);
    qi = H_.col(unactuated_[i]);
    for (int pass = 0; pass < 2; ++pass)
      for (int j = 0; j < i; ++j) qi -= Q_.col(j).dot(qi) * Q_.col(j);
    qi /= qi.norm();
  }
  for (int i = 0; i < u; ++i) r_ -= Q_.col(i).dot(r_) * Q_.col(i);
  tau_full_.noalias() = H_ * r_;

  const double lim = gains_.torque_limit;
  for (int j = 0; j < nj; ++j)
    if (!is_failed(j)) out.tau(j) = std::clamp(tau_full_(3 + j), -lim, lim);
  return out;
}

}  // namespace snakesim

#include "sim/cost_descent_controller.h"

#include <algorithm>
#include <cmath>

#include "sim/angles.h"

namespace snakesim {

CostDescentController::CostDescentController(const RobotParams& robot, const FrictionParams& friction,
                                             const ControllerGains& gains)
    // ldlt_ preallocated in place: Eigen's LDLT(size) leaves its ComputationInfo unset, and moving it into
    // the member reads that (undefined behaviour, reported by UBSan).
    : model_(robot, friction), ldlt_(robot.n + 2) {
  const int n = robot.n, k = n + 2;
  dphi_.resize(n - 1);
  rhs_.resize(k);
  H_.resize(k, k);
  HinvE_.resize(k, n - 1);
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
  // δ = φ̇ʳ − φ̇ with φ̇ʳ of paper eq. 14 (as SerpenoidRates, without its allocation).
  const int n = model_.n();
  const SerpenoidParams& sp = gains_.serpenoid;
  const double k = 2. * M_PI * sp.T / n;
  for (int i = 1; i < n; ++i) dphi(i - 1) = k * sp.alpha * sp.v * std::cos(sp.v * t - k * i) - x.qd(2 + i);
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

ControlOutput CostDescentController::compute(double t, const State& x, const RefSample& ref,
                                             const JointMask& failed) {
  const int n = model_.n(), k = n + 2, nj = n - 1;
  Eigen::Vector3d s;
  errors(t, x, ref, s, dphi_);
  ControlOutput out;
  out.V = s.dot(gains_.K_w2.cwiseProduct(s)) + dphi_.dot(K_phi_.cwiseProduct(dphi_));
  out.tau = Eigen::VectorXd::Zero(nj);

  // rhs = −(∂V/∂q̇)ᵀ + H⁻¹h
  H_ = model_.H(x.q);
  ldlt_.compute(H_);
  rhs_ = model_.h(x.q, x.qd);
  ldlt_.solveInPlace(rhs_);
  rhs_.head<3>() += 2. * gains_.K_w2.cwiseProduct(s);
  rhs_.tail(nj) += 2. * K_phi_.cwiseProduct(dphi_);

  // H⁻¹E, then B̃'s lower block: the columns of the joints that still work (paper eq. 12).
  HinvE_.setZero();
  HinvE_.bottomRows(nj).setIdentity();
  ldlt_.solveInPlace(HinvE_);
  // An empty mask means no joint has failed.
  auto is_failed = [&failed](int j) { return j < static_cast<int>(failed.size()) && failed[j]; };
  int active = 0;
  for (int j = 0; j < nj; ++j) active += is_failed(j) ? 0 : 1;
  if (active == 0) return out;
  A_.resize(k, active);
  for (int j = 0, c = 0; j < nj; ++j)
    if (!is_failed(j)) A_.col(c++) = HinvE_.col(j);
  qr_.compute(A_);
  tau_active_ = qr_.solve(rhs_);

  const double lim = gains_.torque_limit;
  for (int j = 0, c = 0; j < nj; ++j)
    if (!is_failed(j)) out.tau(j) = std::clamp(tau_active_(c++), -lim, lim);
  return out;
}

}  // namespace snakesim

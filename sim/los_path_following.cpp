#include "sim/los_path_following.h"

#include <algorithm>
#include <cmath>

#include "sim/angles.h"

namespace snakesim {

LosPathFollowingController::LosPathFollowingController(const RobotParams& robot, const LosOptions& options)
    : robot_(robot), options_(options) {
  delta_ = std::isfinite(options.delta) ? options.delta : 3. * M_PI / robot.n;
  out_.tau.setZero(robot.n - 1);
}

const ControlOutput& LosPathFollowingController::compute(double t, const State& x, const RefSample& ref,
                                                         const KnownFaults& known) {
  const int n = robot_.n, nj = n - 1;
  const double l = robot_.l;
  const LosOptions& o = options_;
  // Link angles, mean heading θ̄ and centre of mass p̄ (p_i = p_h − 2l Σ_{k<i} e_k − l e_i).
  const Eigen::Vector2d p_h = x.q.head<2>();
  double th = x.q(2), th_sum = 0.;
  Eigen::Vector2d tail_of_prev = p_h, p_sum = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) {
    if (i > 0) th += x.q(2 + i);
    const Eigen::Vector2d e(std::cos(th), std::sin(th));
    p_sum += tail_of_prev - l * e;
    tail_of_prev -= 2. * l * e;
    th_sum += th;
  }
  theta_bar_ = th_sum / n;
  const Eigen::Vector2d p = o.point == LosPoint::kHead ? p_h : Eigen::Vector2d(p_sum / n);

  // The path at the closest-in-time point: pʳ(t), tangent ψ_p (header).
  const Eigen::Vector2d p_r = ref.w.head<2>(), v_r = ref.wd.head<2>();
  const double psi_p = v_r.squaredNorm() > 1e-18 ? std::atan2(v_r.y(), v_r.x()) : ref.w(2);
  const Eigen::Vector2d tangent(std::cos(psi_p), std::sin(psi_p)), normal(-tangent.y(), tangent.x());
  p_y_ = normal.dot(p - p_r);
  e_s_ = tangent.dot(p_r - p_h);
  theta_ref_ = psi_p - std::atan(p_y_ / o.lookahead);
  phi0_ = std::clamp(o.k_theta * WrapAngle(theta_bar_ - theta_ref_), -o.phi0_max, o.phi0_max);

  // Gait phase ψ, integrated with ω_eff over the period since the last call.
  omega_eff_ = o.omega * std::clamp(1. + o.speed_gain * e_s_, 0., o.omega_max_ratio);
  if (started_) psi_ += omega_eff_ * (t - t_prev_);
  started_ = true;
  t_prev_ = t;

  ControlOutput& out = out_;
  out.tau.resize(nj);
  for (int j = 0; j < nj; ++j) {
    const bool dead = known.is_free(j) || known.is_locked(j);
    if (dead) {
      out.tau(j) = 0.;
      continue;
    }
    const double phase = psi_ - (j + 1) * delta_;
    const double phi_ref = o.alpha * std::sin(phase) + phi0_;
    const double phid_ref = o.alpha * omega_eff_ * std::cos(phase);
    const double tau = o.kp * (phi_ref - x.q(3 + j)) + o.kd * (phid_ref - x.qd(3 + j));
    out.tau(j) = std::clamp(tau, -o.torque_limit, o.torque_limit);
  }
  return out;
}

}  // namespace snakesim

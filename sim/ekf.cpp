#include "sim/ekf.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/angles.h"
#include "sim/small_cholesky.h"

namespace snakesim {

SnakeEkf::SnakeEkf(const RobotParams& robot, const FrictionParams& friction, const EkfOptions& options)
    : robot_(robot),
      friction_(friction),
      options_(options),
      filter_(options.covariance_update),
      lock_model_(robot, friction) {
  reset(State(robot.n));
}

Eigen::MatrixXd SnakeEkf::InitialCovariance() const {
  const int k = robot_.n + 2;
  Eigen::VectorXd d(2 * k);
  d.head(2).setConstant(options_.initial_std_pos);
  d.segment(2, k - 2).setConstant(options_.initial_std_angle);
  d.segment(k, 2).setConstant(options_.initial_std_vel);
  d.tail(k - 2).setConstant(options_.initial_std_rate);
  return d.cwiseAbs2().asDiagonal();
}

void SnakeEkf::reset(const State& x0) {
  filter_.reset(x0.eta(), InitialCovariance());
  linearised_ago_ = -1;
  have_time_ = false;
  t_prev_ = 0.;
  updates_ = 0;
  last_update_ = KalmanUpdateInfo{};
}

Eigen::MatrixXd SnakeEkf::ProcessNoise(const Eigen::MatrixXd& B, double T_c) const {
  Eigen::MatrixXd Q, MMt;
  ProcessNoiseInto(B, T_c, MMt, Q);
  return Q;
}

void SnakeEkf::ProcessNoiseInto(const Eigen::MatrixXd& B, double T_c, Eigen::MatrixXd& MMt,
                                Eigen::MatrixXd& Q) const {
  const int k = robot_.n + 2;
  // G = [½ T_c² M; T_c M], M = H⁻¹E = B's lower block, so σ_τ² G Gᵀ = σ_τ² [¼T_c⁴ ½T_c³; ½T_c³ T_c²] ⊗ M Mᵀ:
  // one k × k product instead of a 2k × 2k one.
  MMt.noalias() = (options_.sigma_tau * options_.sigma_tau) * (B.bottomRows(k) * B.bottomRows(k).transpose());
  const double T2 = T_c * T_c;
  Q.resize(2 * k, 2 * k);
  Q.topLeftCorner(k, k) = (0.25 * T2 * T2) * MMt;
  Q.topRightCorner(k, k) = (0.5 * T2 * T_c) * MMt;
  Q.bottomLeftCorner(k, k) = (0.5 * T2 * T_c) * MMt;
  Q.bottomRightCorner(k, k) = T2 * MMt;
  const auto add = [&](int from, int count, double density) {
    Q.diagonal().segment(from, count).array() += T_c * density * density;
  };
  add(0, 2, options_.process_noise_pos);
  add(2, k - 2, options_.process_noise_angle);
  add(k, 2, options_.process_noise_vel);
  add(k + 2, k - 2, options_.process_noise_rate);
}

void SnakeEkf::predict(const Eigen::VectorXd& tau, double T_c) {
  if (!(T_c > 0.)) return;
  // (Into the filter's workspaces: a prediction allocates nothing once they are sized.)
  if (tau.size() == robot_.n - 1)
    u_ = tau;
  else
    u_.setZero(robot_.n - 1);
  const int substeps = std::max(1, static_cast<int>(std::ceil(T_c / options_.max_substep - 1e-9)));
  if (substeps == 1 && options_.transition == TransitionJacobian::kEuler) {
    predict_one_step(T_c);
    return;
  }
  linearised_ago_ = -1;
  DiscreteTransition& tr = transition_;
  PropagateEtaInto(robot_, friction_, filter_.x(), u_, T_c, substeps, options_.transition, options_.jacobian,
                   propagation_, tr);
  ProcessNoiseInto(tr.B, T_c, MMt_, Q_);
  if (tr.A_bottom.size() > 0)
    filter_.predict_second_order(tr.eta, tr.A_bottom, tr.h, Q_);
  else
    filter_.predict(tr.eta, tr.F, Q_);
}

void SnakeEkf::predict_one_step(double T_c) {
  const int k = robot_.n + 2;
  const double h = T_c;
  const Eigen::VectorXd& x = filter_.x();
  // (T_c = t − t_prev moves in its last bits from step to step: compared with a tolerance.)
  const bool relinearise = linearised_ago_ < 0 || linearised_ago_ + 1 >= options_.jacobian_every ||
                           std::abs(T_c - T_linearised_) > 1e-9 * T_linearised_ || A_b_.rows() != k;
  if (relinearise) {
    EtaDotLinearisation& l = propagation_.l1;
    LineariseEtaDotInto(robot_, friction_, x, u_, true, options_.jacobian, propagation_.linearisation, l);
    A_b_ = l.A.bottomRows(k);
    ProcessNoiseInto(l.B, T_c, MMt_, Q_);
    f_ = l.eta_dot;
    linearised_ago_ = 0;
    T_linearised_ = T_c;
  } else {
    EtaDotInto(robot_, friction_, x, u_, propagation_.dynamics, propagation_.qdd, f_);
    ++linearised_ago_;
  }
  if (options_.mean == MeanPropagation::kTaylor2) {
    // η̂ + h f + ½ h² A f with A f = [f_q̇; A_b f] (A's top rows are [0 I]).
    x_pred_ = x + h * f_;
    x_pred_.head(k) += (0.5 * h * h) * f_.tail(k);
    x_pred_.tail(k).noalias() += (0.5 * h * h) * (A_b_ * f_);
  } else {  // the RK4 step, as PropagateEtaInto computes it
    EtaDotRk4StagesInto(robot_, friction_, x, u_, h, f_, propagation_);
    x_pred_ = x;
    Rk4Advance(x_pred_, h, f_, propagation_.rk4);
  }
  filter_.predict_second_order(x_pred_, A_b_, h, Q_);
}

KalmanUpdateInfo SnakeEkf::correct(const Measurement& y) {
  const int joints = robot_.n - 1;
  rows_.clear();
  rows_.push_back(0);
  rows_.push_back(1);
  rows_.push_back(2);
  for (int i = 0; i < joints; ++i) {
    if (y.measured(i)) rows_.push_back(3 + i);
  }
  const int m = static_cast<int>(rows_.size());
  nu_.resize(m);
  for (int j = 0; j < m; ++j) {
    double v = y.q(rows_[j]) - filter_.x()(rows_[j]);
    if (options_.wrap_angle_innovation && rows_[j] >= 2) v = WrapAngle(v);
    nu_(j) = v;
  }
  if (R_.rows() != m) R_ = Eigen::MatrixXd::Identity(m, m) * (options_.sigma_meas * options_.sigma_meas);
  last_update_ = filter_.update_selected(nu_, rows_, R_);
  return last_update_;
}

const State& SnakeEkf::update(double t, const Eigen::VectorXd& tau_prev, const Measurement& y, const State&) {
  if (have_time_) {
    if (y.known.any_locked()) {
      // The filter's model has no constraint: it is told the locks' reaction as their joints' torque at
      // the mean (SnakeModel::LockReactionInto, docs/model.md eq. L2), so that its q̈_L = 0 there.
      const Eigen::Index k = filter_.x().size() / 2;
      tau_locked_ = tau_prev;
      lock_model_.LockReactionInto(filter_.x().head(k), filter_.x().tail(k), y.known.locked, tau_locked_);
      predict(tau_locked_, t - t_prev_);
    } else {
      predict(tau_prev, t - t_prev_);
    }
  }
  have_time_ = true;
  t_prev_ = t;
  correct(y);
  ++updates_;
  const Eigen::Index k = filter_.x().size() / 2;
  estimate_.q = filter_.x().head(k);
  estimate_.qd = filter_.x().tail(k);
  return estimate_;
}

std::string SnakeEkf::failure() const {
  if (!filter_.x().allFinite()) return "EKF diverged: non-finite estimate";
  // (The sum: a NaN or ±∞ anywhere makes it non-finite, at a tenth of allFinite()'s cost; so would entries
  // near 1e308, which are a divergence too.)
  if (!std::isfinite(filter_.P().sum())) return "EKF diverged: non-finite covariance";
  if (!(filter_.P().diagonal().minCoeff() > 0.)) {
    std::ostringstream m;
    m << "EKF diverged: covariance P lost positive definiteness (min diagonal "
      << filter_.P().diagonal().minCoeff() << ")";
    return m.str();
  }
  if (options_.pd_check_every > 1 && (updates_ - 1) % options_.pd_check_every != 0) return "";
  // P is symmetrised after every step, so LLT sees the matrix itself.
  if (!pd_check_.compute(filter_.P())) {
    std::ostringstream m;
    m << "EKF diverged: covariance P lost positive definiteness (min diagonal "
      << filter_.P().diagonal().minCoeff() << ")";
    return m.str();
  }
  return "";
}

}  // namespace snakesim

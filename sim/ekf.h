#pragma once
#include <memory>
// The snake's extended Kalman filter (paper Sec. V): state η = [q; q̇] ∈ R^{2(n+2)}, model
// η̇ = f(η) + B(η)τ (paper eq. 4) with the CONTROLLER's robot and friction parameters, measurement q only.
//
// Predict over the control period that just ended, T_c = t − t_prev, under the torque τ commanded over it:
//   η̂⁻ = Φ(η̂, τ)       RK4 in substeps of at most max_substep (sim/ekf_jacobian.h)
//   P⁻ = F P Fᵀ + Q,   F = ∂Φ/∂η, by default F = I + T_c A(η̂), A = ∂(f + Bτ)/∂η (see below)
//   Q = G Σ_τ Gᵀ + T_c diag(σ_q², σ_q̇²),   G = [½ T_c² M; T_c M],   M = H(q̂)⁻¹ E,   Σ_τ = σ_τ² I:
//     the plant receives τ + w, w ~ N(0, σ_τ² I) held over the period (paper Sec. V: σ_τ = 1e-3 N m), which
//     to leading order moves q̇ by T_c M w and q by ½ T_c² M w (B = [0; M]). The diagonal random-walk terms
//     (process_noise_*) stand for what the model gets wrong (paper Case 3: the plant's friction is not the
//     controller's) and keep the filter from trusting the model absolutely.
// Locked joints (Measurement::known.locked): the model has no constraint, so the torque it is told on a
//   locked joint is the lock's reaction at the mean, τ_L = (CᵀH⁻¹C)⁻¹CᵀH⁻¹(h − E τ_A) (docs/model.md eq. L2),
//   under which its q̈_L = 0; the joint's angle is still measured.
// Correct with y = C η + v: C selects x_h, y_h, θ_1 and the φ_i not flagged in
// Measurement::known.sensor_dropped
//   (a failed joint's angle is lost, paper Sec. V: the measurement vector shrinks and the filter goes on),
//   R = σ_y² I (paper Sec. V: σ_y = 1e-2 m or rad). Angle innovations are wrapped to (−π, π].
//
// Why F = I + T_c A (kEuler): the eigenvalues of A at random states (n = 3..20) have |λ| ≤ 70 s⁻¹ with
// viscous friction and ≤ 250 s⁻¹ with Coulomb μ_n = 0.15 (slope μ m g / v_reg), so at T_c = 1 ms
// T_c|λ| ≤ 0.25 and F's O((T_c A)²) error only perturbs the covariance (A is strongly non-normal, so single
// entries of F can be off by ~0.2; tests/test_ekf_jacobian.cpp prints them). On the tracking tests kEuler
// and kRk4 give the same errors to three digits, and kEuler needs one Jacobian per step instead of four.
// kRk4 gives the exact derivative of the RK4 map (long periods).
//
// Cost (one substep, kEuler): relinearising costs more than the rest of an update together (the analytic
// ∂r/∂η, H⁻¹ of it and of E, Q), and along a run A changes on the gait's time scale (seconds), not the
// control period's. So A, B and Q are recomputed every jacobian_every periods (default 8) and kept in
// between, and the prior mean is the second-order Taylor step η̂ + h f + ½ h² A f from the same A (one
// dynamics evaluation, f, per period instead of RK4's four; O(h³) against O(h⁵) per step, at h = 1 ms far
// below the model's mismatch with the plant). Instructions per update() at n = 10 (callgrind, the bench's
// `ekf` loop): 215k with jacobian_every = 1 and the RK4 mean, 180k with the Taylor mean, 136k / 115k / 104k
// with jacobian_every = 2 / 4 / 8. Estimation errors on the three tracking setups of tests/test_ekf.cpp
// (matched plant, joint 5 passive, Case 3 mismatch) change by at most 1 % at 8 (the test prints them), and
// in the paper's closed loop, fed the exact filter's data on its trajectory, by at most 1 % in every paired
// run of tests/test_ekf_accuracy.cpp (n = 10-20, Cases 2-3; docs/reproduction/ekf_accuracy.md: single
// closed-loop runs of the two filters differ by far more, as any two runs that differ by rounding do).
// The covariance products then cost most of the rest (F P Fᵀ 35k, the correction 43k of the 104k: Eigen's
// general products pack and block 24 × 24 operands); sim/small_products.h does them with register
// accumulators, AVX2 where the CPU has it: 59.5k instructions per update() in the Simulation's loop at n = 10
// (callgrind; F P Fᵀ 15.7k, the correction 18.5k).
//
// A = ∂(f + Bτ)/∂η is analytic by default (JacobianMethod::kAnalytic, O(n²)); the AutoDiff version through
// the templated model is kept as the reference that the tests compare it with. Cost of one update()
// (predict + correct, defaults, `snakesim bench`'s step_us.ekf, one core of the 2-core dev box under load):
// ≈ 5.5 µs at n = 10, ≈ 28 µs at n = 20 (before the kept linearisation: 20 / 70 µs, kRk4 36 / 180 µs; the
// Joseph form added 5 / 27 µs).
//
// Time: the first update after reset() only corrects (no period has elapsed); each later one predicts over
// t − t_prev. Initial estimate: reset(x0) sets η̂ = x0 — the Simulation passes the true initial state, as the
// paper's runs start the observer there — with P₀ = diag(initial_std_*²).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/ekf_core.h"
#include "sim/ekf_jacobian.h"
#include "sim/estimator.h"
#include "sim/robot.h"
#include "sim/small_cholesky.h"
#include "sim/snake_model.h"

namespace snakesim {

// The prior mean η̂⁻ over one control period h = T_c (one substep):
//   kRk4:     the RK4 step of η̇ (three more evaluations of the dynamics)
//   kTaylor2: η̂ + h f + ½ h² A f, f = η̇(η̂), A = ∂η̇/∂η (the linearisation the covariance uses): O(h³) per step
enum class MeanPropagation { kRk4, kTaylor2 };
// The scenario key's spelling (`estimator.mean`): "rk4", "taylor2".
inline const char* MeanPropagationName(MeanPropagation m) {
  return m == MeanPropagation::kRk4 ? "rk4" : "taylor2";
}

struct EkfOptions {
  double sigma_tau = 1e-3;   // torque noise per joint [N m] (paper Sec. V)
  double sigma_meas = 1e-2;  // measurement noise on x_h, y_h [m], θ_1, φ_i [rad] (paper Sec. V)

  // P₀. reset() starts at the true state; positions are given the measurement's uncertainty, velocities
  // enough to absorb a start that is not exactly at rest (not in the paper: chosen here).
  double initial_std_pos = 1e-2;    // x_h, y_h [m]
  double initial_std_angle = 1e-2;  // θ_1, φ_i [rad]
  double initial_std_vel = 0.1;     // ẋ_h, ẏ_h [m/s]
  double initial_std_rate = 0.5;    // θ̇_1, φ̇_i [rad/s]

  // Extra process noise, Q += T_c diag(σ²): white-noise densities of random walks on q and q̇ (model
  // mismatch; not in the paper). Tuned on n = 10 with joint 5 unmeasured (tests/test_ekf.cpp): on the
  // matched model plant (and on the Box2D plant, which agrees with it) these give RMS errors of 0.8 mm
  // (head), 0.004 rad (unmeasured φ_5), 0.07 (q̇, mixed units) and a mean NIS/m of 0.99; under Case 3's
  // mismatch (plant on Table II) 3.7 mm, 0.09 rad, NIS/m 1.14. For Case 3, process_noise_rate = 1.0 is
  // consistent (NIS/m 1.03, φ_5 0.07 rad) at the price of noisier q̇ on a matched plant (0.11).
  double process_noise_pos = 1e-3;    // x_h, y_h [m/√s]
  double process_noise_angle = 1e-3;  // θ_1, φ_i [rad/√s]
  double process_noise_vel = 5e-2;    // ẋ_h, ẏ_h [m s^-3/2]
  double process_noise_rate = 0.5;    // θ̇_1, φ̇_i [rad s^-3/2]

  double max_substep = 1e-3;  // longest RK4 step of the prediction [s] (the model plant's default dt)
  // With one substep and kEuler (the defaults): relinearise (A, B and so Q) every `jacobian_every`
  // predictions and keep them in between (1: every control period), and propagate the mean by RK4 (kRk4) or
  // by the second-order Taylor step from the linearisation (kTaylor2). See "Cost" in the header comment.
  int jacobian_every = 8;
  MeanPropagation mean = MeanPropagation::kTaylor2;
  TransitionJacobian transition = TransitionJacobian::kEuler;
  JacobianMethod jacobian = JacobianMethod::kAnalytic;  // kAutoDiff: the reference, slower (ekf_jacobian.h)
  CovarianceUpdate covariance_update = CovarianceUpdate::kStandard;
  bool wrap_angle_innovation = true;  // compare angles modulo 2π (harmless when the sensor does not wrap)
  // failure(): η̂ and P finite with a positive diagonal after every update; P positive definite (Cholesky,
  // as costly as the rest of the correction: ~1.5 µs at n = 10) on the first update and every this many
  // after it, so that a loss of definiteness is reported within pd_check_every control periods (not in the
  // paper; not a scenario key).
  int pd_check_every = 50;
};

class SnakeEkf : public Estimator {
 public:
  SnakeEkf(const RobotParams& robot, const FrictionParams& friction, const EkfOptions& options = {});

  void reset(const State& x0) override;
  // Predicts over t − t_prev under tau_prev, then corrects with y. `truth` is not read.
  const State& update(double t, const Eigen::VectorXd& tau_prev, const Measurement& y,
                      const State& truth) override;
  std::string name() const override { return "ekf"; }
  std::unique_ptr<Estimator> clone() const override { return std::make_unique<SnakeEkf>(*this); }
  // Non-finite η̂ or P, a non-positive variance, or P not positive definite (Cholesky fails, tested every
  // pd_check_every updates): the filter has diverged.
  std::string failure() const override;

  // The two halves, for tests and tools.
  void predict(const Eigen::VectorXd& tau, double T_c);
  KalmanUpdateInfo correct(const Measurement& y);

  State estimate() const { return State::FromEta(filter_.x()); }
  const Eigen::VectorXd& eta() const { return filter_.x(); }
  const Eigen::MatrixXd& covariance() const { return filter_.P(); }
  const KalmanUpdateInfo& last_update() const { return last_update_; }
  // What the last update() used, for a detector that follows the filter's error dynamics (sim/diagnosis.h):
  // the measured components of η and their innovation ν (angles wrapped), the innovation's factor L and the
  // gain's Mᵀ (ExtendedKalmanFilter::innovation_factor, gain_factor), and whether it predicted (not the first
  // update after reset()).
  const std::vector<int>& measured_rows() const { return rows_; }
  const Eigen::VectorXd& innovation() const { return nu_; }
  const ExtendedKalmanFilter& core() const { return filter_; }
  bool predicted() const { return predicted_; }
  // η̂ ← η̂ + d, P kept: the detector's handover to the declared hypothesis' filter mean (D7, sim/diagnosis.h).
  void shift_estimate(const Eigen::VectorXd& d) { filter_.shift(d); }
  // The last prediction's period h and its transition applied to a vector, out = F d (F = I + h A with the
  // kept linearisation in one substep, else PropagateEtaInto's F), and the input matrix M = H⁻¹E (k × (n −
  // 1), B's lower block) at that linearisation.
  double last_period() const { return T_last_; }
  void transition_times(const Eigen::VectorXd& d, Eigen::VectorXd& out) const;
  Eigen::Ref<const Eigen::MatrixXd> input_matrix() const;
  const EkfOptions& options() const { return options_; }
  // Q for one period of length T_c, given B(η̂) (formula in the header comment).
  Eigen::MatrixXd ProcessNoise(const Eigen::MatrixXd& B, double T_c) const;
  // The same into Q, with MMt = σ_τ² M Mᵀ as storage.
  void ProcessNoiseInto(const Eigen::MatrixXd& B, double T_c, Eigen::MatrixXd& MMt, Eigen::MatrixXd& Q) const;
  Eigen::MatrixXd InitialCovariance() const;

 private:
  RobotParams robot_;
  FrictionParams friction_;
  EkfOptions options_;
  ExtendedKalmanFilter filter_;
  bool have_time_ = false;
  bool predicted_ = false;      // the last update() predicted
  bool last_one_step_ = false;  // ... through predict_one_step (else through transition_)
  double T_last_ = 0.;
  double t_prev_ = 0.;
  long updates_ = 0;  // since reset()
  KalmanUpdateInfo last_update_;
  State estimate_;                  // update()'s answer, η̂ split into q̂, q̂̇
  mutable SmallCholesky pd_check_;  // failure()'s factor of P, kept (P is 83 KB at n = 100)
  std::vector<int> rows_;           // measured components of η
  Eigen::VectorXd nu_;
  Eigen::MatrixXd R_;
  // predict()'s storage, so that an update allocates nothing once it is sized.
  Eigen::VectorXd u_;
  SnakeModel lock_model_;       // the model, for the locked joints' reaction (update())
  Eigen::VectorXd tau_locked_;  // the torque with it
  PropagationWorkspace propagation_;
  DiscreteTransition transition_;
  Eigen::MatrixXd MMt_, Q_;
  // The one-substep Euler path (predict_one_step): A's bottom rows, f, the prior mean, the age of A.
  void predict_one_step(double T_c);
  Eigen::MatrixXd A_b_;
  Eigen::VectorXd f_, x_pred_;
  int linearised_ago_ = -1;  // predictions since A_b_ and Q_ were computed (−1: never)
  double T_linearised_ = 0.;
};

}  // namespace snakesim

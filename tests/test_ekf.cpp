// The snake EKF (paper Sec. V) on the model plant with the paper's noise (torque σ = 1e-3 N m,
// measurements σ = 1e-2 m or rad), with and without a joint angle lost, and under Case 3's friction mismatch.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "sim/ekf.h"
#include "sim/model_plant.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::Robot;

struct TrackingSetup {
  int n = 10;
  FrictionParams plant_friction;  // the plant's ground (Table II for the Case 3 mismatch)
  FrictionParams model_friction;  // the EKF's (the controller's, Table I)
  int free_joint = -1;            // 0-based joint index that is passive (τ ≡ 0) and unmeasured, or −1
  double seconds = 10.;
  double T_c = 1e-3;
  unsigned seed = 1;
  EkfOptions options;
  double vel_offset = 0.05, rate_offset = 0.3;  // initial estimate error on ẋ_h, ẏ_h [m/s] and θ̇_1, φ̇ [rad/s]
};

struct TrackingResult {
  double rms_pos = 0.;       // RMS of |p̂_h − p_h| over the run [m]
  double rms_angle = 0.;     // RMS over the run and over θ_1 and the measured φ_i [rad]
  double rms_phi_free = 0.;  // RMS of φ̂ − φ at the free joint [rad]
  double rms_meas_pos = 0.;  // the raw measurement's |y_p − p_h|, for comparison [m]
  double vel_err_start = 0.;  // RMS over the components of q̇̂ − q̇ at t = 0 (the initial estimate's error)
  double vel_err_end = 0.;       // the same, RMS over the last 10 % of the run
  double t_converged = -1.;      // first time the velocity error is below 2 × vel_err_end [s]
  double mean_nis_per_dof = 0.;  // mean NIS / m (≈ 1 for a consistent filter)
  double max_abs_phi = 0.;       // how far the joints swing
  double head_travel = 0.;       // |p_h(end) − p_h(0)| [m]
  Eigen::VectorXd final_eta_hat;
};

// Drives the plant with a PD on the true joint angles towards a travelling wave (a smooth torque that makes
// the snake slither), noise as the paper: the plant receives τ + N(0, σ_τ²) on every active joint, the
// sensors report q + N(0, σ_y²). The order is the Simulation's: measure → estimate → torque → plant.
TrackingResult RunOnModelPlant(const TrackingSetup& s) {
  const RobotParams rp = Robot(s.n);
  const int joints = s.n - 1, k = s.n + 2;
  ModelPlant plant(rp, s.plant_friction);
  SnakeEkf ekf(rp, s.model_friction, s.options);
  std::mt19937 rng(s.seed);
  std::normal_distribution<double> torque_noise(0., s.options.sigma_tau),
      meas_noise(0., s.options.sigma_meas);

  State x0(s.n);
  plant.reset(x0);
  State xhat0 = x0;
  xhat0.qd.head(2).setConstant(s.vel_offset);
  xhat0.qd.tail(s.n).setConstant(s.rate_offset);
  ekf.reset(xhat0);

  Measurement y;
  y.known.sensor_dropped.assign(joints, false);
  if (s.free_joint >= 0) y.known.sensor_dropped[s.free_joint] = true;
  const double amp = 0.6, omega = 2., lag = 2. * M_PI * 1.5 / s.n, kp = 0.5, kd = 0.05;

  TrackingResult out;
  const int steps = static_cast<int>(std::lround(s.seconds / s.T_c));
  const int window = steps / 10;
  Eigen::VectorXd tau_prev = Eigen::VectorXd::Zero(joints);
  double sum_pos = 0., sum_meas = 0., sum_ang = 0., sum_free = 0., sum_nis = 0., sum_v1 = 0.;
  std::vector<double> vel_err(steps);
  long n_ang = 0;
  for (int step = 0; step < steps; ++step) {
    const double t = step * s.T_c;
    const State x = plant.state();
    y.q = x.q;
    for (int i = 0; i < k; ++i) y.q(i) += meas_noise(rng);
    const State xhat = ekf.update(t, tau_prev, y, x);
    sum_nis += ekf.last_update().nis / ekf.last_update().m;

    const Eigen::VectorXd e = xhat.q - x.q;
    sum_pos += e.head(2).squaredNorm();
    sum_meas += (y.q - x.q).head(2).squaredNorm();
    for (int i = 2; i < k; ++i) {
      if (i >= 3 && y.known.sensor_dropped[i - 3]) continue;
      sum_ang += e(i) * e(i);
      ++n_ang;
    }
    if (s.free_joint >= 0) sum_free += std::pow(e(3 + s.free_joint), 2);
    const double ev = (xhat.qd - x.qd).squaredNorm() / k;
    vel_err[step] = std::sqrt(ev);
    if (step >= steps - window) sum_v1 += ev;
    out.max_abs_phi = std::max(out.max_abs_phi, x.q.tail(joints).cwiseAbs().maxCoeff());

    ActuatorCommand cmd;
    cmd.tau = Eigen::VectorXd::Zero(joints);
    for (int i = 0; i < joints; ++i) {
      if (i == s.free_joint) continue;
      const double ref = amp * std::sin(omega * t - lag * i),
                   ref_d = amp * omega * std::cos(omega * t - lag * i);
      cmd.tau(i) = kp * (ref - x.q(3 + i)) + kd * (ref_d - x.qd(3 + i));
    }
    tau_prev = cmd.tau;
    for (int i = 0; i < joints; ++i)
      if (i != s.free_joint) cmd.tau(i) += torque_noise(rng);
    plant.step(cmd, s.T_c);
  }
  out.rms_pos = std::sqrt(sum_pos / steps);
  out.rms_meas_pos = std::sqrt(sum_meas / steps);
  out.rms_angle = std::sqrt(sum_ang / n_ang);
  out.rms_phi_free = std::sqrt(sum_free / steps);
  out.vel_err_start = vel_err[0];
  out.vel_err_end = std::sqrt(sum_v1 / window);
  for (int step = 0; step < steps && out.t_converged < 0.; ++step)
    if (vel_err[step] < 2. * out.vel_err_end) out.t_converged = step * s.T_c;
  out.mean_nis_per_dof = sum_nis / steps;
  out.head_travel = (plant.state().q.head(2) - x0.q.head(2)).norm();
  out.final_eta_hat = ekf.eta();
  return out;
}

void Print(const char* what, const TrackingResult& r) {
  std::cout << what << ": RMS |p_hat - p| = " << 100. * r.rms_pos << " cm (raw measurement "
            << 100. * r.rms_meas_pos << " cm), RMS angle error " << r.rms_angle << " rad, free joint "
            << r.rms_phi_free << " rad, velocity error RMS " << r.vel_err_start << " -> " << r.vel_err_end
            << " (below twice that from t = " << r.t_converged << " s), mean NIS/m " << r.mean_nis_per_dof
            << ", max |phi| " << r.max_abs_phi << " rad, head travel " << r.head_travel << " m\n";
}

TEST(SnakeEkf, TracksModelPlantWithPaperNoise) {
  TrackingSetup s;
  const TrackingResult r = RunOnModelPlant(s);
  Print("all joints measured", r);
  EXPECT_LT(r.rms_pos, 0.02);
  EXPECT_LT(r.rms_pos, r.rms_meas_pos);  // filtering beats the raw measurement
  EXPECT_LT(r.rms_angle, s.options.sigma_meas);
  EXPECT_LT(r.vel_err_end, 0.3 * r.vel_err_start);  // velocities (never measured) converge
  EXPECT_GE(r.t_converged, 0.);
  EXPECT_LT(r.t_converged, 0.5);
  EXPECT_GT(r.mean_nis_per_dof, 0.5);
  EXPECT_LT(r.mean_nis_per_dof, 2.);
}

TEST(SnakeEkf, EstimatesUnmeasuredPassiveJoint) {
  TrackingSetup s;
  s.free_joint = 4;  // joint 5: passive (τ_5 ≡ 0) and its angle lost (paper Cases 2, 3)
  const TrackingResult r = RunOnModelPlant(s);
  Print("joint 5 passive and unmeasured", r);
  EXPECT_LT(r.rms_phi_free, 0.05);
  EXPECT_LT(r.rms_pos, 0.02);
  EXPECT_LT(r.vel_err_end, 0.3 * r.vel_err_start);
  EXPECT_GE(r.t_converged, 0.);
  EXPECT_LT(r.t_converged, 0.5);
}

// Case 3's mismatch: the plant's ground follows Table II (c_n = 8, Coulomb μ_n = 0.15), the EKF keeps Table
// I.
TEST(SnakeEkf, StaysUsefulUnderCase3FrictionMismatch) {
  TrackingSetup s;
  s.plant_friction = FrictionParams::TableII();
  s.free_joint = 4;
  const TrackingResult r = RunOnModelPlant(s);
  Print("Case 3 friction mismatch, joint 5 unmeasured, default options", r);
  EXPECT_LT(r.rms_pos, 0.02);
  EXPECT_LT(r.rms_phi_free, 0.15);
  // The tuning EkfOptions recommends for Case 3: more velocity process noise, consistent (NIS/m ≈ 1).
  s.options.process_noise_rate = 1.;
  const TrackingResult r3 = RunOnModelPlant(s);
  Print("Case 3 friction mismatch, joint 5 unmeasured, process_noise_rate = 1", r3);
  EXPECT_LT(r3.rms_pos, 0.02);
  EXPECT_LT(r3.rms_phi_free, 0.1);
  EXPECT_LT(r3.mean_nis_per_dof, 1.3);
}

// With jacobian_every = 1 and the RK4 mean, SnakeEkf::predict is the filter on PropagateEta's transition
// (bit for bit); the Taylor mean differs from RK4's by O(h³).
TEST(SnakeEkf, OneStepPredictionMatchesPropagateEta) {
  const int n = 10;
  const RobotParams rp = Robot(n);
  State x0(n);
  for (int i = 0; i < n + 2; ++i) {
    x0.q(i) = 0.3 * std::sin(1. + 2. * i);
    x0.qd(i) = 0.4 * std::cos(3. + i);
  }
  const Eigen::VectorXd tau = Eigen::VectorXd::LinSpaced(n - 1, -0.2, 0.3);
  EkfOptions o;
  o.jacobian_every = 1;
  o.mean = MeanPropagation::kRk4;
  SnakeEkf ekf(rp, FrictionParams{}, o);
  ekf.reset(x0);
  ekf.predict(tau, 1e-3);
  const DiscreteTransition tr =
      PropagateEta(rp, FrictionParams{}, x0.eta(), tau, 1e-3, 1, TransitionJacobian::kEuler);
  ExtendedKalmanFilter f;
  f.reset(x0.eta(), ekf.InitialCovariance());
  f.predict_second_order(tr.eta, tr.A_bottom, tr.h, ekf.ProcessNoise(tr.B, 1e-3));
  EXPECT_EQ(ekf.eta(), f.x());
  EXPECT_EQ(ekf.covariance(), f.P());

  o.mean = MeanPropagation::kTaylor2;
  SnakeEkf taylor(rp, FrictionParams{}, o);
  taylor.reset(x0);
  taylor.predict(tau, 1e-3);
  EXPECT_EQ(taylor.covariance(), f.P());  // the same A and Q
  // Third order: halving h divides the difference from RK4 by about 8 (≥ 6 allowed).
  double d[2];
  for (const int halve : {0, 1}) {
    const double h = halve ? 5e-4 : 1e-3;
    taylor.reset(x0);
    taylor.predict(tau, h);
    d[halve] = (taylor.eta() -
                PropagateEta(rp, FrictionParams{}, x0.eta(), tau, h, 1, TransitionJacobian::kEuler).eta)
                   .cwiseAbs()
                   .maxCoeff();
  }
  std::cout << "Taylor mean against RK4: " << d[0] << " at h = 1 ms, " << d[1] << " at 0.5 ms\n";
  EXPECT_GT(d[1], 0.);
  EXPECT_GT(d[0] / d[1], 6.);
}

// The one-substep prediction with A kept for `jacobian_every` periods and the Taylor mean (EkfOptions)
// against relinearising every period with the RK4 mean, on the three setups above (same plant run, same
// noise draws, 5 s): the estimation errors may not grow by more than 5 % (+ 0.1 mm / 1 mrad of slack) up to
// the default of 8 periods; 16 is printed for the record.
TEST(SnakeEkf, KeptJacobianAndTaylorMeanKeepTheAccuracy) {
  struct Case {
    const char* what;
    FrictionParams plant;
    int free_joint;
  };
  const Case cases[] = {{"all joints measured", FrictionParams{}, -1},
                        {"joint 5 passive and unmeasured", FrictionParams{}, 4},
                        {"Case 3 friction mismatch, joint 5 unmeasured", FrictionParams::TableII(), 4}};
  for (const Case& c : cases) {
    TrackingSetup s;
    s.seconds = 5.;
    s.plant_friction = c.plant;
    s.free_joint = c.free_joint;
    s.options.jacobian_every = 1;
    s.options.mean = MeanPropagation::kRk4;
    const TrackingResult ref = RunOnModelPlant(s);
    for (const int every : {1, 8, 16}) {
      s.options.jacobian_every = every;
      s.options.mean = MeanPropagation::kTaylor2;
      const TrackingResult r = RunOnModelPlant(s);
      std::cout << c.what << ", jacobian_every " << every << ", taylor2 mean: RMS pos " << 1e3 * r.rms_pos
                << " mm (rk4, every period: " << 1e3 * ref.rms_pos << "), angle " << r.rms_angle << " ("
                << ref.rms_angle << "), free joint " << r.rms_phi_free << " (" << ref.rms_phi_free
                << "), velocity end " << r.vel_err_end << " (" << ref.vel_err_end << "), NIS/m "
                << r.mean_nis_per_dof << " (" << ref.mean_nis_per_dof << ")\n";
      if (every > EkfOptions{}.jacobian_every) continue;  // printed for the record
      EXPECT_LT(r.rms_pos, 1.05 * ref.rms_pos + 1e-4) << c.what << ", every " << every;
      EXPECT_LT(r.rms_angle, 1.05 * ref.rms_angle + 1e-3) << c.what << ", every " << every;
      EXPECT_LT(r.rms_phi_free, 1.05 * ref.rms_phi_free + 1e-3) << c.what << ", every " << every;
      EXPECT_LT(r.vel_err_end, 1.05 * ref.vel_err_end + 1e-3) << c.what << ", every " << every;
    }
  }
}

// The first update after reset only corrects; a lost joint angle shrinks the measurement and leaves that
// angle's variance above the measured ones'; an angle measured 2π away is the same angle.
TEST(SnakeEkf, MeasurementBookkeeping) {
  const int n = 6;
  SnakeEkf ekf(Robot(n), FrictionParams{});
  State x0(n);
  x0.q << 0.1, -0.2, 0.3, 0.1, -0.1, 0.2, 0., 0.05;
  ekf.reset(x0);
  Measurement y;
  y.q = x0.q;
  y.known.sensor_dropped.assign(n - 1, false);
  y.known.sensor_dropped[2] = true;
  y.q(3 + 2) = 1e3;  // garbage in the unmeasured slot must not be read
  y.q(2) += 2. * M_PI;
  const State xhat = ekf.update(0., Eigen::VectorXd::Zero(n - 1), y, x0);
  EXPECT_EQ(ekf.last_update().m, n + 1);
  EXPECT_LT((xhat.q - x0.q).norm(), 1e-12);  // no prediction at the first call, zero innovation
  const Eigen::VectorXd var = ekf.covariance().diagonal();
  EXPECT_GT(var(3 + 2), 1.5 * var(3 + 1));
  EXPECT_LT(var(3 + 1), std::pow(ekf.options().initial_std_angle, 2));
  // A later update predicts over the elapsed time: with the snake at rest and no torque it stays put.
  const State x1 = ekf.update(1e-3, Eigen::VectorXd::Zero(n - 1), y, x0);
  EXPECT_LT((x1.q - x0.q).norm(), 1e-9);
  EXPECT_LT(x1.qd.norm(), 1e-9);
}

TEST(SnakeEkf, FixedSeedGivesIdenticalRuns) {
  TrackingSetup s;
  s.seconds = 0.5;
  const TrackingResult a = RunOnModelPlant(s), b = RunOnModelPlant(s);
  EXPECT_EQ(a.final_eta_hat, b.final_eta_hat);
  s.seed = 2;
  EXPECT_NE(RunOnModelPlant(s).final_eta_hat, a.final_eta_hat);
}

}  // namespace
}  // namespace snakesim

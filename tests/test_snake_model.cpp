// The analytic model (paper eqs. 1-5): H symmetric positive definite, the closed-form H against the
// definition Σ m A_iᵀA_i, h against a Lagrangian finite difference, energy balance and conservation laws.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "sim/model_plant.h"
#include "sim/snake_model.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::Robot;

// Diagnostics of the model that only the tests use.
// Generalised friction force Q_f (so that h = centrifugal − Q_f): h with the friction switched off is the
// centrifugal part alone, the difference is −Q_f.
Eigen::VectorXd ModelQf(const SnakeModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  FrictionParams none;
  none.c_t = none.c_n = none.c_theta = 0.;
  none.mu_t = none.mu_n = 0.;
  return BiasForces<double>(model.robot(), none, q, qd) - model.h(q, qd);
}

// Kinetic energy T = ½ q̇ᵀ H q̇.
double ModelKineticEnergy(const SnakeModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  return 0.5 * qd.dot(model.H(q) * qd);
}

// Σ m p_i × ṗ_i + J θ̇_i about the origin.
double ModelAngularMomentum(const SnakeModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  double L = 0.;
  for (const LinkPose& k : model.links(q, qd))
    L += model.robot().m * (k.p.x() * k.v.y() - k.p.y() * k.v.x()) + model.robot().J * k.omega;
  return L;
}

// Σ m ṗ_i.
Eigen::Vector2d ModelLinearMomentum(const SnakeModel& model, const Eigen::VectorXd& q,
                                    const Eigen::VectorXd& qd) {
  Eigen::Vector2d P = Eigen::Vector2d::Zero();
  for (const LinkPose& k : model.links(q, qd)) P += model.robot().m * k.v;
  return P;
}

State RandomState(int n, std::mt19937& rng, double qd_scale = 1.) {
  std::uniform_real_distribution<double> u(-1., 1.);
  State s(n);
  for (int i = 0; i < n + 2; ++i) {
    s.q(i) = (i < 2 ? 2. : 3.14) * u(rng);
    s.qd(i) = qd_scale * u(rng);
  }
  return s;
}

// Reference: H̄ = Σ m A_iᵀ A_i + J diag(0,0,1..1) built link by link, H = J_qq̄ᵀ H̄ J_qq̄ (model.md).
Eigen::MatrixXd HByDefinition(const RobotParams& rp, const Eigen::VectorXd& q) {
  const int n = rp.n;
  const Eigen::VectorXd th = LinkAngles<double>(q);
  Eigen::MatrixXd Hbar = Eigen::MatrixXd::Zero(n + 2, n + 2);
  for (int i = 0; i < n; ++i) {
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2, n + 2);
    A.leftCols(2).setIdentity();
    for (int k = 0; k <= i; ++k) {
      const Eigen::Vector2d en(-std::sin(th(k)), std::cos(th(k)));
      A.col(2 + k) = (k < i ? -2. * rp.l : -rp.l) * en;
    }
    Hbar += rp.m * A.transpose() * A;
    Hbar(2 + i, 2 + i) += rp.J;
  }
  Eigen::MatrixXd Jq = Eigen::MatrixXd::Zero(n + 2, n + 2);
  Jq.topLeftCorner(2, 2).setIdentity();
  for (int i = 0; i < n; ++i)
    for (int k = 0; k <= i; ++k) Jq(2 + i, 2 + k) = 1.;
  return Jq.transpose() * Hbar * Jq;
}

TEST(SnakeModel, InertiaIsSymmetricPositiveDefinite) {
  std::mt19937 rng(1);
  for (int n : {2, 3, 10, 30}) {
    SnakeModel model(Robot(n), FrictionParams{});
    for (int trial = 0; trial < 20; ++trial) {
      const State s = RandomState(n, rng);
      const Eigen::MatrixXd H = model.H(s.q);
      EXPECT_LT((H - H.transpose()).norm(), 1e-14 * H.norm()) << "n = " << n;
      const double lmin = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(H).eigenvalues().minCoeff();
      EXPECT_GT(lmin, 0.) << "n = " << n;
      EXPECT_LT((H - HByDefinition(model.robot(), s.q)).norm(), 1e-12 * H.norm()) << "n = " << n;
    }
  }
}

// Lagrange: h = Ḣ q̇ − ∂T/∂q − Q_f. Check the centrifugal part of h against finite differences of H.
TEST(SnakeModel, BiasForcesMatchLagrangianFiniteDifferences) {
  std::mt19937 rng(2);
  FrictionParams none;
  none.c_t = none.c_n = none.c_theta = 0.;
  for (int n : {2, 5, 10}) {
    SnakeModel model(Robot(n), none);
    for (int trial = 0; trial < 10; ++trial) {
      const State s = RandomState(n, rng);
      const double eps = 1e-6;
      const int k = n + 2;
      Eigen::MatrixXd Hdot = Eigen::MatrixXd::Zero(k, k);
      Eigen::VectorXd dTdq(k);
      for (int j = 0; j < k; ++j) {
        Eigen::VectorXd qp = s.q, qm = s.q;
        qp(j) += eps;
        qm(j) -= eps;
        const Eigen::MatrixXd dH = (model.H(qp) - model.H(qm)) / (2. * eps);
        Hdot += dH * s.qd(j);
        dTdq(j) = 0.5 * s.qd.dot(dH * s.qd);
      }
      const Eigen::VectorXd expected = Hdot * s.qd - dTdq;
      const Eigen::VectorXd h = model.h(s.q, s.qd);
      EXPECT_LT((h - expected).norm(), 1e-7 * (1. + expected.norm())) << "n = " << n;
    }
  }
}

// The friction part of h: Q_f = J_qq̄ᵀ Σ A_iᵀ F_i must equal the velocity-gradient of the power Σ F_i·ṗ_i
// for viscous friction (Rayleigh dissipation function R = ½ Σ (c_t v_t² + c_n v_n² + c_θ ω²), Q_f = −∂R/∂q̇).
TEST(SnakeModel, ViscousFrictionIsRayleighGradient) {
  std::mt19937 rng(3);
  FrictionParams fp;
  const int n = 6;
  SnakeModel model(Robot(n), fp);
  auto R = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    double r = 0.;
    for (const LinkPose& k : model.links(q, qd)) {
      const Eigen::Vector2d e(std::cos(k.theta), std::sin(k.theta)), en(-e.y(), e.x());
      r += 0.5 * (fp.c_t * std::pow(e.dot(k.v), 2) + fp.c_n * std::pow(en.dot(k.v), 2) +
                  fp.c_theta * k.omega * k.omega);
    }
    return r;
  };
  for (int trial = 0; trial < 10; ++trial) {
    const State s = RandomState(n, rng);
    const Eigen::VectorXd Qf = ModelQf(model, s.q, s.qd);
    for (int j = 0; j < n + 2; ++j) {
      const double eps = 1e-6;
      Eigen::VectorXd p = s.qd, m = s.qd;
      p(j) += eps;
      m(j) -= eps;
      const double dR = (R(s.q, p) - R(s.q, m)) / (2. * eps);
      EXPECT_NEAR(Qf(j), -dR, 1e-7 * (1. + std::abs(dR)));
    }
  }
}

// dT/dt = q̇ᵀ(Eτ + Q_f) along a model-plant trajectory, to integration accuracy: the work is integrated
// with Simpson's rule on the RK4 trajectory, so the mismatch must shrink ~16× when dt halves (O(dt⁴)).
double EnergyBalanceError(double dt, bool coulomb) {
  const int n = 10;
  FrictionParams fp;
  if (coulomb) fp.mu_n = 0.15;
  ModelPlant plant(Robot(n), fp);
  SnakeModel model(Robot(n), fp);
  std::mt19937 rng(4);
  const State s = RandomState(n, rng, 0.3);
  plant.reset(s);
  const double T0 = ModelKineticEnergy(model, s.q, s.qd);
  double work = 0., worst = 0.;
  ActuatorCommand cmd;
  const int steps = static_cast<int>(std::lround(2.0 / dt));
  auto power = [&](const State& x) { return x.qd.dot(model.E() * cmd.tau + ModelQf(model, x.q, x.qd)); };
  for (int k = 0; k < steps; k += 2) {
    // Torque held over each pair of steps so that Simpson's rule sees a smooth integrand.
    cmd.tau = Eigen::VectorXd(n - 1);
    for (int i = 0; i < n - 1; ++i) cmd.tau(i) = 0.05 * std::sin(2. * k * dt - 0.9 * i);
    const State a = plant.state();
    plant.step(cmd, dt);
    const State m = plant.state();
    plant.step(cmd, dt);
    const State b = plant.state();
    work += dt / 3. * (power(a) + 4. * power(m) + power(b));
    worst = std::max(worst, std::abs(ModelKineticEnergy(model, b.q, b.qd) - T0 - work));
  }
  return worst;
}

TEST(SnakeModel, EnergyBalanceUnderTorqueAndFriction) {
  for (bool coulomb : {false, true}) {
    const double e1 = EnergyBalanceError(1e-3, coulomb), e2 = EnergyBalanceError(5e-4, coulomb);
    std::cout << "energy balance " << (coulomb ? "viscous+Coulomb" : "viscous")
              << ": worst |dT - work| over 2 s = " << e1 << " J at dt = 1 ms, " << e2
              << " J at 0.5 ms (ratio " << e1 / e2 << ")\n";
    EXPECT_LT(e1, 1e-6);
    EXPECT_GT(e1 / e2, 8.);  // fourth order: ~16
  }
}

TEST(SnakeModel, NoFrictionNoTorqueConservesEnergyAndMomentum) {
  const int n = 10;
  FrictionParams none;
  none.c_t = none.c_n = none.c_theta = 0.;
  ModelPlant plant(Robot(n), none);
  SnakeModel model(Robot(n), none);
  std::mt19937 rng(5);
  const State s0 = RandomState(n, rng, 0.5);
  plant.reset(s0);
  const double E0 = ModelKineticEnergy(model, s0.q, s0.qd), L0 = ModelAngularMomentum(model, s0.q, s0.qd);
  const Eigen::Vector2d P0 = ModelLinearMomentum(model, s0.q, s0.qd);
  ActuatorCommand cmd;
  cmd.tau = Eigen::VectorXd::Zero(n - 1);
  for (int k = 0; k < 10000; ++k) plant.step(cmd, 1e-3);
  const State s = plant.state();
  const double dE = std::abs(ModelKineticEnergy(model, s.q, s.qd) - E0) / E0;
  const double dL = std::abs(ModelAngularMomentum(model, s.q, s.qd) - L0) / std::abs(L0);
  const double dP = (ModelLinearMomentum(model, s.q, s.qd) - P0).norm() / P0.norm();
  std::cout << "10 s, 1 ms, no friction: relative drift energy " << dE << ", angular momentum " << dL
            << ", linear momentum " << dP << "\n";
  EXPECT_LT(dE, 1e-6);
  EXPECT_LT(dL, 1e-6);
  EXPECT_LT(dP, 1e-6);
}

TEST(SnakeModel, FrictionWithoutTorqueNeverAddsEnergy) {
  const int n = 10;
  FrictionParams fp = FrictionParams::TableII();
  ModelPlant plant(Robot(n), fp);
  SnakeModel model(Robot(n), fp);
  std::mt19937 rng(6);
  plant.reset(RandomState(n, rng, 0.5));
  ActuatorCommand cmd;
  cmd.tau = Eigen::VectorXd::Zero(n - 1);
  double prev = ModelKineticEnergy(model, plant.state().q, plant.state().qd);
  for (int k = 0; k < 3000; ++k) {
    plant.step(cmd, 1e-3);
    const State s = plant.state();
    const double E = ModelKineticEnergy(model, s.q, s.qd);
    ASSERT_LE(E, prev * (1. + 1e-12)) << "step " << k;
    prev = E;
  }
}

TEST(SnakeModel, FAndBMatchForwardDynamics) {
  std::mt19937 rng(7);
  const int n = 7;
  SnakeModel model(Robot(n), FrictionParams{});
  const State s = RandomState(n, rng);
  Eigen::VectorXd tau = Eigen::VectorXd::LinSpaced(n - 1, -0.3, 0.4);
  const Eigen::VectorXd eta = s.eta();
  const Eigen::VectorXd a = model.f(eta) + model.B(eta) * tau;
  const Eigen::VectorXd b = model.eta_dot(eta, tau);
  EXPECT_LT((a - b).norm(), 1e-10 * b.norm());
  // H q̈ + h = E τ
  const Eigen::VectorXd qdd = model.qdd(s.q, s.qd, tau);
  EXPECT_LT((model.H(s.q) * qdd + model.h(s.q, s.qd) - model.E() * tau).norm(), 1e-10);
}

}  // namespace
}  // namespace snakesim

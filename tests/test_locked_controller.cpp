// The cost-descent controller with locked joints (sim/cost_descent_controller.h, docs/model.md eq. L7):
//   - with nothing locked it is the paper's controller bit for bit: the computation as it was written before
//     locks existed (Cholesky of H, r = H⁻¹h + g, CGS2 projection of H_U, τ = [H (I − P_U) r]_A) is repeated
//     here and compared with EXPECT_EQ, with and without a free joint;
//   - with locked joints it is the least-squares solution of the constrained system, τ_A =
//     −B_c†((∂V/∂η)ᵀ + f_c), with B_c = [0; M_c E_A], f_c = [q̇_c; −M_c h] and M_c = H⁻¹ − H⁻¹C(CᵀH⁻¹C)⁻¹CᵀH⁻¹
//     (the Lagrange-multiplier form of eq. L4, built here by brute force with Eigen's decompositions);
//   - the constrained model is the model plant's: M_c (Eτ − h) against a finite difference of a locked
//     ModelPlant step.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "sim/angles.h"
#include "sim/cost_descent_controller.h"
#include "sim/model_plant.h"
#include "sim/serpenoid.h"
#include "sim/small_cholesky.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

State LcState(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1., 1.);
  State s(n);
  for (int i = 0; i < n + 2; ++i) {
    s.q(i) = (i < 2 ? 2. : 1.5) * u(rng);
    s.qd(i) = (i < 2 ? 0.2 : 1.) * u(rng);
  }
  return s;
}

RefSample LcRef(const State& x, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1., 1.);
  RefSample r;
  r.w = x.q.head<3>() + Eigen::Vector3d(0.3 * u(rng), 0.3 * u(rng), 1.2 * u(rng));
  r.wd = Eigen::Vector3d(0.1 * u(rng), 0.1 * u(rng), 0.3 * u(rng));
  return r;
}

// The paper's controller as compute() was written before locked joints (free joints by a mask).
Eigen::VectorXd PaperTorque(const CostDescentController& c, double t, const State& x, const RefSample& ref,
                            const JointMask& failed) {
  const int n = c.model().n(), k = n + 2, nj = n - 1;
  const ControllerGains g = *c.gains();
  const Eigen::VectorXd K_phi = g.K_phi_for(n);
  Eigen::Vector3d e_w = ref.w - x.q.head<3>();
  e_w(2) = WrapAngle(e_w(2));
  const Eigen::Vector3d s = (ref.wd - x.qd.head<3>()) + g.K_w1.cwiseProduct(e_w);
  Eigen::VectorXd dphi;
  SerpenoidRatesInto(g.serpenoid, n, t, SerpenoidRate::kPaperEq14, dphi);
  dphi -= x.qd.tail(nj);
  std::vector<int> U = {0, 1, 2};
  for (int j = 0; j < nj; ++j)
    if (failed[j]) U.push_back(3 + j);
  Eigen::MatrixXd H(k, k);
  Eigen::VectorXd r(k);
  c.model().H_and_h(x.q, x.qd, H, r);
  SmallCholesky chol;
  chol.compute(H);
  chol.solveInPlace(r);
  r.head<3>() += 2. * g.K_w2.cwiseProduct(s);
  r.tail(nj) += 2. * K_phi.cwiseProduct(dphi);
  const int u = static_cast<int>(U.size());
  Eigen::MatrixXd Q(k, u);
  for (int i = 0; i < u; ++i) {
    auto qi = Q.col(i);
    qi = H.col(U[i]);
    for (int pass = 0; pass < 2; ++pass)
      for (int j = 0; j < i; ++j) qi -= Q.col(j).dot(qi) * Q.col(j);
    qi /= qi.norm();
  }
  for (int i = 0; i < u; ++i) r -= Q.col(i).dot(r) * Q.col(i);
  const Eigen::VectorXd full = H * r;
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(nj);
  for (int j = 0; j < nj; ++j)
    if (!failed[j]) tau(j) = std::clamp(full(3 + j), -g.torque_limit, g.torque_limit);
  return tau;
}

TEST(LockedController, NothingLockedIsThePaperControllerBitForBit) {
  std::mt19937 rng(11);
  const int n = 10;
  CostDescentController ctl(test::Robot(n), FrictionParams{});
  for (int trial = 0; trial < 20; ++trial) {
    const State x = LcState(n, rng);
    const RefSample ref = LcRef(x, rng);
    const double t = 0.37 * trial;
    JointMask failed(n - 1, false);
    if (trial % 2) failed[trial % (n - 1)] = true;
    const Eigen::VectorXd want = PaperTorque(ctl, t, x, ref, failed);
    KnownFaults known = KnownFaults::FreeJoints(failed);  // sized, with every lock false
    const Eigen::VectorXd got = ctl.compute(t, x, ref, known).tau;
    for (int j = 0; j < n - 1; ++j) EXPECT_EQ(got(j), want(j)) << "trial " << trial << ", joint " << j + 1;
    if (!(trial % 2)) {
      const Eigen::VectorXd empty = ctl.compute(t, x, ref, KnownFaults{}).tau;  // empty masks: none
      for (int j = 0; j < n - 1; ++j) EXPECT_EQ(empty(j), want(j));
    }
  }
}

// M_c = H⁻¹ − H⁻¹C(CᵀH⁻¹C)⁻¹CᵀH⁻¹ for the locked coordinates C (columns of the identity).
Eigen::MatrixXd ConstrainedInverse(const Eigen::MatrixXd& H, const std::vector<int>& locked_coords) {
  const int k = static_cast<int>(H.rows());
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(k, static_cast<int>(locked_coords.size()));
  for (std::size_t c = 0; c < locked_coords.size(); ++c) C(locked_coords[c], static_cast<int>(c)) = 1.;
  const Eigen::MatrixXd Hi = H.inverse();
  return Hi - Hi * C * (C.transpose() * Hi * C).inverse() * C.transpose() * Hi;
}

TEST(LockedController, IsTheConstrainedLeastSquaresSolution) {
  std::mt19937 rng(12);
  for (int n : {4, 10, 14}) {
    const int k = n + 2, nj = n - 1;
    const SnakeModel model(test::Robot(n), FrictionParams{});
    CostDescentController ctl(test::Robot(n), FrictionParams{});
    const std::vector<std::vector<int>> lock_sets = {{1}, {0, nj - 1}, {nj / 2}};
    for (const std::vector<int>& locks : lock_sets) {
      for (int trial = 0; trial < 6; ++trial) {
        const State x = LcState(n, rng);
        const RefSample ref = LcRef(x, rng);
        const double t = 1.1 * trial;
        KnownFaults known;
        known.clear(nj);
        std::vector<int> coords;
        for (int j : locks) {
          known.locked[j] = true;
          known.lock_angle(j) = x.q(3 + j) + 0.2;  // the model's lock angle, not the estimate's
          coords.push_back(3 + j);
        }
        if (trial % 2 && nj > 3) known.free[nj - 2 - (locks.front() == nj - 2)] = true;
        // The constrained state and model.
        State xc = x;
        for (int j : locks) xc.q(3 + j) = known.lock_angle(j), xc.qd(3 + j) = 0.;
        const Eigen::MatrixXd H = model.H(xc.q);
        const Eigen::VectorXd h = model.h(xc.q, xc.qd);
        const Eigen::MatrixXd Mc = ConstrainedInverse(H, coords);
        std::vector<int> A;
        for (int j = 0; j < nj; ++j)
          if (known.actuated(j)) A.push_back(j);
        Eigen::MatrixXd Bc = Eigen::MatrixXd::Zero(2 * k, static_cast<int>(A.size()));
        for (std::size_t c = 0; c < A.size(); ++c) Bc.col(static_cast<int>(c)).tail(k) = Mc.col(3 + A[c]);
        Eigen::VectorXd fc(2 * k);
        fc << xc.qd, -Mc * h;
        const Eigen::VectorXd rhs = ctl.cost_gradient(t, xc, ref) + fc;
        const Eigen::VectorXd tau_A = -Bc.completeOrthogonalDecomposition().solve(rhs);
        Eigen::VectorXd want = Eigen::VectorXd::Zero(nj);
        for (std::size_t c = 0; c < A.size(); ++c) want(A[c]) = tau_A(static_cast<int>(c));

        const Eigen::VectorXd got = ctl.compute(t, x, ref, known).tau;
        EXPECT_LT((got - want).norm(), 1e-9 * (1. + want.norm())) << "n = " << n << ", trial " << trial;
        for (int j : locks) EXPECT_EQ(got(j), 0.) << "locked joint " << j + 1;
      }
    }
  }
}

// The controller's constrained model is the plant's: q̈ = M_c (Eτ − h) against (q̇(dt) − q̇(0)) / dt of a
// locked ModelPlant step (first order in dt), and q̈_L = 0 exactly.
TEST(LockedController, ConstrainedModelIsThePlantsAcceleration) {
  std::mt19937 rng(13);
  const int n = 10, nj = n - 1;
  const RobotParams rp = test::Robot(n);
  const SnakeModel model(rp, FrictionParams{});
  for (int trial = 0; trial < 4; ++trial) {
    State x = LcState(n, rng);
    const int j = 2 + trial;
    x.qd(3 + j) = 0.;
    JointConditions c;
    c.clear(nj);
    c.locked[j] = true;
    c.lock_angle(j) = x.q(3 + j);
    ModelPlant plant(rp, FrictionParams{});
    plant.set_joint_conditions(c);
    plant.reset(x);
    ActuatorCommand cmd;
    cmd.tau = Eigen::VectorXd::LinSpaced(nj, -0.02, 0.03);
    const Eigen::VectorXd qdd =
        ConstrainedInverse(model.H(x.q), {3 + j}) * (model.E() * cmd.tau - model.h(x.q, x.qd));
    double prev = 0.;
    for (double dt : {1e-5, 1e-6}) {
      plant.reset(x);
      plant.step(cmd, dt);
      const Eigen::VectorXd fd = (plant.state().qd - x.qd) / dt;
      EXPECT_EQ(fd(3 + j), 0.);
      const double err = (fd - qdd).norm() / qdd.norm();
      if (prev > 0.) {
        EXPECT_LT(err, 0.2 * prev) << "first order in dt";
      }
      EXPECT_LT(err, 1e-3) << "trial " << trial << ", dt " << dt;
      prev = err;
    }
  }
}

}  // namespace
}  // namespace snakesim

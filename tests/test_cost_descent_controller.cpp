// The cost-descent controller (paper eqs. 7-9, 13-15) against independent computations:
//   τ against −B̃†((∂V/∂η)ᵀ + f) with B from SnakeModel::B and a complete-orthogonal-decomposition
//   pseudo-inverse; ∂V/∂η against central differences of V; V̇ of eq. 8 (+ ∂V/∂t of a moving reference)
//   against the central difference of V along a model step.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <random>

#include "sim/angles.h"
#include "sim/cost_descent_controller.h"
#include "sim/model_plant.h"
#include "sim/references.h"
#include "sim/serpenoid.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::Robot;

State RandomControlState(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1., 1.);
  State s(n);
  for (int i = 0; i < n + 2; ++i) {
    s.q(i) = (i < 2 ? 2. : 1.5) * u(rng);
    s.qd(i) = (i < 2 ? 0.2 : 1.) * u(rng);
  }
  return s;
}

RefSample RandomRef(const State& x, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1., 1.);
  RefSample r;
  r.w = x.q.head<3>() + Eigen::Vector3d(0.3 * u(rng), 0.3 * u(rng), 1.2 * u(rng));  // |e_θ| < π: no wrap jump
  r.wd = Eigen::Vector3d(0.1 * u(rng), 0.1 * u(rng), 0.3 * u(rng));
  return r;
}

// (∂V/∂η)ᵀ written out from eq. 9, independently of the controller.
Eigen::VectorXd GradientByHand(const ControllerGains& g, int n, double t, const State& x,
                               const RefSample& r) {
  const int k = n + 2;
  Eigen::Vector3d e = r.w - x.q.head<3>();
  e(2) = WrapAngle(e(2));
  const Eigen::Vector3d s = (r.wd - x.qd.head<3>()) + g.K_w1.asDiagonal() * e;
  Eigen::VectorXd d;
  SerpenoidRatesInto(g.serpenoid, n, t, SerpenoidRate::kPaperEq14, d);
  d -= x.qd.tail(n - 1);
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(2 * k);
  grad.head<3>() = -2. * (g.K_w1.asDiagonal() * (g.K_w2.asDiagonal() * s));
  grad.segment<3>(k) = -2. * (g.K_w2.asDiagonal() * s);
  grad.tail(n - 1) = -2. * (g.K_phi_for(n).asDiagonal() * d);
  return grad;
}

// B̃: B without the columns of failed joints (paper eq. 12).
Eigen::MatrixXd RemoveColumns(const Eigen::MatrixXd& B, const JointMask& failed) {
  Eigen::MatrixXd out(B.rows(), B.cols() - CountFailed(failed));
  for (int j = 0, c = 0; j < B.cols(); ++j)
    if (!failed[j]) out.col(c++) = B.col(j);
  return out;
}

TEST(CostDescentController, TorqueIsThePseudoInverseSolution) {
  std::mt19937 rng(7);
  for (int n : {3, 10, 14}) {
    const SnakeModel model(Robot(n), FrictionParams{});
    CostDescentController ctl(Robot(n), FrictionParams{});
    std::vector<JointMask> masks = {JointMask(n - 1, false)};
    JointMask j5(n - 1, false);
    j5[std::min(4, n - 2)] = true;
    masks.push_back(j5);
    JointMask two(n - 1, false);
    two.front() = two.back() = true;
    if (n > 3) masks.push_back(two);
    for (const JointMask& failed : masks) {
      for (int trial = 0; trial < 10; ++trial) {
        const State x = RandomControlState(n, rng);
        const RefSample ref = RandomRef(x, rng);
        const double t = 10. * std::uniform_real_distribution<double>(0., 1.)(rng);
        const Eigen::VectorXd eta = x.eta();
        const Eigen::MatrixXd Bt = RemoveColumns(model.B(eta), failed);
        const Eigen::VectorXd rhs = GradientByHand(*ctl.gains(), n, t, x, ref) + model.f(eta);
        // τ̃ = −B̃†((∂V/∂η)ᵀ + f)  (paper eqs. 7, 13)
        const Eigen::VectorXd tau_t = -Bt.completeOrthogonalDecomposition().pseudoInverse() * rhs;
        Eigen::VectorXd expected = Eigen::VectorXd::Zero(n - 1);
        for (int j = 0, c = 0; j < n - 1; ++j)
          if (!failed[j]) expected(j) = tau_t(c++);

        const ControlOutput u = ctl.compute(t, x, ref, KnownFaults::FreeJoints(failed));
        EXPECT_LT((u.tau - expected).norm(), 1e-9 * (1. + expected.norm()))
            << "n = " << n << ", trial " << trial;
        for (int j = 0; j < n - 1; ++j)
          if (failed[j]) {
            EXPECT_EQ(u.tau(j), 0.) << "failed joint " << j + 1 << " must get exactly 0";
          }
        EXPECT_NEAR(u.V, ctl.cost(t, x, ref), 1e-12 * u.V);
      }
    }
  }
}

TEST(CostDescentController, GradientMatchesCentralDifferences) {
  std::mt19937 rng(3);
  const int n = 10;
  CostDescentController ctl(Robot(n), FrictionParams{});
  for (int trial = 0; trial < 5; ++trial) {
    const State x = RandomControlState(n, rng);
    const RefSample ref = RandomRef(x, rng);
    const double t = 3.7 * trial;
    const Eigen::VectorXd g = ctl.cost_gradient(t, x, ref);
    EXPECT_LT((g - GradientByHand(*ctl.gains(), n, t, x, ref)).norm(), 1e-12 * g.norm());
    const Eigen::VectorXd eta = x.eta();
    const double h = 1e-6;
    for (int i = 0; i < eta.size(); ++i) {
      Eigen::VectorXd ep = eta, em = eta;
      ep(i) += h;
      em(i) -= h;
      const double fd =
          (ctl.cost(t, State::FromEta(ep), ref) - ctl.cost(t, State::FromEta(em), ref)) / (2. * h);
      // V is quadratic in η (up to the wrap), so central differences are exact to rounding: 1e-16 V / h.
      EXPECT_NEAR(g(i), fd, 1e-7 * (1. + std::abs(g(i)))) << "component " << i;
    }
  }
}

// V̇ of paper eq. 8, −(∂V/∂η) B B† (∂V/∂η)ᵀ + (∂V/∂η)(I − B B†) f, with B̃ for failed joints.
double VdotEq8(const SnakeModel& model, const Eigen::VectorXd& grad, const Eigen::VectorXd& eta,
               const JointMask& failed) {
  const Eigen::MatrixXd B = RemoveColumns(model.B(eta), failed);
  const Eigen::MatrixXd P = B * B.completeOrthogonalDecomposition().pseudoInverse();
  const Eigen::VectorXd f = model.f(eta);
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(eta.size(), eta.size());
  return -grad.dot(P * grad) + grad.dot((I - P) * f);
}

// η(±h) from η under the held torque τ: one RK4 step of the controller's own model.
Eigen::VectorXd ModelStep(const RobotParams& rp, const FrictionParams& fp, const State& x,
                          const Eigen::VectorXd& tau, double h) {
  ModelPlant plant(rp, fp);
  plant.reset(x);
  ActuatorCommand cmd;
  cmd.tau = tau;
  plant.step(cmd, h);
  return plant.state().eta();
}

TEST(CostDescentController, VdotOfEq8MatchesFiniteDifferenceWithHeldReference) {
  std::mt19937 rng(11);
  const int n = 10;
  const RobotParams rp = Robot(n);
  const FrictionParams fp;
  CostDescentController ctl(rp, fp);
  JointMask none(n - 1, false), j5(n - 1, false);
  j5[4] = true;
  for (const JointMask& failed : {none, j5}) {
    for (int trial = 0; trial < 5; ++trial) {
      const State x = RandomControlState(n, rng);
      const RefSample ref = RandomRef(x, rng);
      const double t = 1.3 * trial;
      const Eigen::VectorXd tau = ctl.compute(t, x, ref, KnownFaults::FreeJoints(failed)).tau;
      const Eigen::VectorXd grad = ctl.cost_gradient(t, x, ref);
      const double predicted = VdotEq8(ctl.model(), grad, x.eta(), failed);
      // With wʳ, ẇʳ and t (so φ̇ʳ) held, V depends on η only and eq. 8 is its exact derivative.
      const double h = 1e-5;
      const double vp = ctl.cost(t, State::FromEta(ModelStep(rp, fp, x, tau, h)), ref);
      const double vm = ctl.cost(t, State::FromEta(ModelStep(rp, fp, x, tau, -h)), ref);
      const double fd = (vp - vm) / (2. * h);
      EXPECT_NEAR(predicted, fd, 1e-6 * (std::abs(predicted) + grad.norm())) << "trial " << trial;
    }
  }
}

TEST(CostDescentController, VdotOfEq8PlusReferenceTermMatchesFiniteDifferenceAlongSine) {
  std::mt19937 rng(5);
  const int n = 10;
  const RobotParams rp = Robot(n);
  const FrictionParams fp;
  CostDescentController ctl(rp, fp);
  const ControllerGains g = *ctl.gains();
  const double vx = 0.05;
  SineReference sine(Eigen::Vector2d(0.3, -0.2), vx);
  for (int trial = 0; trial < 5; ++trial) {
    const double t = 7. + 11. * trial;
    const RefSample ref = sine.sample(t);
    State x = RandomControlState(n, rng);
    x.q.head<3>() = ref.w + Eigen::Vector3d(0.1, -0.05, 0.3);
    const JointMask none(n - 1, false);
    const Eigen::VectorXd tau = ctl.compute(t, x, ref, KnownFaults::FreeJoints(none)).tau;
    const Eigen::VectorXd grad = ctl.cost_gradient(t, x, ref);
    // ∂V/∂t = 2 sᵀK_w2 (ẅʳ + K_w1 ẇʳ) + 2 δᵀK_φ φ̈ʳ, with eq. 17's second derivative and eq. 14's derivative.
    const double a = 2. * vx * t, c = std::cos(a), s = std::sin(a);
    const double N = 1.2 * vx * s, D = 1. + 0.36 * c * c, Nd = 2.4 * vx * vx * c, Dd = -1.44 * vx * c * s;
    const Eigen::Vector3d wdd(0., -2.4 * vx * vx * s, (Nd * D - N * Dd) / (D * D));
    Eigen::Vector3d e = ref.w - x.q.head<3>();
    e(2) = WrapAngle(e(2));
    const Eigen::Vector3d sv = (ref.wd - x.qd.head<3>()) + g.K_w1.cwiseProduct(e);
    const SerpenoidParams& sp = g.serpenoid;
    const double k = 2. * M_PI * sp.T / n;
    Eigen::VectorXd phidd(n - 1);
    for (int i = 1; i < n; ++i) phidd(i - 1) = -k * sp.alpha * sp.v * sp.v * std::sin(sp.v * t - k * i);
    Eigen::VectorXd delta;
    SerpenoidRatesInto(sp, n, t, SerpenoidRate::kPaperEq14, delta);
    delta -= x.qd.tail(n - 1);
    const double dVdt = 2. * sv.dot(g.K_w2.cwiseProduct(wdd + g.K_w1.cwiseProduct(ref.wd))) +
                        2. * delta.dot(g.K_phi_for(n).cwiseProduct(phidd));
    const double predicted = VdotEq8(ctl.model(), grad, x.eta(), none) + dVdt;

    const double h = 1e-5;
    const double vp = ctl.cost(t + h, State::FromEta(ModelStep(rp, fp, x, tau, h)), sine.sample(t + h));
    const double vm = ctl.cost(t - h, State::FromEta(ModelStep(rp, fp, x, tau, -h)), sine.sample(t - h));
    const double fd = (vp - vm) / (2. * h);
    EXPECT_NEAR(predicted, fd, 1e-6 * (std::abs(predicted) + grad.norm())) << "t = " << t;
    // Leaving ∂V/∂t out would be a visible error: the comparison is far sharper than the reference term.
    EXPECT_GT(std::abs(dVdt), 1e3 * std::abs(predicted - fd)) << "t = " << t;
  }
}

TEST(CostDescentController, HeadingErrorIsWrapped) {
  std::mt19937 rng(2);
  const int n = 10;
  CostDescentController ctl(Robot(n), FrictionParams{});
  const State x = RandomControlState(n, rng);
  RefSample ref = RandomRef(x, rng);
  const JointMask none(n - 1, false);
  const ControlOutput u0 = ctl.compute(1., x, ref, KnownFaults::FreeJoints(none));
  ref.w(2) += 6. * M_PI;  // the same heading, three turns on
  const ControlOutput u1 = ctl.compute(1., x, ref, KnownFaults::FreeJoints(none));
  EXPECT_NEAR(u0.V, u1.V, 1e-9 * u0.V);
  EXPECT_LT((u0.tau - u1.tau).norm(), 1e-9 * u0.tau.norm());
}

TEST(CostDescentController, TorqueLimitClampsEachJoint) {
  std::mt19937 rng(4);
  const int n = 10;
  ControllerGains g;
  CostDescentController free_ctl(Robot(n), FrictionParams{}, g);
  g.torque_limit = 0.05;
  CostDescentController capped(Robot(n), FrictionParams{}, g);
  const State x = RandomControlState(n, rng);
  const RefSample ref = RandomRef(x, rng);
  const JointMask none(n - 1, false);
  const Eigen::VectorXd t0 = free_ctl.compute(0.5, x, ref, KnownFaults::FreeJoints(none)).tau;
  const Eigen::VectorXd t1 = capped.compute(0.5, x, ref, KnownFaults::FreeJoints(none)).tau;
  ASSERT_GT(t0.cwiseAbs().maxCoeff(), 0.05);
  for (int j = 0; j < n - 1; ++j) EXPECT_EQ(t1(j), std::clamp(t0(j), -0.05, 0.05));
  EXPECT_EQ(capped.gains()->torque_limit, 0.05);
}

}  // namespace
}  // namespace snakesim

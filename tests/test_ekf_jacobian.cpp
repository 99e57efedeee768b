// The snake's Jacobians for the EKF (sim/ekf_jacobian.h), analytic and AutoDiff, against each other and
// against central finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "sim/ekf_jacobian.h"
#include "sim/snake_model.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::RandomVector;
using test::Robot;

Eigen::VectorXd RandomEta(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1., 1.);
  const int k = n + 2;
  Eigen::VectorXd eta(2 * k);
  for (int i = 0; i < k; ++i) {
    eta(i) = (i < 2 ? 2. : 1.5) * u(rng);
    eta(k + i) = (i < 2 ? 0.2 : 1.) * u(rng);
  }
  return eta;
}

// Central differences of g: Rᴺ → Rᴹ at x with step eps.
template <typename G>
Eigen::MatrixXd CentralDifferences(const G& g, const Eigen::VectorXd& x, double eps) {
  const Eigen::VectorXd g0 = g(x);
  Eigen::MatrixXd D(g0.size(), x.size());
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    Eigen::VectorXd p = x, m = x;
    p(j) += eps;
    m(j) -= eps;
    D.col(j) = (g(p) - g(m)) / (2. * eps);
  }
  return D;
}

TEST(EkfJacobian, InertiaTimesEqualsHTimesVector) {
  std::mt19937 rng(20);
  for (int n : {2, 3, 10, 20}) {
    const Eigen::VectorXd eta = RandomEta(n, rng), a = RandomVector(n + 2, rng);
    const Eigen::VectorXd q = eta.head(n + 2);
    const Eigen::VectorXd Ha = InertiaMatrix<double>(Robot(n), q) * a;
    EXPECT_LT((InertiaTimes<double>(Robot(n), q, a) - Ha).norm(), 1e-13 * (1. + Ha.norm())) << "n = " << n;
  }
}

// ∂η̇/∂η (automatic differentiation) against central differences of η̇ = f + Bτ. Truncation error of the
// central difference is O(ε² |η̇'''|): with Coulomb friction the regularised sign has curvature scale
// v_reg = 5 mm/s, so its step is smaller.
TEST(EkfJacobian, EtaDotJacobianMatchesFiniteDifferences) {
  struct Case {
    int n;
    double mu_n;
    double eps;
  };
  std::mt19937 rng(21);
  for (const Case c : {Case{3, 0., 1e-5}, Case{10, 0., 1e-5}, Case{3, 0.15, 1e-7}, Case{10, 0.15, 1e-7}}) {
    FrictionParams fp;
    fp.mu_n = c.mu_n;
    const RobotParams rp = Robot(c.n);
    const SnakeModel model(rp, fp);
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd eta = RandomEta(c.n, rng);
      const Eigen::VectorXd tau = 0.3 * RandomVector(c.n - 1, rng);
      const Eigen::MatrixXd A = JacobianOfEtaDot(rp, fp, eta, tau);
      const Eigen::MatrixXd A_ad = JacobianOfEtaDot(rp, fp, eta, tau, JacobianMethod::kAutoDiff);
      EXPECT_LT((A - A_ad).cwiseAbs().maxCoeff(), 1e-10 * (1. + A_ad.cwiseAbs().maxCoeff()))
          << "analytic vs AutoDiff, n = " << c.n << " mu_n = " << c.mu_n;
      const Eigen::MatrixXd D =
          CentralDifferences([&](const Eigen::VectorXd& x) { return model.eta_dot(x, tau); }, eta, c.eps);
      // Round-off ~ 1e-16 |η̇| / ε, truncation ~ ε² × scale; tolerance relative to the Jacobian's size.
      const double tol = (c.mu_n > 0. ? 1e-5 : 1e-7) * (1. + D.cwiseAbs().maxCoeff());
      EXPECT_LT((A - D).cwiseAbs().maxCoeff(), tol) << "n = " << c.n << " mu_n = " << c.mu_n;
      // The eta_dot part of the linearisation is the model's.
      const EtaDotLinearisation lin = LineariseEtaDot(rp, fp, eta, tau, true);
      EXPECT_LT((lin.eta_dot - model.eta_dot(eta, tau)).norm(), 1e-12 * (1. + lin.eta_dot.norm()));
      EXPECT_LT((lin.B - model.B(eta)).norm(), 1e-12 * (1. + lin.B.norm()));
    }
  }
}

// F of the discrete transition: kRk4 is the exact derivative of the RK4 map (checked by differences of the
// map itself); kEuler = I + h A differs from it by O(h²).
TEST(EkfJacobian, TransitionJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(22);
  for (int n : {3, 10}) {
    FrictionParams fp;
    if (n == 10) fp.mu_n = 0.15;
    // As above: the regularised Coulomb sign needs a smaller step and a looser tolerance.
    const double eps = fp.mu_n > 0. ? 1e-7 : 1e-6, tol = fp.mu_n > 0. ? 1e-5 : 1e-7;
    const RobotParams rp = Robot(n);
    for (const int substeps : {1, 3}) {
      const double T_c = 1e-3 * substeps;
      const Eigen::VectorXd eta = RandomEta(n, rng), tau = 0.3 * RandomVector(n - 1, rng);
      const DiscreteTransition rk = PropagateEta(rp, fp, eta, tau, T_c, substeps, TransitionJacobian::kRk4);
      const DiscreteTransition eu = PropagateEta(rp, fp, eta, tau, T_c, substeps, TransitionJacobian::kEuler);
      EXPECT_LT((rk.eta - eu.eta).norm(), 1e-15 * (1. + rk.eta.norm()));  // same mean
      const Eigen::MatrixXd D = CentralDifferences(
          [&](const Eigen::VectorXd& x) {
            return PropagateEta(rp, fp, x, tau, T_c, substeps, TransitionJacobian::kEuler).eta;
          },
          eta, eps);
      const double err_rk = (rk.F - D).cwiseAbs().maxCoeff();
      const double err_eu = (eu.F - D).cwiseAbs().maxCoeff();
      const double A_norm = JacobianOfEtaDot(rp, fp, eta, tau).cwiseAbs().maxCoeff();
      std::cout << "n = " << n << ", T_c = " << T_c << " s: |F_rk4 - FD| = " << err_rk
                << ", |F_euler - FD| = " << err_eu << " (|A| = " << A_norm << ")\n";
      EXPECT_LT(err_rk, tol);
      const double h = T_c / substeps;
      EXPECT_LT(err_eu, substeps * h * h * A_norm * A_norm);
    }
  }
}

}  // namespace
}  // namespace snakesim

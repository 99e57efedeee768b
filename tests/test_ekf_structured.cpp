// The structured forms used for speed (issue 7) against the dense ones they replace:
//   ExtendedKalmanFilter::predict_second_order (F = I + h A, A = [0 I; A_b]) against predict with F formed;
//   PropagateEta's A_bottom and h against its F (kEuler, one substep);
//   SnakeEkf::ProcessNoise against σ_τ² G Gᵀ with G = [½T² M; T M] formed.
#include <gtest/gtest.h>

#include <random>

#include "sim/ekf.h"
#include "sim/ekf_core.h"
#include "sim/ekf_jacobian.h"

namespace snakesim {
namespace {

Eigen::MatrixXd UniformMatrix(int r, int c, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1., 1.);
  Eigen::MatrixXd M(r, c);
  for (int j = 0; j < c; ++j)
    for (int i = 0; i < r; ++i) M(i, j) = u(rng);
  return M;
}

TEST(EkfStructured, SecondOrderPredictEqualsDensePredict) {
  std::mt19937 rng(11);
  for (int k : {3, 7, 12, 22}) {
    const int N = 2 * k;
    const Eigen::MatrixXd G = UniformMatrix(N, N, rng);
    const Eigen::MatrixXd P0 = G * G.transpose() + Eigen::MatrixXd::Identity(N, N);
    const Eigen::MatrixXd Gq = UniformMatrix(N, N, rng);
    const Eigen::MatrixXd Q = 1e-3 * Gq * Gq.transpose();
    Eigen::MatrixXd A_b = 50. * UniformMatrix(k, N, rng);
    if (k >= 7) A_b.leftCols(2).setZero();  // as the snake's: q̈ does not depend on x_h, y_h
    const Eigen::VectorXd x0 = UniformMatrix(N, 1, rng), x1 = UniformMatrix(N, 1, rng);
    for (double h : {1e-3, 1e-2}) {
      Eigen::MatrixXd F = Eigen::MatrixXd::Identity(N, N);
      F.topRightCorner(k, k) += h * Eigen::MatrixXd::Identity(k, k);
      F.bottomRows(k) += h * A_b;
      ExtendedKalmanFilter dense, structured;
      dense.reset(x0, P0);
      structured.reset(x0, P0);
      dense.predict(x1, F, Q);
      structured.predict_second_order(x1, A_b, h, Q);
      EXPECT_LT((structured.P() - dense.P()).norm(), 1e-13 * dense.P().norm())
          << "k = " << k << ", h = " << h;
      EXPECT_EQ(structured.x(), dense.x());
      EXPECT_EQ(structured.P(), structured.P().transpose());
    }
  }
}

TEST(EkfStructured, TransitionCarriesTheBlocksOfItsJacobian) {
  std::mt19937 rng(12);
  RobotParams rp;
  rp.n = 8;
  const int k = rp.n + 2;
  const Eigen::VectorXd eta = 0.5 * UniformMatrix(2 * k, 1, rng);
  const Eigen::VectorXd tau = 0.1 * UniformMatrix(rp.n - 1, 1, rng);
  const DiscreteTransition one =
      PropagateEta(rp, FrictionParams{}, eta, tau, 1e-3, 1, TransitionJacobian::kEuler);
  ASSERT_EQ(one.A_bottom.rows(), k);
  ASSERT_EQ(one.A_bottom.cols(), 2 * k);
  Eigen::MatrixXd F = Eigen::MatrixXd::Identity(2 * k, 2 * k);
  F.topRightCorner(k, k) += one.h * Eigen::MatrixXd::Identity(k, k);
  F.bottomRows(k) += one.h * one.A_bottom;
  EXPECT_LT((F - one.F).cwiseAbs().maxCoeff(), 1e-15);
  // Several substeps or the RK4 Jacobian: F is a product, no blocks.
  EXPECT_EQ(PropagateEta(rp, FrictionParams{}, eta, tau, 2e-3, 2, TransitionJacobian::kEuler).A_bottom.size(),
            0);
  EXPECT_EQ(PropagateEta(rp, FrictionParams{}, eta, tau, 1e-3, 1, TransitionJacobian::kRk4).A_bottom.size(),
            0);
}

TEST(EkfStructured, ProcessNoiseEqualsFormedG) {
  std::mt19937 rng(13);
  RobotParams rp;
  rp.n = 10;
  const int k = rp.n + 2;
  EkfOptions o;
  o.sigma_tau = 0.3;  // large enough that the G Gᵀ term is not lost beside the diagonal
  const SnakeEkf ekf(rp, FrictionParams{}, o);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(2 * k, rp.n - 1);
  B.bottomRows(k) = UniformMatrix(k, rp.n - 1, rng);
  const double T = 1e-3;
  Eigen::MatrixXd G(2 * k, rp.n - 1);
  G.topRows(k) = 0.5 * T * T * B.bottomRows(k);
  G.bottomRows(k) = T * B.bottomRows(k);
  Eigen::MatrixXd expected = o.sigma_tau * o.sigma_tau * G * G.transpose();
  Eigen::VectorXd d(2 * k);
  d << Eigen::VectorXd::Constant(2, o.process_noise_pos * o.process_noise_pos),
      Eigen::VectorXd::Constant(k - 2, o.process_noise_angle * o.process_noise_angle),
      Eigen::VectorXd::Constant(2, o.process_noise_vel * o.process_noise_vel),
      Eigen::VectorXd::Constant(k - 2, o.process_noise_rate * o.process_noise_rate);
  expected.diagonal() += T * d;
  const Eigen::MatrixXd Q = ekf.ProcessNoise(B, T);
  EXPECT_LT((Q - expected).norm(), 1e-14 * expected.norm());
  const Eigen::MatrixXd GGt = o.sigma_tau * o.sigma_tau * G * G.transpose();
  EXPECT_LT((Q - expected).cwiseAbs().maxCoeff(), 1e-12 * GGt.cwiseAbs().maxCoeff());
}

}  // namespace
}  // namespace snakesim

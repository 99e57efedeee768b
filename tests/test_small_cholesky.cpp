// SmallCholesky (sim/small_cholesky.h) against Eigen's LLT: factor and solutions on random SPD matrices of
// the sizes the loop uses (k = n + 2 for n = 2..100, and S, P of the EKF), and refusal of matrices that are
// not positive definite.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <limits>
#include <random>

#include "sim/small_cholesky.h"

namespace snakesim {
namespace {

Eigen::MatrixXd SpdWithCondition(int k, std::mt19937& rng, double cond) {
  std::uniform_real_distribution<double> u(-1., 1.);
  Eigen::MatrixXd M(k, k);
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < k; ++i) M(i, j) = u(rng);
  // Q D Qᵀ with eigenvalues from 1 to cond.
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(M);
  const Eigen::MatrixXd Q = qr.householderQ();
  Eigen::VectorXd d(k);
  for (int i = 0; i < k; ++i) d(i) = std::pow(cond, k > 1 ? double(i) / (k - 1) : 0.);
  return Q * d.asDiagonal() * Q.transpose();
}

TEST(SmallCholesky, MatchesEigenLltOnRandomSpdMatrices) {
  std::mt19937 rng(3);
  for (int k : {1, 2, 3, 4, 7, 12, 13, 22, 24, 44, 52, 102, 204}) {
    for (double cond : {1., 1e4, 1e8}) {
      const Eigen::MatrixXd A = SpdWithCondition(k, rng, cond);
      SmallCholesky c;
      ASSERT_TRUE(c.compute(A)) << "k = " << k;
      const Eigen::LLT<Eigen::MatrixXd> ref(A);
      const Eigen::MatrixXd L = c.matrixL().triangularView<Eigen::Lower>();
      const Eigen::MatrixXd Lref = ref.matrixL();
      EXPECT_LT((L - Lref).norm(), 1e-12 * cond * Lref.norm()) << "k = " << k << ", cond " << cond;
      Eigen::MatrixXd B = Eigen::MatrixXd::Random(k, 3);
      const Eigen::MatrixXd X = ref.solve(B);
      c.solveInPlace(B);
      EXPECT_LT((B - X).norm(), 1e-12 * cond * (1. + X.norm())) << "k = " << k << ", cond " << cond;
      Eigen::VectorXd b = Eigen::VectorXd::Random(k);
      const Eigen::VectorXd x = ref.solve(b);
      c.solveInPlace(b);
      EXPECT_LT((b - x).norm(), 1e-12 * cond * (1. + x.norm())) << "k = " << k;
    }
  }
}

TEST(SmallCholesky, RefusesMatricesThatAreNotPositiveDefinite) {
  std::mt19937 rng(5);
  Eigen::MatrixXd A = SpdWithCondition(12, rng, 10.);
  A(5, 5) = -1.;
  SmallCholesky c;
  EXPECT_FALSE(c.compute(A));
  EXPECT_FALSE(c.ok());
  Eigen::MatrixXd B = Eigen::MatrixXd::Identity(3, 3);
  B(0, 1) = B(1, 0) = 2.;  // indefinite with a positive diagonal
  EXPECT_FALSE(c.compute(B));
  B(0, 1) = B(1, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(c.compute(B));
  EXPECT_TRUE(c.compute(Eigen::MatrixXd::Identity(4, 4)));
  EXPECT_TRUE(c.ok());
}

}  // namespace
}  // namespace snakesim

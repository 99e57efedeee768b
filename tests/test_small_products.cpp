// sim/small_products.h against Eigen's dense products, at sizes that exercise every pass of the kernel (4 to
// 24 rows at a time and a leftover of 1 to 3 rows: N = 5 … 61), with zero leading and trailing columns.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "sim/small_products.h"

namespace snakesim {
namespace {

Eigen::MatrixXd SmallProductsUniform(Eigen::Index r, Eigen::Index c, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1., 1.);
  Eigen::MatrixXd M(r, c);
  for (Eigen::Index j = 0; j < c; ++j)
    for (Eigen::Index i = 0; i < r; ++i) M(i, j) = u(rng);
  return M;
}

// max |a − b| over the lower triangle, relative to max |b| there.
double SmallProductsLowerError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  double err = 0., scale = 0.;
  for (Eigen::Index j = 0; j < b.cols(); ++j)
    for (Eigen::Index i = j; i < b.rows(); ++i) {
      err = std::max(err, std::abs(a(i, j) - b(i, j)));
      scale = std::max(scale, std::abs(b(i, j)));
    }
  return err / scale;
}

TEST(SmallProducts, NonzeroColumnRangeSkipsOnlyZeroColumnsAtTheEnds) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3, 7);
  EXPECT_EQ(NonzeroColumnRange(A).first, NonzeroColumnRange(A).second);  // empty
  A(1, 2) = 1.;
  A(0, 5) = -2.;
  const auto [f, l] = NonzeroColumnRange(A);
  EXPECT_EQ(f, 2);
  EXPECT_EQ(l, 6);
}

TEST(SmallProducts, CovariancePredictionProductsEqualEigens) {
  std::mt19937 rng(21);
  for (Eigen::Index k : {3, 5, 6, 12, 13, 22, 30}) {
    const Eigen::Index N = 2 * k + (k % 2);  // odd N too
    const Eigen::MatrixXd G = SmallProductsUniform(N, N, rng);
    const Eigen::MatrixXd P = G * G.transpose();
    Eigen::MatrixXd A = 50. * SmallProductsUniform(k, N, rng);
    A.leftCols(2).setZero();  // x_h, y_h
    A.rightCols(1).setZero();
    const auto [f, l] = NonzeroColumnRange(A);
    ASSERT_EQ(f, 2);
    ASSERT_EQ(l, N - 1);
    Eigen::MatrixXd Zt, W;
    SymmetricTimesTransposed(P, A, f, l, Zt);
    const Eigen::MatrixXd Z = A * P;
    EXPECT_LT((Zt.transpose() - Z).cwiseAbs().maxCoeff(), 1e-13 * Z.cwiseAbs().maxCoeff()) << "k = " << k;
    LowerProduct(A, f, l, Zt, W);
    EXPECT_LT(SmallProductsLowerError(W, Z * A.transpose()), 1e-13) << "k = " << k;
  }
}

TEST(SmallProducts, TriangularSolveAndDowndateEqualEigens) {
  std::mt19937 rng(22);
  for (Eigen::Index N : {5, 8, 11, 24, 27, 44, 61}) {
    for (Eigen::Index m : {Eigen::Index{1}, N / 2, N}) {
      Eigen::MatrixXd L = SmallProductsUniform(m, m, rng);
      L.diagonal().array() = L.diagonal().array().abs() + 2.;
      L.triangularView<Eigen::StrictlyUpper>().setConstant(1e300);  // never read
      const Eigen::MatrixXd B = SmallProductsUniform(N, m, rng);
      Eigen::MatrixXd X = B;
      SolveLowerTransposedRight(L, X);
      const Eigen::MatrixXd Lt = L.triangularView<Eigen::Lower>();
      const Eigen::MatrixXd expected = Lt.triangularView<Eigen::Lower>().solve(B.transpose()).transpose();
      EXPECT_LT((X - expected).cwiseAbs().maxCoeff(), 1e-13 * expected.cwiseAbs().maxCoeff())
          << "N = " << N << ", m = " << m;
      EXPECT_LT((X * Lt.transpose() - B).cwiseAbs().maxCoeff(), 1e-13) << "N = " << N << ", m = " << m;

      const Eigen::MatrixXd G = SmallProductsUniform(N, N, rng);
      const Eigen::MatrixXd P0 = G * G.transpose() + 10. * Eigen::MatrixXd::Identity(N, N);
      Eigen::MatrixXd P = P0;
      SubtractLowerGram(P, B);
      EXPECT_LT(SmallProductsLowerError(P, P0 - B * B.transpose()), 1e-14) << "N = " << N << ", m = " << m;
    }
  }
}

TEST(SmallProducts, CholeskyEqualsEigensAndRefusesIndefiniteMatrices) {
  std::mt19937 rng(24);
  for (Eigen::Index k : {1, 3, 4, 7, 12, 25, 40}) {
    const Eigen::MatrixXd G = SmallProductsUniform(k, k, rng);
    const Eigen::MatrixXd S = G * G.transpose() + 0.5 * Eigen::MatrixXd::Identity(k, k);
    Eigen::MatrixXd L = S;
    ASSERT_TRUE(CholeskyInPlace(L)) << "k = " << k;
    const Eigen::MatrixXd expected = S.llt().matrixL();
    EXPECT_LT(SmallProductsLowerError(L, expected), 1e-14) << "k = " << k;
  }
  Eigen::MatrixXd indefinite = Eigen::MatrixXd::Identity(5, 5);
  indefinite(3, 3) = -1e-3;
  EXPECT_FALSE(CholeskyInPlace(indefinite));
  EXPECT_TRUE(indefinite.array().isNaN().all());
}

// The results do not depend on anything but the inputs: the same call twice gives the same bits (the clones
// for AVX2 and the baseline are checked against each other by building with -DSNAKESIM_NO_TARGET_CLONES, the
// tolerance tests above hold for either).
TEST(SmallProducts, RepeatableToTheBit) {
  std::mt19937 rng(23);
  const Eigen::MatrixXd G = SmallProductsUniform(24, 24, rng);
  const Eigen::MatrixXd P = G * G.transpose();
  const Eigen::MatrixXd A = SmallProductsUniform(12, 24, rng);
  Eigen::MatrixXd Z1, Z2;
  SymmetricTimesTransposed(P, A, 0, 24, Z1);
  SymmetricTimesTransposed(P, A, 0, 24, Z2);
  EXPECT_EQ(Z1, Z2);
}

}  // namespace
}  // namespace snakesim

// The EKF's generic core (sim/ekf_core.h) against a hand-written linear Kalman filter (to 1e-12), and its
// update of selected components against the dense selection matrix.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>
#include <vector>

#include "sim/ekf_core.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::GaussianMatrix;
using test::RandomVector;

Eigen::MatrixXd RandomSpd(int r, double scale, std::mt19937& rng) {
  const Eigen::MatrixXd L = GaussianMatrix(r, r, rng);
  return scale * (L * L.transpose() / r + 0.1 * Eigen::MatrixXd::Identity(r, r));
}

void Symmetrise(Eigen::MatrixXd& P) { P = (0.5 * (P + P.transpose())).eval(); }

// The textbook Kalman filter on x⁺ = Φ x + Γ u + w, y = C x + v, written out with explicit inverses.
struct HandKalman {
  Eigen::VectorXd x;
  Eigen::MatrixXd P;
  bool joseph = false;
  void predict(const Eigen::MatrixXd& Phi, const Eigen::VectorXd& Gu, const Eigen::MatrixXd& Q) {
    x = Phi * x + Gu;
    P = Phi * P * Phi.transpose() + Q;
    Symmetrise(P);
  }
  void update(const Eigen::VectorXd& y, const Eigen::MatrixXd& C, const Eigen::MatrixXd& R) {
    const Eigen::MatrixXd K = P * C.transpose() * (C * P * C.transpose() + R).inverse();
    x = x + K * (y - C * x);
    const Eigen::MatrixXd IKC = Eigen::MatrixXd::Identity(x.size(), x.size()) - K * C;
    P = joseph ? Eigen::MatrixXd(IKC * P * IKC.transpose() + K * R * K.transpose())
               : Eigen::MatrixXd(IKC * P);
    Symmetrise(P);
  }
};

double RelErr(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / (1. + b.norm()); }

TEST(KalmanCore, ReproducesHandWrittenKalmanFilterOnLinearModel) {
  for (const CovarianceUpdate form : {CovarianceUpdate::kStandard, CovarianceUpdate::kJoseph}) {
    std::mt19937 rng(11);
    const int N = 6, m = 3, nu = 2;
    // A random stable system: Φ = 0.95 U D Vᵀ-like scaling of a random matrix to spectral radius 0.95.
    Eigen::MatrixXd Phi = GaussianMatrix(N, N, rng);
    Phi *= 0.95 / Eigen::EigenSolver<Eigen::MatrixXd>(Phi).eigenvalues().cwiseAbs().maxCoeff();
    const Eigen::MatrixXd Gamma = GaussianMatrix(N, nu, rng), C = GaussianMatrix(m, N, rng);
    const Eigen::MatrixXd Q = RandomSpd(N, 0.01, rng), R = RandomSpd(m, 0.1, rng);
    const Eigen::MatrixXd P0 = RandomSpd(N, 1., rng);
    const Eigen::VectorXd x0 = RandomVector(N, rng);

    ExtendedKalmanFilter ekf(form);
    ekf.reset(x0, P0);
    HandKalman ref{x0, P0, form == CovarianceUpdate::kJoseph};
    Eigen::VectorXd x_true = x0 + RandomVector(N, rng);
    double worst_x = 0., worst_P = 0.;
    for (int step = 0; step < 50; ++step) {
      const Eigen::VectorXd u = RandomVector(nu, rng);
      x_true = Phi * x_true + Gamma * u + Q.llt().matrixL() * RandomVector(N, rng);
      const Eigen::VectorXd y = C * x_true + R.llt().matrixL() * RandomVector(m, rng);
      ekf.predict(Phi * ekf.x() + Gamma * u, Phi, Q);
      ref.predict(Phi, Gamma * u, Q);
      ekf.update(y, C, R);
      ref.update(y, C, R);
      worst_x = std::max(worst_x, RelErr(ekf.x(), ref.x));
      worst_P = std::max(worst_P, RelErr(ekf.P(), ref.P));
    }
    EXPECT_LT(worst_x, 1e-12);
    EXPECT_LT(worst_P, 1e-12);
    EXPECT_LT((ekf.P() - ekf.P().transpose()).norm(), 1e-15);
  }
}

TEST(KalmanCore, SelectedUpdateEqualsDenseSelectionMatrix) {
  for (const CovarianceUpdate form : {CovarianceUpdate::kStandard, CovarianceUpdate::kJoseph}) {
    std::mt19937 rng(12);
    const int N = 8;
    const std::vector<int> rows = {0, 2, 3, 6};
    const int m = static_cast<int>(rows.size());
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(m, N);
    for (int j = 0; j < m; ++j) C(j, rows[j]) = 1.;
    const Eigen::MatrixXd P0 = RandomSpd(N, 1., rng), R = RandomSpd(m, 0.1, rng);
    const Eigen::VectorXd x0 = RandomVector(N, rng), y = RandomVector(m, rng);
    ExtendedKalmanFilter a(form), b(form);
    a.reset(x0, P0);
    b.reset(x0, P0);
    const KalmanUpdateInfo ia = a.update(y, C, R);
    const KalmanUpdateInfo ib = b.update_selected(y - C * x0, rows, R);
    EXPECT_LT(RelErr(a.x(), b.x()), 1e-14);
    EXPECT_LT(RelErr(a.P(), b.P()), 1e-14);
    EXPECT_NEAR(ia.nis, ib.nis, 1e-12 * ia.nis);
    EXPECT_EQ(ib.m, m);
  }
}

}  // namespace
}  // namespace snakesim

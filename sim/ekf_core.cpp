#include "sim/ekf_core.h"

#include <cmath>

#include "sim/small_products.h"

namespace snakesim {

void ExtendedKalmanFilter::reset(const Eigen::VectorXd& x0, const Eigen::MatrixXd& P0) {
  x_ = x0;
  P_ = P0;
  symmetrise();
}

void ExtendedKalmanFilter::predict(const Eigen::VectorXd& x_pred, const Eigen::MatrixXd& F,
                                   const Eigen::MatrixXd& Q) {
  x_ = x_pred;
  FP_.noalias() = F * P_;
  P_ = Q;
  P_.noalias() += FP_ * F.transpose();
  symmetrise();
}

void ExtendedKalmanFilter::predict_second_order(const Eigen::VectorXd& x_pred, const Eigen::MatrixXd& A_b,
                                                double h, const Eigen::MatrixXd& Q) {
  const Eigen::Index k = P_.rows() / 2;
  x_ = x_pred;
  // Zᵀ = P A_bᵀ (2k × k, into Z_) and W = A_b Zᵀ's lower triangle (k × k) by sim/small_products.h, over A_b's
  // nonzero columns (those of x_h, y_h are zero: the dynamics do not depend on where the robot is).
  const auto [f, l] = NonzeroColumnRange(A_b);
  SymmetricTimesTransposed(P_, A_b, f, l, Z_);
  LowerProduct(A_b, f, l, Z_, W_);
  // The lower triangle of P⁻ (header), entry by entry, then mirrored: one pass instead of a dozen block
  // expressions over both triangles. Z(i, j) = Zt(j, i).
  const double h2 = h * h;
  tmp_.resize(2 * k, 2 * k);
  const Eigen::MatrixXd &P = P_, &Zt = Z_, &W = W_;
  for (Eigen::Index j = 0; j < k; ++j) {
    for (Eigen::Index i = j; i < k; ++i)  // P⁻_11
      tmp_(i, j) = P(i, j) + h * (P(k + i, j) + P(i, k + j)) + h2 * P(k + i, k + j) + Q(i, j);
    for (Eigen::Index i = 0; i < k; ++i)  // P⁻_21 = (P⁻_12)ᵀ, P⁻_12 = P_12 + h (P_22 + Z_1ᵀ) + h² Z_2ᵀ + Q_12
      tmp_(k + i, j) = P(j, k + i) + h * (P(k + j, k + i) + Zt(j, i)) + h2 * Zt(k + j, i) + Q(j, k + i);
  }
  for (Eigen::Index j = 0; j < k; ++j)
    for (Eigen::Index i = j; i < k; ++i)  // P⁻_22
      tmp_(k + i, k + j) =
          P(k + i, k + j) + h * (Zt(k + j, i) + Zt(k + i, j)) + h2 * W(i, j) + Q(k + i, k + j);
  P_.swap(tmp_);
  mirror_lower();
}

KalmanUpdateInfo ExtendedKalmanFilter::update(const Eigen::VectorXd& y, const Eigen::MatrixXd& C,
                                              const Eigen::MatrixXd& R) {
  const Eigen::VectorXd nu = y - C * x_;
  return update_with_innovation(nu, C, R);
}

KalmanUpdateInfo ExtendedKalmanFilter::update_with_innovation(const Eigen::VectorXd& nu,
                                                              const Eigen::MatrixXd& C,
                                                              const Eigen::MatrixXd& R) {
  PCt_.noalias() = P_ * C.transpose();
  S_ = R;
  S_.noalias() += C * PCt_;
  const KalmanUpdateInfo info = finish_update(nu);
  if (form_ == CovarianceUpdate::kJoseph) {
    apply_joseph(C, R);
  } else {
    P_.noalias() -= PCt_ * KT_;  // K (C P) = P Cᵀ S⁻¹ C P = (P Cᵀ) Kᵀ
  }
  symmetrise();
  return info;
}

KalmanUpdateInfo ExtendedKalmanFilter::update_selected(const Eigen::VectorXd& nu,
                                                       const std::vector<int>& rows,
                                                       const Eigen::MatrixXd& R) {
  const int N = size(), m = static_cast<int>(rows.size());
  PCt_.resize(N, m);
  for (int j = 0; j < m; ++j) PCt_.col(j) = P_.col(rows[j]);
  S_ = R;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) S_(i, j) += PCt_(rows[i], j);
  if (form_ == CovarianceUpdate::kJoseph) {
    const KalmanUpdateInfo info = finish_update(nu);
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(m, N);
    for (int j = 0; j < m; ++j) C(j, rows[j]) = 1.;
    apply_joseph(C, R);
    symmetrise();
    return info;
  }
  // Standard form through the factor S = L Lᵀ (header): x⁺ = x⁻ + (P Cᵀ)(S⁻¹ν), and with M = L⁻¹ (C P)
  // (m × N), K (C P) = (P Cᵀ) S⁻¹ (C P) = Mᵀ M, a symmetric rank-m downdate of which only the lower triangle
  // is computed (half the multiply-adds of (P Cᵀ) Kᵀ), then mirrored.
  // (S not positive definite: L is NaN, and so are x⁺ and P⁺, which SnakeEkf::failure reports.)
  CholeskyInPlace(S_);
  const auto L = S_.triangularView<Eigen::Lower>();
  Sinv_nu_ = nu;
  L.solveInPlace(Sinv_nu_);
  L.adjoint().solveInPlace(Sinv_nu_);
  KalmanUpdateInfo info;
  info.m = m;
  info.nis = nu.dot(Sinv_nu_);
  x_.noalias() += PCt_ * Sinv_nu_;
  // Mᵀ = (P Cᵀ) L⁻ᵀ in place (N-long columns), then P −= Mᵀ M on the lower triangle (sim/small_products.h).
  SolveLowerTransposedRight(S_, PCt_);
  SubtractLowerGram(P_, PCt_);
  mirror_lower();
  return info;
}

KalmanUpdateInfo ExtendedKalmanFilter::finish_update(const Eigen::VectorXd& nu) {
  S_chol_.compute(S_);
  // Kᵀ = S⁻¹ C P = S⁻¹ (P Cᵀ)ᵀ, S symmetric.
  KT_ = PCt_.transpose();
  S_chol_.solveInPlace(KT_);
  x_.noalias() += KT_.transpose() * nu;
  Sinv_nu_ = nu;
  S_chol_.solveInPlace(Sinv_nu_);
  KalmanUpdateInfo info;
  info.m = static_cast<int>(nu.size());
  info.nis = nu.dot(Sinv_nu_);
  return info;
}

void ExtendedKalmanFilter::apply_joseph(const Eigen::MatrixXd& C, const Eigen::MatrixXd& R) {
  const int N = size();
  K_ = KT_.transpose();
  IKC_ = Eigen::MatrixXd::Identity(N, N);
  IKC_.noalias() -= K_ * C;
  tmp_.noalias() = IKC_ * P_;
  P_.noalias() = tmp_ * IKC_.transpose();
  tmp_.noalias() = K_ * R;
  P_.noalias() += tmp_ * K_.transpose();
}

void ExtendedKalmanFilter::mirror_lower() {
  const Eigen::Index N = P_.rows();
  for (Eigen::Index j = 0; j < N; ++j)
    for (Eigen::Index i = 0; i < j; ++i) P_(i, j) = P_(j, i);
}

void ExtendedKalmanFilter::symmetrise() {
  const Eigen::Index N = P_.rows();
  for (Eigen::Index j = 0; j < N; ++j)
    for (Eigen::Index i = 0; i < j; ++i) P_(i, j) = P_(j, i) = 0.5 * (P_(i, j) + P_(j, i));
}

}  // namespace snakesim

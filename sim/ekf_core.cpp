#include "sim/ekf_core.h"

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
    P_.noalias() -= K_ * PCt_.transpose();  // K (C P), C P = (P Cᵀ)ᵀ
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
  const KalmanUpdateInfo info = finish_update(nu);
  if (form_ == CovarianceUpdate::kJoseph) {
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(m, N);
    for (int j = 0; j < m; ++j) C(j, rows[j]) = 1.;
    apply_joseph(C, R);
  } else {
    P_.noalias() -= K_ * PCt_.transpose();
  }
  symmetrise();
  return info;
}

KalmanUpdateInfo ExtendedKalmanFilter::finish_update(const Eigen::VectorXd& nu) {
  S_ldlt_.compute(S_);
  // K = P Cᵀ S⁻¹ = (S⁻¹ C P)ᵀ, S symmetric.
  K_ = S_ldlt_.solve(PCt_.transpose()).transpose();
  x_.noalias() += K_ * nu;
  KalmanUpdateInfo info;
  info.m = static_cast<int>(nu.size());
  info.nis = nu.dot(S_ldlt_.solve(nu));
  return info;
}

void ExtendedKalmanFilter::apply_joseph(const Eigen::MatrixXd& C, const Eigen::MatrixXd& R) {
  const int N = size();
  IKC_ = Eigen::MatrixXd::Identity(N, N);
  IKC_.noalias() -= K_ * C;
  tmp_.noalias() = IKC_ * P_;
  P_.noalias() = tmp_ * IKC_.transpose();
  tmp_.noalias() = K_ * R;
  P_.noalias() += tmp_ * K_.transpose();
}

void ExtendedKalmanFilter::symmetrise() {
  const Eigen::Index N = P_.rows();
  for (Eigen::Index j = 0; j < N; ++j)
    for (Eigen::Index i = 0; i < j; ++i) P_(i, j) = P_(j, i) = 0.5 * (P_(i, j) + P_(j, i));
}

}  // namespace snakesim

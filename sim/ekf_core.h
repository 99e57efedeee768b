#pragma once
// The discrete extended Kalman filter core, independent of the snake (standard textbook EKF, paper
// Sec. V cites [27] for it). State x ∈ Rᴺ, covariance P.
//
//   Predict:  x⁻ = Φ(x, u)                     (the caller integrates the model)
//             P⁻ = F P Fᵀ + Q,   F = ∂Φ/∂x at the prior estimate
//   Update:   y = C x + v,  v ~ N(0, R)          (C: the linear(ised) measurement map, m × N)
//             ν = y − C x⁻                        (innovation; the caller may pass ν directly, e.g. wrapped)
//             S = C P⁻ Cᵀ + R,   K = P⁻ Cᵀ S⁻¹
//             x⁺ = x⁻ + K ν
//             standard form:  P⁺ = (I − K C) P⁻            (= P⁻ − K S Kᵀ, computed as P⁻ − K (C P⁻))
//             Joseph form:    P⁺ = (I − K C) P⁻ (I − K C)ᵀ + K R Kᵀ   (valid for any K, stays PSD)
//   After each step P ← ½ (P + Pᵀ) so that round-off never makes it asymmetric.
//
// S⁻¹ is applied through an LDLT factorisation (S is symmetric positive definite), never an explicit inverse.
// The work matrices are members and keep their storage between steps, which avoids most per-step heap
// allocations (at n = 20 a 44 × 44 temporary is 15 KB).
#include <Eigen/Dense>
#include <vector>

namespace snakesim {

enum class CovarianceUpdate {
  kStandard,  // P⁺ = P⁻ − K (C P⁻): cheapest, O(N² m)
  kJoseph,  // P⁺ = (I − KC) P⁻ (I − KC)ᵀ + K R Kᵀ: O(N³), robust to a suboptimal or perturbed K
};

// What one measurement update saw: the innovation and its consistency statistic.
struct KalmanUpdateInfo {
  int m = 0;        // measurement size
  double nis = 0.;  // normalised innovation squared νᵀ S⁻¹ ν (χ²_m-distributed for a consistent filter)
};

class ExtendedKalmanFilter {
 public:
  explicit ExtendedKalmanFilter(CovarianceUpdate form = CovarianceUpdate::kStandard) : form_(form) {}

  void reset(const Eigen::VectorXd& x0, const Eigen::MatrixXd& P0);

  // x⁻ = x_pred (= Φ(x, u), computed by the caller), P⁻ = F P Fᵀ + Q.
  void predict(const Eigen::VectorXd& x_pred, const Eigen::MatrixXd& F, const Eigen::MatrixXd& Q);

  // Correct with y = C x + v, v ~ N(0, R); ν = y − C x.
  KalmanUpdateInfo update(const Eigen::VectorXd& y, const Eigen::MatrixXd& C, const Eigen::MatrixXd& R);
  // Same, with the innovation ν supplied by the caller (for measurements whose residual is not a plain
  // difference, e.g. angles compared modulo 2π).
  KalmanUpdateInfo update_with_innovation(const Eigen::VectorXd& nu, const Eigen::MatrixXd& C,
                                          const Eigen::MatrixXd& R);
  // The common case C = rows `rows` of the identity (components of x measured directly): identical
  // arithmetic to the dense update with that C, without forming it (no O(N² m) products with zeros).
  KalmanUpdateInfo update_selected(const Eigen::VectorXd& nu, const std::vector<int>& rows,
                                   const Eigen::MatrixXd& R);

  const Eigen::VectorXd& x() const { return x_; }
  const Eigen::MatrixXd& P() const { return P_; }
  int size() const { return static_cast<int>(x_.size()); }
  CovarianceUpdate form() const { return form_; }

 private:
  // Shared by both updates once PCt = P Cᵀ (N × m) and S = C P Cᵀ + R are formed; CP = (PCt)ᵀ.
  KalmanUpdateInfo finish_update(const Eigen::VectorXd& nu);
  void apply_joseph(const Eigen::MatrixXd& C, const Eigen::MatrixXd& R);
  void symmetrise();

  CovarianceUpdate form_;
  Eigen::VectorXd x_;
  Eigen::MatrixXd P_;
  // Work matrices, kept to avoid reallocating each step.
  Eigen::MatrixXd FP_, PCt_, S_, K_, IKC_, tmp_;
  Eigen::LDLT<Eigen::MatrixXd> S_ldlt_;
};

}  // namespace snakesim

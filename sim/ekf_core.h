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
// S⁻¹ is applied through a Cholesky factorisation (S is symmetric positive definite; sim/small_cholesky.h),
// never an explicit inverse: Kᵀ = S⁻¹ (C P) is solved in place, K = (Kᵀ)ᵀ never formed in the standard form.
// The work matrices are members and keep their storage between steps, which avoids most per-step heap
// allocations (at n = 20 a 44 × 44 temporary is 15 KB).
#include <Eigen/Dense>
#include <vector>

#include "sim/small_cholesky.h"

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
  // The same for a second-order system x = [q; q̇] (N = 2k) with F = I + h A, A = [0 I; A_b], A_b = [A_1 A_2]:
  // with P = [P_11 P_12; P_21 P_22] (k × k blocks), Z = A_b P = [Z_1 Z_2] and W = Z A_bᵀ = A_b P A_bᵀ,
  //   F P Fᵀ = P + h (A P + P Aᵀ) + h² A P Aᵀ,   A P = [P_21 P_22; Z_1 Z_2],   A P Aᵀ = [P_22 Z_2ᵀ; Z_2 W],
  //   P⁻_11 = P_11 + h (P_21 + P_12) + h² P_22 + Q_11
  //   P⁻_12 = P_12 + h (P_22 + Z_1ᵀ) + h² Z_2ᵀ + Q_12,   P⁻_21 = (P⁻_12)ᵀ
  //   P⁻_22 = P_22 + h (Z_2 + Z_2ᵀ) + h² W + Q_22
  // (P symmetric: P_21 = P_12ᵀ, P A_bᵀ = Zᵀ): 6k³ multiply-adds instead of 16k³ for the dense F P Fᵀ, fewer
  // as A_b's zero columns (x_h, y_h) are skipped and only W's lower triangle is formed.
  void predict_second_order(const Eigen::VectorXd& x_pred, const Eigen::MatrixXd& A_b, double h,
                            const Eigen::MatrixXd& Q);

  // Correct with y = C x + v, v ~ N(0, R); ν = y − C x.
  KalmanUpdateInfo update(const Eigen::VectorXd& y, const Eigen::MatrixXd& C, const Eigen::MatrixXd& R);
  // Same, with the innovation ν supplied by the caller (for measurements whose residual is not a plain
  // difference, e.g. angles compared modulo 2π).
  KalmanUpdateInfo update_with_innovation(const Eigen::VectorXd& nu, const Eigen::MatrixXd& C,
                                          const Eigen::MatrixXd& R);
  // The common case C = rows `rows` of the identity (components of x measured directly): the dense update
  // with that C, to rounding, without forming it (C P and P Cᵀ are rows and columns of P, no products with
  // zeros). In the standard form P⁺ = P⁻ − Mᵀ M with M = L⁻¹ (C P⁻), S = L Lᵀ: the lower triangle only
  // (symmetric rank-m update), then mirrored; x⁺ = x⁻ + (P⁻ Cᵀ)(S⁻¹ ν) (K never formed). Mᵀ = (P⁻ Cᵀ) L⁻ᵀ
  // is solved on N-long columns, the downdate by sim/small_products.h.
  KalmanUpdateInfo update_selected(const Eigen::VectorXd& nu, const std::vector<int>& rows,
                                   const Eigen::MatrixXd& R);

  // After update_selected in the standard form, the factors of that update: L with S = L Lᵀ (lower triangle
  // of an m × m matrix; the upper one is stale) and Mᵀ = (P⁻ Cᵀ) L⁻ᵀ (N × m), so that the gain is
  // K = P⁻ Cᵀ S⁻¹ = Mᵀ L⁻¹ (a fault detector's signatures, sim/diagnosis.h, use them).
  const Eigen::MatrixXd& innovation_factor() const { return S_; }
  const Eigen::MatrixXd& gain_factor() const { return PCt_; }

  const Eigen::VectorXd& x() const { return x_; }
  // x ← x + d (a model switch that takes another filter's mean, sim/diagnosis.h); P is kept.
  void shift(const Eigen::VectorXd& d) { x_ += d; }
  const Eigen::MatrixXd& P() const { return P_; }
  int size() const { return static_cast<int>(x_.size()); }
  CovarianceUpdate form() const { return form_; }

 private:
  // Shared by both updates once PCt = P Cᵀ (N × m) and S = C P Cᵀ + R are formed; CP = (PCt)ᵀ.
  KalmanUpdateInfo finish_update(const Eigen::VectorXd& nu);
  void apply_joseph(const Eigen::MatrixXd& C, const Eigen::MatrixXd& R);
  void symmetrise();
  void mirror_lower();  // P's upper triangle ← its lower (after an update that computed only the lower)

  CovarianceUpdate form_;
  Eigen::VectorXd x_;
  Eigen::MatrixXd P_;
  // Work matrices, kept to avoid reallocating each step.
  Eigen::MatrixXd FP_, PCt_, S_, KT_, K_, IKC_, tmp_, Z_, W_;
  Eigen::VectorXd Sinv_nu_;
  SmallCholesky S_chol_;
};

}  // namespace snakesim

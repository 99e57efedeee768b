#pragma once
// A = L Lᵀ for a small symmetric positive definite matrix (the model's H, k = n + 2; the EKF's innovation
// covariance S and covariance P), written out: right-looking, column by column, no pivoting (none is needed
// for SPD matrices), only A's lower triangle read.
//   L_jj = √(A_jj − Σ_{p<j} L_jp²),   L_ij = (A_ij − Σ_{p<j} L_ip L_jp) / L_jj   (i > j)
//   A x = b:  L y = b (forward), Lᵀ x = y (backward), by Eigen's triangular solves.
// Why not Eigen's LLT/LDLT: on dynamic sizes near k = 12 they spend most of their time in overhead; one
// factorisation and solve costs 7.5k (LLT) and 11.8k (LDLT, with pivoting) instructions under callgrind,
// 5.7k here, and the loop does 5 or 6 of them per control step. Above kBlockedFrom rows Eigen's blocked
// LLT is faster (at k = 102: 0.78M instructions for its LDLT, 0.99M for this loop) and is used instead. The
// storage is kept between calls, so nothing is allocated once the size is set. Checked against Eigen's LLT
// in tests/test_small_cholesky.cpp.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <optional>

namespace snakesim {

class SmallCholesky {
 public:
  SmallCholesky() = default;
  explicit SmallCholesky(const Eigen::MatrixXd& A) { compute(A); }

  static constexpr Eigen::Index kBlockedFrom = 33;

  // Factorises A; false (and ok() false) if a pivot is not positive and finite: A is not positive definite
  // to working precision.
  bool compute(const Eigen::MatrixXd& A) {
    const Eigen::Index k = A.rows();
    blocked_ = k >= kBlockedFrom;
    if (blocked_) {
      if (!big_) big_.emplace(k);
      big_->compute(A);
      ok_ = big_->info() == Eigen::Success && big_->matrixLLT().diagonal().allFinite();
      return ok_;
    }
    L_.resize(k, k);
    for (Eigen::Index j = 0; j < k; ++j) L_.col(j).tail(k - j) = A.col(j).tail(k - j);
    double* L = L_.data();
    ok_ = true;
    for (Eigen::Index j = 0; j < k; ++j) {
      double* cj = L + j * k;
      const double d = cj[j];
      if (!(d > 0.) || !std::isfinite(d)) {
        ok_ = false;
        return false;
      }
      const double ljj = std::sqrt(d);
      cj[j] = ljj;
      const double inv = 1. / ljj;
      for (Eigen::Index i = j + 1; i < k; ++i) cj[i] *= inv;
      // Trailing update of the lower triangle: A_{c:, c} −= L_cj L_{c:, j}.
      for (Eigen::Index c = j + 1; c < k; ++c) {
        double* cc = L + c * k;
        Eigen::Map<Eigen::VectorXd>(cc + c, k - c) -=
            cj[c] * Eigen::Map<const Eigen::VectorXd>(cj + c, k - c);
      }
    }
    return true;
  }

  bool ok() const { return ok_; }
  Eigen::Index size() const { return blocked() ? big_->rows() : L_.rows(); }
  // The factor; only its lower triangle is meaningful.
  const Eigen::MatrixXd& matrixL() const { return blocked() ? big_->matrixLLT() : L_; }

  // B ← A⁻¹ B for a vector or a matrix with size() rows (in place, column by column).
  template <typename Derived>
  void solveInPlace(Eigen::MatrixBase<Derived>& B) const {
    if (blocked()) {
      big_->solveInPlace(B);
      return;
    }
    if (B.cols() == 1) {
      // One right-hand side: Eigen's triangular solves (a written-out substitution is a chain of
      // dependent multiply-subtracts).
      const auto L = L_.triangularView<Eigen::Lower>();
      L.solveInPlace(B);
      L.adjoint().solveInPlace(B);
      return;
    }
    forwardRows(B);
    backwardRows(B);
  }
  template <typename Derived>
  void solveInPlace(Eigen::MatrixBase<Derived>&& B) const {
    solveInPlace(B);
  }
  // B ← L⁻¹ B (the forward half of solveInPlace: A⁻¹ = L⁻ᵀ L⁻¹).
  template <typename Derived>
  void solveLowerInPlace(Eigen::MatrixBase<Derived>& B) const {
    if (blocked()) {
      big_->matrixL().solveInPlace(B);
      return;
    }
    if (B.cols() == 1)
      L_.triangularView<Eigen::Lower>().solveInPlace(B);
    else
      forwardRows(B);
  }

 private:
  bool blocked() const { return blocked_; }

  // Several right-hand sides (the EKF's H⁻¹ ∂r/∂η, H⁻¹E, L⁻¹ C P: 9-31 columns at n = 10), one column at
  // a time in the forms that read L by columns (contiguous) and vectorise:
  //   L y = b (column-oriented):  y_j = b_j / L_jj,  b_{j+1:} −= y_j L_{j+1:, j}
  //   Lᵀ x = y (dot products):     x_j = (y_j − L_{j+1:, j} · x_{j+1:}) / L_jj,  j = k−1 … 0
  // Eigen's blocked triangular solve spends about 3x the instructions at these sizes (callgrind, k = 12,
  // 22 columns: its packing and blocking overhead).
  template <typename Derived>
  void forwardRows(Eigen::MatrixBase<Derived>& B) const {
    const Eigen::Index k = L_.rows();
    const double* L = L_.data();
    for (Eigen::Index c = 0; c < B.cols(); ++c) {
      double* b = &B.coeffRef(0, c);
      for (Eigen::Index j = 0; j < k; ++j) {
        const double y = b[j] / L[j * k + j];
        b[j] = y;
        if (j + 1 < k)
          Eigen::Map<Eigen::VectorXd>(b + j + 1, k - j - 1) -=
              y * Eigen::Map<const Eigen::VectorXd>(L + j * k + j + 1, k - j - 1);
      }
    }
  }
  template <typename Derived>
  void backwardRows(Eigen::MatrixBase<Derived>& B) const {
    const Eigen::Index k = L_.rows();
    const double* L = L_.data();
    for (Eigen::Index c = 0; c < B.cols(); ++c) {
      double* b = &B.coeffRef(0, c);
      for (Eigen::Index j = k - 1; j >= 0; --j) {
        double v = b[j];
        if (j + 1 < k)
          v -= Eigen::Map<const Eigen::VectorXd>(L + j * k + j + 1, k - j - 1)
                   .dot(Eigen::Map<const Eigen::VectorXd>(b + j + 1, k - j - 1));
        b[j] = v / L[j * k + j];
      }
    }
  }

  Eigen::MatrixXd L_;
  std::optional<Eigen::LLT<Eigen::MatrixXd>> big_;  // k ≥ kBlockedFrom (optional: an LLT built empty leaves
                                                    // its info unset, which copying would read)
  bool blocked_ = false;
  bool ok_ = false;
};

}  // namespace snakesim

#pragma once
// Small dense products of the EKF's covariance steps (N = 2(n + 2) rows, 24 at n = 10), for run-time sizes.
// One kernel does them all (sim/small_products.cpp):
//   out = base ± Σ_{t < T} c_t a_t,   a_t = A + t·lda (T contiguous columns of A, `rows` long),
//   c_t = coef[t · cstride] (a row or a column of another matrix, read in place)
// and the EKF uses it for (sim/ekf_core.cpp)
//   Zᵀ = P A_bᵀ     column i: Σ_p A_b(i, p) P(:, p) over A_b's nonzero columns p (P symmetric)
//   W = A_b Zᵀ      on and below the diagonal: W = A_b P A_bᵀ
//   Mᵀ ← B L⁻ᵀ      X Lᵀ = B in place, column by column: x_j = (b_j − Σ_{p<j} L_jp x_p) / L_jj
//   P ← P − Mᵀ M    on and below the diagonal (a symmetric rank-m downdate)
//   S = L Lᵀ        left-looking Cholesky: l_j = (s_j − Σ_{p<j} L_jp l_p) / √(that sum's first entry), rows ≥
//   j
// The lower-triangle ones start each column at the multiple of 4 rows below the diagonal: the few entries
// above it that they write hold the same sums, and the caller mirrors the lower triangle afterwards.
//
// Why not Eigen's products: at these sizes its general and triangular products spend more instructions on
// packing and blocking than on the multiply-adds (callgrind, n = 10: 2.75 instructions per multiply-add for
// A_b P, 4.3 for the rank update, 7.5 for the 24-column forward substitution). Here up to 24 rows of an
// output column are accumulated in registers (six 4-wide vectors), the leftover rows one at a time, each sum
// over t in increasing order. On x86-64 (GCC, Clang) each operation is also built for AVX2 and picked at load
// time (target_clones): the same multiplies and adds in the same order, 4 doubles per instruction instead of
// 2, and no fused multiply-add, so both builds give the same bits. Checked against Eigen's dense products in
// tests/test_small_products.cpp.
#include <Eigen/Core>
#include <utility>

namespace snakesim {

// [first, last): the columns of A outside it are exactly zero (a zero column adds nothing to a product:
// leaving it out gives the same sums). An all-zero A gives an empty range.
std::pair<Eigen::Index, Eigen::Index> NonzeroColumnRange(const Eigen::MatrixXd& A);

// Zt = P Aᵀ (N × r) for P symmetric N × N and A r × N with nonzero columns [f, l): Zt = (A P)ᵀ.
void SymmetricTimesTransposed(const Eigen::MatrixXd& P, const Eigen::MatrixXd& A, Eigen::Index f,
                              Eigen::Index l, Eigen::MatrixXd& Zt);

// W = A Zt on and below the diagonal (r × r; A r × N with nonzero columns [f, l), Zt N × r).
void LowerProduct(const Eigen::MatrixXd& A, Eigen::Index f, Eigen::Index l, const Eigen::MatrixXd& Zt,
                  Eigen::MatrixXd& W);

// X ← X L⁻ᵀ in place (X: N × m; only L's lower triangle is read).
void SolveLowerTransposedRight(const Eigen::MatrixXd& L, Eigen::MatrixXd& X);

// P(i, c) −= Σ_p X(i, p) X(c, p) for i ≥ c (X: N × m).
void SubtractLowerGram(Eigen::MatrixXd& P, const Eigen::MatrixXd& X);

// S ← L (its lower triangle; S symmetric positive definite, only its lower triangle read). false, and L all
// NaN (so that whatever is computed from it is NaN and a divergence check sees it), if a pivot is not
// positive and finite: S is not positive definite to working precision.
bool CholeskyInPlace(Eigen::MatrixXd& S);

}  // namespace snakesim

#include "sim/small_products.h"

#include <cmath>
#include <cstring>
#include <limits>

// Each operation twice on x86-64, for AVX2 and for the baseline, chosen when the program loads.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(SNAKESIM_NO_TARGET_CLONES)
#define SNAKESIM_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SNAKESIM_CLONES
#endif

// The vector loads and stores are always inlined: no vector crosses a call, so the ABI note GCC gives for
// 32-byte vectors in signatures (-Wpsabi) does not apply.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace snakesim {

namespace {

// 4 doubles (GCC/Clang vector extension): one AVX register in the avx2 build, two SSE2 ones otherwise.
typedef double SmallProductV4 __attribute__((vector_size(32)));

__attribute__((always_inline)) inline SmallProductV4 SmallProductLoad(const double* p) {
  SmallProductV4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

__attribute__((always_inline)) inline void SmallProductStore(double* p, const SmallProductV4& v) {
  std::memcpy(p, &v, sizeof v);
}

// C ≤ 6 chunks of 4 rows (4 C rows) of out = base + Σ_t c_t a_t, the accumulators in named variables (an
// array of them stays in memory). (Subtracting adds −c_t: the same bits as s − c_t a_t.)
template <int C>
__attribute__((always_inline)) inline void SmallProductPass(double* out, const double* base, const double* A,
                                                            Eigen::Index lda, Eigen::Index T,
                                                            const double* coef, Eigen::Index cstride,
                                                            double sign) {
  static_assert(C >= 1 && C <= 6, "1 to 6 chunks");
  using V = SmallProductV4;
  const V zero = {0., 0., 0., 0.};
  V s0 = base ? SmallProductLoad(base) : zero, s1 = zero, s2 = zero, s3 = zero, s4 = zero, s5 = zero;
  if constexpr (C > 1) s1 = base ? SmallProductLoad(base + 4) : zero;
  if constexpr (C > 2) s2 = base ? SmallProductLoad(base + 8) : zero;
  if constexpr (C > 3) s3 = base ? SmallProductLoad(base + 12) : zero;
  if constexpr (C > 4) s4 = base ? SmallProductLoad(base + 16) : zero;
  if constexpr (C > 5) s5 = base ? SmallProductLoad(base + 20) : zero;
  for (Eigen::Index t = 0; t < T; ++t) {
    const double cs = sign * coef[t * cstride];
    const V c = {cs, cs, cs, cs};
    const double* a = A + t * lda;
    s0 += c * SmallProductLoad(a);
    if constexpr (C > 1) s1 += c * SmallProductLoad(a + 4);
    if constexpr (C > 2) s2 += c * SmallProductLoad(a + 8);
    if constexpr (C > 3) s3 += c * SmallProductLoad(a + 12);
    if constexpr (C > 4) s4 += c * SmallProductLoad(a + 16);
    if constexpr (C > 5) s5 += c * SmallProductLoad(a + 20);
  }
  SmallProductStore(out, s0);
  if constexpr (C > 1) SmallProductStore(out + 4, s1);
  if constexpr (C > 2) SmallProductStore(out + 8, s2);
  if constexpr (C > 3) SmallProductStore(out + 12, s3);
  if constexpr (C > 4) SmallProductStore(out + 16, s4);
  if constexpr (C > 5) SmallProductStore(out + 20, s5);
}

// The pass for the largest C ≤ Cmax with 4 C ≤ rows (none if rows < 4).
template <int Cmax>
__attribute__((always_inline)) inline void SmallProductTail(double* out, const double* base,
                                                            Eigen::Index rows, const double* A,
                                                            Eigen::Index lda, Eigen::Index T,
                                                            const double* coef, Eigen::Index cstride,
                                                            double sign) {
  if constexpr (Cmax >= 1) {
    if (rows >= 4 * Cmax)
      SmallProductPass<Cmax>(out, base, A, lda, T, coef, cstride, sign);
    else
      SmallProductTail<Cmax - 1>(out, base, rows, A, lda, T, coef, cstride, sign);
  }
}

// out[0, rows) ← base[0, rows) + sign Σ_{t < T} coef[t · cstride] · A[t · lda + (0, rows)) (sign ±1); base
// may be out or null (zero).
__attribute__((always_inline)) inline void SmallProductCombine(double* out, const double* base,
                                                               Eigen::Index rows, const double* A,
                                                               Eigen::Index lda, Eigen::Index T,
                                                               const double* coef, Eigen::Index cstride,
                                                               double sign) {
  Eigen::Index r = 0;
  for (; rows - r >= 24; r += 24)
    SmallProductPass<6>(out + r, base ? base + r : nullptr, A + r, lda, T, coef, cstride, sign);
  SmallProductTail<5>(out + r, base ? base + r : nullptr, rows - r, A + r, lda, T, coef, cstride, sign);
  r += (rows - r) / 4 * 4;
  for (; r < rows; ++r) {
    double acc = base ? base[r] : 0.;
    for (Eigen::Index t = 0; t < T; ++t) acc += (sign * coef[t * cstride]) * A[t * lda + r];
    out[r] = acc;
  }
}

}  // namespace

std::pair<Eigen::Index, Eigen::Index> NonzeroColumnRange(const Eigen::MatrixXd& A) {
  Eigen::Index first = 0, last = A.cols();
  while (first < last && (A.col(first).array() == 0.).all()) ++first;
  while (last > first && (A.col(last - 1).array() == 0.).all()) --last;
  return {first, last};
}

SNAKESIM_CLONES void SymmetricTimesTransposed(const Eigen::MatrixXd& P, const Eigen::MatrixXd& A,
                                              Eigen::Index f, Eigen::Index l, Eigen::MatrixXd& Zt) {
  const Eigen::Index N = P.rows(), r = A.rows();
  Zt.resize(N, r);
  for (Eigen::Index i = 0; i < r; ++i)
    SmallProductCombine(Zt.data() + i * N, nullptr, N, P.data() + f * N, N, l - f, A.data() + f * r + i, r,
                        1.);
}

SNAKESIM_CLONES void LowerProduct(const Eigen::MatrixXd& A, Eigen::Index f, Eigen::Index l,
                                  const Eigen::MatrixXd& Zt, Eigen::MatrixXd& W) {
  const Eigen::Index r = A.rows(), N = Zt.rows();
  W.resize(r, r);
  for (Eigen::Index j = 0; j < r; ++j) {
    const Eigen::Index r0 = j & ~Eigen::Index{3};
    SmallProductCombine(W.data() + j * r + r0, nullptr, r - r0, A.data() + f * r + r0, r, l - f,
                        Zt.data() + j * N + f, 1, 1.);
  }
}

SNAKESIM_CLONES void SolveLowerTransposedRight(const Eigen::MatrixXd& L, Eigen::MatrixXd& X) {
  const Eigen::Index N = X.rows(), m = X.cols();
  for (Eigen::Index j = 0; j < m; ++j) {
    double* xj = X.data() + j * N;
    SmallProductCombine(xj, xj, N, X.data(), N, j, L.data() + j, L.rows(), -1.);
    const double d = L(j, j);
    for (Eigen::Index i = 0; i < N; ++i) xj[i] /= d;
  }
}

SNAKESIM_CLONES void SubtractLowerGram(Eigen::MatrixXd& P, const Eigen::MatrixXd& X) {
  const Eigen::Index N = P.rows(), m = X.cols();
  for (Eigen::Index c = 0; c < N; ++c) {
    const Eigen::Index r0 = c & ~Eigen::Index{3};
    double* out = P.data() + c * N + r0;
    SmallProductCombine(out, out, N - r0, X.data() + r0, N, m, X.data() + c, N, -1.);
  }
}

SNAKESIM_CLONES bool CholeskyInPlace(Eigen::MatrixXd& S) {
  const Eigen::Index k = S.rows();
  double* L = S.data();
  for (Eigen::Index j = 0; j < k; ++j) {
    double* lj = L + j * k + j;
    SmallProductCombine(lj, lj, k - j, L + j, k, j, L + j, k, -1.);
    const double d = lj[0];
    if (!(d > 0.) || !std::isfinite(d)) {
      S.setConstant(std::numeric_limits<double>::quiet_NaN());
      return false;
    }
    const double ljj = std::sqrt(d);
    lj[0] = ljj;
    for (Eigen::Index i = 1; i < k - j; ++i) lj[i] /= ljj;
  }
  return true;
}

}  // namespace snakesim

#pragma GCC diagnostic pop

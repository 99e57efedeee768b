#pragma once
// Equations of motion of the planar snake (paper eqs. 1-5), written once for any scalar type so that the
// same code gives double values and automatic-differentiation Jacobians (Eigen's AutoDiffScalar).
//
//   H(q) q̈ + h(q, q̇) = E τ                                                      (paper eq. 2)
//   η̇ = f(η) + B(η) τ,  f = [q̇; −H⁻¹h],  B = [0; H⁻¹E]                           (paper eqs. 4-5)
//
// Derivation (model.md). Links i = 0..n−1 (0 = head), e_i = [cos θ_i, sin θ_i], ê_i = [−sin θ_i, cos θ_i].
//   θ = S [θ_1; φ], S = lower-triangular ones (θ_i = θ_1 + Σ_{k<i} φ_k);  q̄ = [p_h; θ] = J_qq̄ q.
//   p_i = p_h − 2l Σ_{k<i} e_k − l e_i,  ṗ_i = ṗ_h + G_i θ̇,  G_i[:,k] = −2l ê_k (k<i), −l ê_i (k=i), 0 (k>i).
//   A_i = [I₂ G_i]:  H̄ = Σ m A_iᵀA_i + J diag(0,0,1..1),  H = J_qq̄ᵀ H̄ J_qq̄.
//   With N_k = n−1−k links behind link k, H̄ has the closed form
//     H̄_pp = n m I₂,  H̄_{p,θ_k} = −m l (2N_k + 1) ê_k,
//     H̄_{θ_j,θ_k} = m l² cos(θ_j − θ_k)(2 + 4N_{max(j,k)}) (j ≠ k),  H̄_{θ_k,θ_k} = m l²(1 + 4N_k) + J,
//   and products with S are suffix sums: (M S)[:,j] = Σ_{i≥j} M[:,i], so H costs O(n²).
//   Centrifugal: d/dt(G_i θ̇) = G_i θ̈ + a_i, a_i = 2l Σ_{k<i} e_k θ̇_k² + l e_i θ̇_i².
//   Friction on link i (viscous + regularised Coulomb): F_i, torque −c_θ θ̇_i.
//   h = J_qq̄ᵀ Σ_i A_iᵀ (m a_i − F_i) + J_qq̄ᵀ [0; c_θ θ̇], where
//     (Σ_i A_iᵀ g_i)_p = Σ_i g_i,  (Σ_i A_iᵀ g_i)_{θ_k} = −2l ê_k·Σ_{i>k} g_i − l ê_k·g_k.
//   E = [0_{3×(n−1)}; I_{n−1}].
#include <Eigen/Dense>
#include <cmath>

#include "sim/robot.h"

namespace snakesim {

template <typename T>
using VecX = Eigen::Matrix<T, Eigen::Dynamic, 1>;
template <typename T>
using MatX = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;

// θ_i = θ_1 + Σ_{k<i} φ_k.
template <typename T>
VecX<T> LinkAngles(const VecX<T>& q) {
  const Eigen::Index n = q.size() - 2;
  VecX<T> theta(n);
  theta(0) = q(2);
  for (Eigen::Index i = 1; i < n; ++i) theta(i) = theta(i - 1) + q(2 + i);
  return theta;
}

// θ̇ = S [θ̇_1; φ̇].
template <typename T>
VecX<T> LinkAngleRates(const VecX<T>& qd) {
  return LinkAngles<T>(qd);
}

// H(q) (paper eq. 1), O(n²).
template <typename T>
MatX<T> InertiaMatrix(const RobotParams& rp, const VecX<T>& q) {
  using std::cos;
  using std::sin;
  const int n = static_cast<int>(q.size()) - 2;
  const double m = rp.m, l = rp.l;
  const VecX<T> th = LinkAngles<T>(q);
  VecX<T> c(n), s(n);
  for (int i = 0; i < n; ++i) {
    c(i) = cos(th(i));
    s(i) = sin(th(i));
  }
  // H̄ blocks: P (2×n) = H̄_{p,θ}, M (n×n) = H̄_{θθ}.
  MatX<T> P(2, n), M(n, n);
  for (int k = 0; k < n; ++k) {
    const double w = -m * l * (2. * (n - 1 - k) + 1.);
    P(0, k) = w * (-s(k));
    P(1, k) = w * c(k);
    M(k, k) = 0. * q(0) + m * l * l * (1. + 4. * (n - 1 - k)) + rp.J;
    for (int j = 0; j < k; ++j) {
      // cos(θ_j − θ_k) = c_j c_k + s_j s_k
      const T v = m * l * l * (2. + 4. * (n - 1 - k)) * (c(j) * c(k) + s(j) * s(k));
      M(j, k) = v;
      M(k, j) = v;
    }
  }
  // Right-multiply by S (suffix sums over columns), then left-multiply by Sᵀ (suffix sums over rows).
  for (int jj = n - 2; jj >= 0; --jj) {
    P.col(jj) += P.col(jj + 1);
    M.col(jj) += M.col(jj + 1);
  }
  for (int ii = n - 2; ii >= 0; --ii) M.row(ii) += M.row(ii + 1);
  MatX<T> H(n + 2, n + 2);
  H.setConstant(0. * q(0));
  H(0, 0) = 0. * q(0) + n * m;
  H(1, 1) = 0. * q(0) + n * m;
  H.block(0, 2, 2, n) = P;
  H.block(2, 0, n, 2) = P.transpose();
  H.block(2, 2, n, n) = M;
  return H;
}

// Per-link velocities and ground friction, shared by h(q, q̇) and by anything that draws or checks forces.
template <typename T>
struct LinkFrictionT {
  Eigen::Matrix<T, 2, Eigen::Dynamic> F;  // friction force on link i (world frame), at its centre
  VecX<T> torque;                         // friction torque −c_θ θ̇_i
};

// sgn(v) regularised as tanh(v / v_reg) (FrictionParams::v_reg).
template <typename T>
T RegularisedSign(const T& v, double v_reg) {
  using std::tanh;
  return tanh(v / v_reg);
}

template <typename T>
LinkFrictionT<T> LinkFriction(const RobotParams& rp, const FrictionParams& fp, const VecX<T>& q,
                              const VecX<T>& qd) {
  using std::cos;
  using std::sin;
  const int n = static_cast<int>(q.size()) - 2;
  const double l = rp.l;
  const VecX<T> th = LinkAngles<T>(q), thd = LinkAngleRates<T>(qd);
  LinkFrictionT<T> out;
  out.F.resize(2, n);
  out.torque.resize(n);
  // ṗ_i = ṗ_h − 2l Σ_{k<i} ê_k θ̇_k − l ê_i θ̇_i, accumulated front to back.
  T vx = qd(0), vy = qd(1);
  const double mg = rp.m * fp.g;
  for (int i = 0; i < n; ++i) {
    const T ci = cos(th(i)), si = sin(th(i));
    const T pix = vx + l * si * thd(i);  // − l ê_i θ̇_i, ê = [−s, c]
    const T piy = vy - l * ci * thd(i);
    const T vt = ci * pix + si * piy;   // eᵀṗ_i
    const T vn = -si * pix + ci * piy;  // êᵀṗ_i
    T ft = -fp.c_t * vt, fn = -fp.c_n * vn;
    if (fp.mu_t != 0.) ft -= mg * fp.mu_t * RegularisedSign<T>(vt, fp.v_reg);
    if (fp.mu_n != 0.) fn -= mg * fp.mu_n * RegularisedSign<T>(vn, fp.v_reg);
    out.F(0, i) = ft * ci - fn * si;
    out.F(1, i) = ft * si + fn * ci;
    out.torque(i) = -fp.c_theta * thd(i);
    vx += 2. * l * si * thd(i);
    vy -= 2. * l * ci * thd(i);
  }
  return out;
}

// h(q, q̇) of paper eq. 2: centrifugal terms minus the generalised friction force.
template <typename T>
VecX<T> BiasForces(const RobotParams& rp, const FrictionParams& fp, const VecX<T>& q, const VecX<T>& qd) {
  using std::cos;
  using std::sin;
  const int n = static_cast<int>(q.size()) - 2;
  const double m = rp.m, l = rp.l;
  const VecX<T> th = LinkAngles<T>(q), thd = LinkAngleRates<T>(qd);
  const LinkFrictionT<T> fr = LinkFriction<T>(rp, fp, q, qd);
  VecX<T> c(n), s(n);
  for (int i = 0; i < n; ++i) {
    c(i) = cos(th(i));
    s(i) = sin(th(i));
  }
  // g_i = m a_i − F_i
  Eigen::Matrix<T, 2, Eigen::Dynamic> g(2, n);
  // Zeros and constants are written as 0·q(0) (+ c) so that AutoDiff scalars get derivatives of the right size.
  T ax = 0. * q(0), ay = 0. * q(0);  // 2l Σ_{k<i} e_k θ̇_k²
  for (int i = 0; i < n; ++i) {
    const T w2 = thd(i) * thd(i);
    g(0, i) = m * (ax + l * c(i) * w2) - fr.F(0, i);
    g(1, i) = m * (ay + l * s(i) * w2) - fr.F(1, i);
    ax += 2. * l * c(i) * w2;
    ay += 2. * l * s(i) * w2;
  }
  VecX<T> h(n + 2);
  VecX<T> hth(n);
  T sx = 0. * q(0), sy = 0. * q(0);  // Σ_{i>k} g_i
  for (int k = n - 1; k >= 0; --k) {
    // ê_k · (2 Σ_{i>k} g_i + g_k), ê = [−s, c]
    hth(k) = -l * (-s(k) * (2. * sx + g(0, k)) + c(k) * (2. * sy + g(1, k))) - fr.torque(k);
    sx += g(0, k);
    sy += g(1, k);
  }
  h(0) = sx;
  h(1) = sy;
  // Sᵀ: suffix sums.
  for (int k = n - 2; k >= 0; --k) hth(k) += hth(k + 1);
  h.tail(n) = hth;
  return h;
}

// q̈ = H⁻¹(E τ − h) (paper eq. 3).
template <typename T>
VecX<T> ForwardDynamics(const RobotParams& rp, const FrictionParams& fp, const VecX<T>& q, const VecX<T>& qd,
                        const VecX<T>& tau) {
  const int n = static_cast<int>(q.size()) - 2;
  VecX<T> rhs = -BiasForces<T>(rp, fp, q, qd);
  rhs.segment(3, n - 1) += tau;
  const MatX<T> H = InertiaMatrix<T>(rp, q);
  return H.ldlt().solve(rhs);
}

}  // namespace snakesim

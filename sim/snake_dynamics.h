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
#include "sim/small_cholesky.h"

namespace snakesim {

template <typename T>
using VecX = Eigen::Matrix<T, Eigen::Dynamic, 1>;
template <typename T>
using MatX = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;

// θ_i = θ_1 + Σ_{k<i} φ_k, into theta (no allocation once it has n entries).
template <typename T, typename Q>
void LinkAnglesInto(const Q& q, VecX<T>& theta) {
  const Eigen::Index n = q.size() - 2;
  theta.resize(n);
  theta(0) = q(2);
  for (Eigen::Index i = 1; i < n; ++i) theta(i) = theta(i - 1) + q(2 + i);
}

// θ_i = θ_1 + Σ_{k<i} φ_k.
template <typename T>
VecX<T> LinkAngles(const VecX<T>& q) {
  VecX<T> theta;
  LinkAnglesInto<T>(q, theta);
  return theta;
}

// θ̇ = S [θ̇_1; φ̇].
template <typename T>
VecX<T> LinkAngleRates(const VecX<T>& qd) {
  return LinkAngles<T>(qd);
}

// cos θ_i, sin θ_i of every link, computed once per state and shared by H, h and the friction.
template <typename T>
struct LinkTrig {
  VecX<T> c, s;
};

// Into tr, without temporaries (no allocation once tr has n entries).
template <typename T, typename Q>
void LinkTrigInto(const Q& q, LinkTrig<T>& tr) {
  using std::cos;
  using std::sin;
  const Eigen::Index n = q.size() - 2;
  tr.c.resize(n);
  tr.s.resize(n);
  T a = q(2);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (i > 0) a = a + q(2 + i);  // θ_i = θ_{i−1} + φ_{i−1}, as LinkAngles; one local angle: one sincos
    tr.c(i) = cos(a);
    tr.s(i) = sin(a);
  }
}

template <typename T>
LinkTrig<T> LinkTrigOf(const VecX<T>& q) {
  LinkTrig<T> tr;
  LinkTrigInto<T>(q, tr);
  return tr;
}

// The chain's velocity walk, front to back (model.md "Equations of motion"): with v the velocity of the head
// end of link i and ê = [−sin θ_i, cos θ_i],
//   ṗ_i = v − l θ̇_i ê(θ_i)   (its centre),        v ← v − 2l θ̇_i ê(θ_i)   (the head end of link i+1).
// The one home of the link velocities: the friction (LinkFriction, BiasForcesInto), the kinetic energy
// (sim/energy.h) and SnakeModel::links walk the chain with it.
template <typename T>
struct ChainVelocity {
  T vx, vy;  // the head end of the current link
  // ṗ_i of the current link (cos θ_i = c, sin θ_i = s, θ̇_i = thd).
  void centre(const T& c, const T& s, const T& thd, double l, T& px, T& py) const {
    px = vx + l * s * thd;
    py = vy - l * c * thd;
  }
  // On to the head end of the next link.
  void advance(const T& c, const T& s, const T& thd, double l) {
    vx += 2. * l * s * thd;
    vy -= 2. * l * c * thd;
  }
};

// H(q) (paper eq. 1) into H, O(n²): H̄ from the closed form above, then Sᵀ H̄ S as suffix sums over the
// columns and the rows of its θ blocks. Plain loops (no block expressions): at n = 10 Eigen's per-block
// overhead cost more than the arithmetic.
template <typename T>
void InertiaMatrixInto(const RobotParams& rp, const LinkTrig<T>& tr, MatX<T>& H) {
  const int n = static_cast<int>(tr.c.size());
  const double m = rp.m, l = rp.l;
  const T zero = 0. * tr.c(0);  // an AutoDiff-safe 0 (derivative vector of the right size)
  H.resize(n + 2, n + 2);
  // H̄_{p,θ_k} = −m l (2N_k + 1) ê_k (rows 0, 1) and H̄_{θθ} (rows and columns 2..), N_k = n − 1 − k.
  for (int k = 0; k < n; ++k) {
    const double w = -m * l * (2. * (n - 1 - k) + 1.);
    H(0, 2 + k) = -w * tr.s(k);
    H(1, 2 + k) = w * tr.c(k);
    H(2 + k, 2 + k) = zero + (m * l * l * (1. + 4. * (n - 1 - k)) + rp.J);
    const double w2 = m * l * l * (2. + 4. * (n - 1 - k));
    for (int j = 0; j < k; ++j) {
      // cos(θ_j − θ_k) = c_j c_k + s_j s_k
      const T v = w2 * (tr.c(j) * tr.c(k) + tr.s(j) * tr.s(k));
      H(2 + j, 2 + k) = v;
      H(2 + k, 2 + j) = v;
    }
  }
  // Right-multiply by S (suffix sums over the θ columns, rows 0..), then left-multiply by Sᵀ (over the θ
  // rows of the θ columns).
  for (int j = n - 2; j >= 0; --j)
    for (int i = 0; i < n + 2; ++i) H(i, 2 + j) += H(i, 3 + j);
  // (Column by column, contiguous in memory: the row-wise order was 4x slower at n = 100.)
  for (int j = 0; j < n; ++j)
    for (int i = n - 2; i >= 0; --i) H(2 + i, 2 + j) += H(3 + i, 2 + j);
  H(0, 0) = zero + n * m;
  H(1, 1) = zero + n * m;
  H(0, 1) = zero;
  H(1, 0) = zero;
  for (int k = 0; k < n; ++k) {
    H(2 + k, 0) = H(0, 2 + k);
    H(2 + k, 1) = H(1, 2 + k);
  }
}

// H(q) (paper eq. 1), O(n²).
template <typename T>
MatX<T> InertiaMatrix(const RobotParams& rp, const VecX<T>& q) {
  MatX<T> H;
  InertiaMatrixInto<T>(rp, LinkTrigOf<T>(q), H);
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

// F_i (world frame) on a link moving at ṗ_i = (pix, piy) with heading (c, s): viscous + regularised Coulomb
// along e_i and ê_i (paper eq. 2's friction; FrictionParams).
template <typename T>
void LinkForce(const FrictionParams& fp, double mg, const T& c, const T& s, const T& pix, const T& piy, T& Fx,
               T& Fy) {
  const T vt = c * pix + s * piy;   // eᵀṗ_i
  const T vn = -s * pix + c * piy;  // êᵀṗ_i
  T ft = -fp.c_t * vt, fn = -fp.c_n * vn;
  if (fp.mu_t != 0.) ft -= mg * fp.mu_t * RegularisedSign<T>(vt, fp.v_reg);
  if (fp.mu_n != 0.) fn -= mg * fp.mu_n * RegularisedSign<T>(vn, fp.v_reg);
  Fx = ft * c - fn * s;
  Fy = ft * s + fn * c;
}

template <typename T>
LinkFrictionT<T> LinkFriction(const RobotParams& rp, const FrictionParams& fp, const LinkTrig<T>& tr,
                              const VecX<T>& qd) {
  const int n = static_cast<int>(qd.size()) - 2;
  const double l = rp.l;
  const VecX<T> thd = LinkAngleRates<T>(qd);
  LinkFrictionT<T> out;
  out.F.resize(2, n);
  out.torque.resize(n);
  // ṗ_i = ṗ_h − 2l Σ_{k<i} ê_k θ̇_k − l ê_i θ̇_i, accumulated front to back.
  ChainVelocity<T> chain{qd(0), qd(1)};
  const double mg = rp.m * fp.g;
  for (int i = 0; i < n; ++i) {
    const T &ci = tr.c(i), &si = tr.s(i);
    T px, py;
    chain.centre(ci, si, thd(i), l, px, py);
    LinkForce<T>(fp, mg, ci, si, px, py, out.F(0, i), out.F(1, i));
    out.torque(i) = -fp.c_theta * thd(i);
    chain.advance(ci, si, thd(i), l);
  }
  return out;
}

template <typename T>
LinkFrictionT<T> LinkFriction(const RobotParams& rp, const FrictionParams& fp, const VecX<T>& q,
                              const VecX<T>& qd) {
  return LinkFriction<T>(rp, fp, LinkTrigOf<T>(q), qd);
}

// Storage for BiasForcesInto, kept by the caller between calls: nothing is allocated once it is sized.
template <typename T>
struct BiasWorkspace {
  VecX<T> thd;                            // θ̇
  Eigen::Matrix<T, 2, Eigen::Dynamic> g;  // g_i = m a_i − F_i
};

// h(q, q̇) of paper eq. 2 into h: centrifugal terms minus the generalised friction force, with the link
// velocities, friction and centrifugal accelerations in one forward pass and the sums in one backward pass.
template <typename T, typename Qd>
void BiasForcesInto(const RobotParams& rp, const FrictionParams& fp, const LinkTrig<T>& tr, const Qd& qd,
                    VecX<T>& h, BiasWorkspace<T>& w) {
  const int n = static_cast<int>(qd.size()) - 2;
  const double m = rp.m, l = rp.l, mg = m * fp.g;
  LinkAnglesInto<T>(qd, w.thd);  // θ̇ = S [θ̇_1; φ̇]
  const VecX<T>& thd = w.thd;
  // g_i = m a_i − F_i
  w.g.resize(2, n);
  Eigen::Matrix<T, 2, Eigen::Dynamic>& g = w.g;
  // Zeros are written as 0·c(0) so that AutoDiff scalars get derivatives of the right size.
  const T zero = 0. * tr.c(0);
  T ax = zero, ay = zero;                // 2l Σ_{k<i} e_k θ̇_k²
  ChainVelocity<T> chain{qd(0), qd(1)};  // ṗ at the head end of link i
  for (int i = 0; i < n; ++i) {
    const T &ci = tr.c(i), &si = tr.s(i);
    T Fx, Fy, px, py;
    chain.centre(ci, si, thd(i), l, px, py);
    LinkForce<T>(fp, mg, ci, si, px, py, Fx, Fy);
    chain.advance(ci, si, thd(i), l);
    const T w2 = thd(i) * thd(i);
    g(0, i) = m * (ax + l * ci * w2) - Fx;
    g(1, i) = m * (ay + l * si * w2) - Fy;
    ax += 2. * l * ci * w2;
    ay += 2. * l * si * w2;
  }
  h.resize(n + 2);
  T sx = zero, sy = zero;  // Σ_{i>k} g_i
  for (int k = n - 1; k >= 0; --k) {
    // ê_k · (2 Σ_{i>k} g_i + g_k), ê = [−s, c], minus the friction torque −c_θ θ̇_k; Sᵀ: suffix sums.
    h(2 + k) = -l * (-tr.s(k) * (2. * sx + g(0, k)) + tr.c(k) * (2. * sy + g(1, k))) + fp.c_theta * thd(k);
    if (k < n - 1) h(2 + k) += h(3 + k);
    sx += g(0, k);
    sy += g(1, k);
  }
  h(0) = sx;
  h(1) = sy;
}

template <typename T>
void BiasForcesInto(const RobotParams& rp, const FrictionParams& fp, const LinkTrig<T>& tr, const VecX<T>& qd,
                    VecX<T>& h) {
  BiasWorkspace<T> w;
  BiasForcesInto<T>(rp, fp, tr, qd, h, w);
}

// h(q, q̇) of paper eq. 2.
template <typename T>
VecX<T> BiasForces(const RobotParams& rp, const FrictionParams& fp, const VecX<T>& q, const VecX<T>& qd) {
  VecX<T> h;
  BiasForcesInto<T>(rp, fp, LinkTrigOf<T>(q), qd, h);
  return h;
}

// Storage for ForwardDynamicsInto, kept by the caller between calls: nothing is allocated once it is sized.
// (At n = 100, H and its factor are 83 KB each; allocated and freed on every call, glibc returned them to
// the OS and faulted them back in, which cost more than the arithmetic.)
struct DynamicsWorkspace {
  LinkTrig<double> tr;
  BiasWorkspace<double> bias;
  Eigen::MatrixXd H;
  SmallCholesky chol;
};

// q̈ = H⁻¹(E τ − h) (paper eq. 3) into qdd, with the caller's workspace. q, q̇ and τ may be segments of a
// longer vector (η.head(k)): no copy is made.
template <typename Q, typename Qd, typename Tau>
void ForwardDynamicsInto(const RobotParams& rp, const FrictionParams& fp, const Q& q, const Qd& qd,
                         const Tau& tau, DynamicsWorkspace& w, Eigen::VectorXd& qdd) {
  const int n = static_cast<int>(q.size()) - 2;
  w.tr.c.resize(n);
  w.tr.s.resize(n);
  double th = 0.;
  for (int i = 0; i < n; ++i) {
    th += q(2 + i);  // θ_i = θ_1 + Σ_{k<i} φ_k
    w.tr.c(i) = std::cos(th);
    w.tr.s(i) = std::sin(th);
  }
  BiasForcesInto<double>(rp, fp, w.tr, qd, qdd, w.bias);
  qdd = -qdd;
  qdd.segment(3, n - 1) += tau;
  InertiaMatrixInto<double>(rp, w.tr, w.H);
  w.chol.compute(w.H);
  w.chol.solveInPlace(qdd);
}

}  // namespace snakesim

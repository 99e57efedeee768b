#include "sim/ekf_jacobian.h"

#include <algorithm>
#include <unsupported/Eigen/AutoDiff>

namespace snakesim {
namespace {

// Derivative vectors of at most this many directions live on the stack (n + k = 2n + 2 ≤ 64: n ≤ 31).
constexpr int kMaxFixedDirections = 64;

// dr = ∂r/∂(θ_1, φ, q̇), k × (n + k), of r = H(q) q̈₀ + h(q, q̇) (ekf_jacobian.h).
template <typename Der>
void ResidualJacobian(const RobotParams& rp, const FrictionParams& fp, const Eigen::VectorXd& q,
                      const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd0, Eigen::MatrixXd& dr) {
  using AD = Eigen::AutoDiffScalar<Der>;
  const int k = static_cast<int>(q.size()), n = k - 2, nd = n + k;
  VecX<AD> qa(k), qda(k);
  for (int j = 0; j < k; ++j) {
    qa(j).value() = q(j);
    qa(j).derivatives() = Der::Zero(nd);
    if (j >= 2) qa(j).derivatives()(j - 2) = 1.;
    qda(j).value() = qd(j);
    qda(j).derivatives() = Der::Unit(nd, n + j);
  }
  const VecX<AD> h = BiasForces<AD>(rp, fp, qa, qda);
  const VecX<AD> Ha = InertiaTimes<AD>(rp, qa, qdd0);
  dr.resize(k, nd);
  for (int i = 0; i < k; ++i) {
    const AD r = h(i) + Ha(i);
    dr.row(i) = r.derivatives().transpose();
  }
}

// The same dr analytically, O(n²) (ekf_jacobian.h, kAnalytic), with the caller's storage.
void ResidualJacobianAnalytic(const RobotParams& rp, const FrictionParams& fp, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd0, ResidualWorkspace& w,
                              Eigen::MatrixXd& dr) {
  const int k = static_cast<int>(q.size()), n = k - 2;
  const double m = rp.m, l = rp.l, mg = m * fp.g;
  LinkAnglesInto<double>(q, w.th);
  LinkAnglesInto<double>(qd, w.om);  // ω = θ̇ = S [θ̇_1; φ̇]
  LinkAnglesInto<double>(qdd0, w.al);
  const Eigen::VectorXd &th = w.th, &om = w.om, &al = w.al;
  // Per link: e_i, ê_i, g_i, F_i^θ, D_i; then ∂g_i/∂θ_j, ∂g_i/∂ω_j (block row i = rows 2i, 2i+1), ∂g_i/∂ṗ_h.
  w.e.resize(2, n);
  w.en.resize(2, n);
  w.g.resize(2, n);
  Eigen::Matrix2Xd &e = w.e, &en = w.en, &g = w.g;
  w.dg_th.setZero(2 * n, n);
  w.dg_om.setZero(2 * n, n);
  w.dg_v.resize(2 * n, 2);
  Eigen::MatrixXd &dg_th = w.dg_th, &dg_om = w.dg_om, &dg_v = w.dg_v;
  Eigen::Vector2d v = qd.head<2>(), a = qdd0.head<2>();  // running ṗ, p̈ at the head end of link i
  for (int i = 0; i < n; ++i) {
    e.col(i) << std::cos(th(i)), std::sin(th(i));
    en.col(i) << -e(1, i), e(0, i);
    const Eigen::Vector2d vi = v - l * om(i) * en.col(i);
    const Eigen::Vector2d ai = a + l * (-al(i) * en.col(i) + om(i) * om(i) * e.col(i));
    v -= 2. * l * om(i) * en.col(i);
    a += 2. * l * (-al(i) * en.col(i) + om(i) * om(i) * e.col(i));
    const double vt = e.col(i).dot(vi), vn = en.col(i).dot(vi);
    double ft = -fp.c_t * vt, fn = -fp.c_n * vn, dft = -fp.c_t, dfn = -fp.c_n;
    if (fp.mu_t != 0.) {
      const double s = RegularisedSign<double>(vt, fp.v_reg);
      ft -= mg * fp.mu_t * s;
      dft -= mg * fp.mu_t * (1. - s * s) / fp.v_reg;
    }
    if (fp.mu_n != 0.) {
      const double s = RegularisedSign<double>(vn, fp.v_reg);
      fn -= mg * fp.mu_n * s;
      dfn -= mg * fp.mu_n * (1. - s * s) / fp.v_reg;
    }
    g.col(i) = m * ai - (ft * e.col(i) + fn * en.col(i));
    const Eigen::Matrix2d D = dft * e.col(i) * e.col(i).transpose() + dfn * en.col(i) * en.col(i).transpose();
    dg_v.middleRows<2>(2 * i) = -D;
    for (int j = 0; j <= i; ++j) {
      const double c = j < i ? 2. * l : l;
      const Eigen::Vector2d u = m * (al(j) * e.col(j) + om(j) * om(j) * en.col(j));
      dg_th.block<2, 1>(2 * i, j) = c * (u - D * (om(j) * e.col(j)));
      dg_om.block<2, 1>(2 * i, j) = c * (2. * m * om(j) * e.col(j) + D * en.col(j));
    }
    dg_th.block<2, 1>(2 * i, i) -= (dft * vn - fn) * e.col(i) + (ft - dfn * vt) * en.col(i);  // F_i^θ
  }
  // Rows of r̄_θk from G_k = 2l Σ_{i>k} g_i + l g_k and its derivatives (suffix sums S_*).
  dr.setZero(k, n + k);  // columns: θ (0..n−1), ṗ_h (n, n+1), ω (n+2..)
  Eigen::Vector2d Sg = Eigen::Vector2d::Zero();
  w.S_th.setZero(2, n);
  w.S_om.setZero(2, n);
  Eigen::Matrix2Xd &S_th = w.S_th, &S_om = w.S_om;
  Eigen::Matrix2d S_v = Eigen::Matrix2d::Zero();
  for (int kk = n - 1; kk >= 0; --kk) {
    const Eigen::Vector2d G = 2. * l * Sg + l * g.col(kk);
    const auto enT = en.col(kk).transpose();
    dr.block(2 + kk, 0, 1, n).noalias() = -enT * (2. * l * S_th + l * dg_th.middleRows<2>(2 * kk));
    dr.block(2 + kk, n, 1, 2).noalias() = -enT * (2. * l * S_v + l * dg_v.middleRows<2>(2 * kk));
    dr.block(2 + kk, n + 2, 1, n).noalias() = -enT * (2. * l * S_om + l * dg_om.middleRows<2>(2 * kk));
    dr(2 + kk, kk) += e.col(kk).dot(G);
    dr(2 + kk, n + 2 + kk) += fp.c_theta;
    Sg += g.col(kk);
    S_th += dg_th.middleRows<2>(2 * kk);
    S_om += dg_om.middleRows<2>(2 * kk);
    S_v += dg_v.middleRows<2>(2 * kk);
  }
  dr.block(0, 0, 2, n) = S_th;  // r̄_p = Σ_i g_i
  dr.block(0, n, 2, 2) = S_v;
  dr.block(0, n + 2, 2, n) = S_om;
  // r = J_qq̄ᵀ r̄: suffix sums of the θ rows; θ = S[θ_1; φ], ω = S[θ̇_1; φ̇]: suffix sums of the columns.
  for (int r = n - 2; r >= 0; --r) dr.row(2 + r) += dr.row(3 + r);
  for (int c = n - 2; c >= 0; --c) {
    dr.col(c) += dr.col(c + 1);
    dr.col(n + 2 + c) += dr.col(n + 3 + c);
  }
}

// A M using A = [0 I; A_21 A_22]: the top block is a copy, only the bottom half is a product.
Eigen::MatrixXd TimesA(const Eigen::MatrixXd& A, const Eigen::MatrixXd& M) {
  const Eigen::Index k = A.rows() / 2;
  Eigen::MatrixXd out(A.rows(), M.cols());
  out.topRows(k) = M.bottomRows(k);
  out.bottomRows(k).noalias() = A.bottomRows(k) * M;
  return out;
}

}  // namespace

void EtaDotInto(const RobotParams& rp, const FrictionParams& fp, const Eigen::VectorXd& eta,
                const Eigen::VectorXd& tau, DynamicsWorkspace& w, Eigen::VectorXd& qdd,
                Eigen::VectorXd& out) {
  const Eigen::Index k = eta.size() / 2;
  out.resize(2 * k);
  out.head(k) = eta.tail(k);
  ForwardDynamicsInto(rp, fp, eta.head(k), eta.tail(k), tau, w, qdd);
  out.tail(k) = qdd;
}

void LineariseEtaDotInto(const RobotParams& robot, const FrictionParams& friction, const Eigen::VectorXd& eta,
                         const Eigen::VectorXd& tau, bool with_B, JacobianMethod method,
                         LinearisationWorkspace& w, EtaDotLinearisation& out) {
  const int n = robot.n, k = n + 2;
  w.q = eta.head(k);
  w.qd = eta.tail(k);
  const Eigen::VectorXd &q = w.q, &qd = w.qd;
  LinkTrigInto<double>(q, w.tr);
  InertiaMatrixInto<double>(robot, w.tr, w.Hq);
  BiasForcesInto<double>(robot, friction, w.tr, qd, w.rhs, w.bias);
  w.H.compute(w.Hq);
  const SmallCholesky& H = w.H;
  Eigen::VectorXd& rhs = w.rhs;
  rhs = -rhs;
  rhs.segment(3, n - 1) += tau;
  w.qdd = rhs;
  Eigen::VectorXd& qdd = w.qdd;
  H.solveInPlace(qdd);

  out.eta_dot.resize(2 * k);
  out.eta_dot << qd, qdd;

  Eigen::MatrixXd& dr = w.dr;
  if (method == JacobianMethod::kAnalytic) {
    ResidualJacobianAnalytic(robot, friction, q, qd, qdd, w.residual, dr);
  } else if (n + k <= kMaxFixedDirections) {
    ResidualJacobian<Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxFixedDirections, 1>>(robot, friction, q,
                                                                                          qd, qdd, dr);
  } else {
    ResidualJacobian<Eigen::VectorXd>(robot, friction, q, qd, qdd, dr);
  }
  w.X = dr;  // H⁻¹ ∂r/∂(θ_1, φ, q̇)
  Eigen::MatrixXd& X = w.X;
  H.solveInPlace(X);
  out.A.setZero(2 * k, 2 * k);
  out.A.topRightCorner(k, k).setIdentity();
  out.A.block(k, 2, k, n) = -X.leftCols(n);
  out.A.bottomRightCorner(k, k) = -X.rightCols(k);

  if (with_B) {
    w.E.setZero(k, n - 1);
    Eigen::MatrixXd& E = w.E;
    E.bottomRows(n - 1).setIdentity();
    out.B.setZero(2 * k, n - 1);
    H.solveInPlace(E);
    out.B.bottomRows(k) = E;
  } else {
    out.B.resize(0, n - 1);
  }
}

EtaDotLinearisation LineariseEtaDot(const RobotParams& robot, const FrictionParams& friction,
                                    const Eigen::VectorXd& eta, const Eigen::VectorXd& tau, bool with_B,
                                    JacobianMethod method) {
  LinearisationWorkspace w;
  EtaDotLinearisation out;
  LineariseEtaDotInto(robot, friction, eta, tau, with_B, method, w, out);
  return out;
}

Eigen::MatrixXd JacobianOfEtaDot(const RobotParams& robot, const FrictionParams& friction,
                                 const Eigen::VectorXd& eta, const Eigen::VectorXd& tau,
                                 JacobianMethod method) {
  return LineariseEtaDot(robot, friction, eta, tau, false, method).A;
}

DiscreteTransition PropagateEta(const RobotParams& robot, const FrictionParams& friction,
                                const Eigen::VectorXd& eta, const Eigen::VectorXd& tau, double T_c,
                                int substeps, TransitionJacobian kind, JacobianMethod method) {
  PropagationWorkspace w;
  DiscreteTransition out;
  PropagateEtaInto(robot, friction, eta, tau, T_c, substeps, kind, method, w, out);
  return out;
}

void EtaDotRk4StagesInto(const RobotParams& robot, const FrictionParams& friction, const Eigen::VectorXd& x,
                         const Eigen::VectorXd& tau, double h, const Eigen::VectorXd& k1,
                         PropagationWorkspace& w) {
  Rk4StagesInto([&](const Eigen::VectorXd& at,
                    Eigen::VectorXd& k) { EtaDotInto(robot, friction, at, tau, w.dynamics, w.qdd, k); },
                x, h, k1, w.rk4);
}

void PropagateEtaInto(const RobotParams& robot, const FrictionParams& friction, const Eigen::VectorXd& eta,
                      const Eigen::VectorXd& tau, double T_c, int substeps, TransitionJacobian kind,
                      JacobianMethod method, PropagationWorkspace& w, DiscreteTransition& out) {
  const int s = std::max(1, substeps);
  const double h = T_c / s;
  const Eigen::Index N = eta.size();
  out.eta = eta;
  if (!(kind == TransitionJacobian::kEuler && s == 1)) {
    out.A_bottom.resize(0, 0);
    out.h = 0.;
  }
  EtaDotLinearisation& l1 = w.l1;
  Eigen::MatrixXd& Fj = w.Fj;
  for (int j = 0; j < s; ++j) {
    const Eigen::VectorXd& x = out.eta;
    LineariseEtaDotInto(robot, friction, x, tau, j == 0, method, w.linearisation, l1);
    if (j == 0) out.B = l1.B;
    const Eigen::VectorXd& k1 = l1.eta_dot;
    if (kind == TransitionJacobian::kEuler) {
      EtaDotRk4StagesInto(robot, friction, x, tau, h, k1, w);
      Fj.setIdentity(N, N);  // F_j = I + h A
      Fj += h * l1.A;
      if (s == 1) {
        out.A_bottom = l1.A.bottomRows(N / 2);
        out.h = h;
      }
    } else {
      const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(N, N);
      // The stages with their linearisations: K_s = ∂k_s/∂x by the chain rule through the stage points.
      EtaDotLinearisation ls[3];
      int stage = 0;
      Rk4StagesInto(
          [&](const Eigen::VectorXd& at, Eigen::VectorXd& k) {
            ls[stage] = LineariseEtaDot(robot, friction, at, tau, false, method);
            k = ls[stage++].eta_dot;
          },
          x, h, k1, w.rk4);
      const EtaDotLinearisation &l2 = ls[0], &l3 = ls[1], &l4 = ls[2];
      const Eigen::MatrixXd& K1 = l1.A;
      const Eigen::MatrixXd K2 = l2.A + 0.5 * h * TimesA(l2.A, K1);
      const Eigen::MatrixXd K3 = l3.A + 0.5 * h * TimesA(l3.A, K2);
      const Eigen::MatrixXd K4 = l4.A + h * TimesA(l4.A, K3);
      Fj = I + (h / 6.) * (K1 + 2. * K2 + 2. * K3 + K4);
    }
    Rk4Advance(out.eta, h, k1, w.rk4);
    if (j == 0) {
      out.F = Fj;
    } else {
      w.FF.noalias() = Fj * out.F;
      out.F.swap(w.FF);
    }
  }
}

}  // namespace snakesim

#include "sim/snake_model.h"

namespace snakesim {

Eigen::MatrixXd SnakeModel::E() const {
  const int n = robot_.n;
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(n + 2, n - 1);
  e.bottomRows(n - 1).setIdentity();
  return e;
}

Eigen::VectorXd SnakeModel::f(const Eigen::VectorXd& eta) const {
  const int k = dof();
  const Eigen::VectorXd q = eta.head(k), qd = eta.tail(k);
  Eigen::VectorXd out(2 * k);
  out.head(k) = qd;
  out.tail(k) = H(q).ldlt().solve(-h(q, qd));
  return out;
}

Eigen::MatrixXd SnakeModel::B(const Eigen::VectorXd& eta) const {
  const int k = dof();
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(2 * k, robot_.n - 1);
  out.bottomRows(k) = H(eta.head(k)).ldlt().solve(E());
  return out;
}

Eigen::VectorXd SnakeModel::eta_dot(const Eigen::VectorXd& eta, const Eigen::VectorXd& tau) const {
  Eigen::VectorXd out;
  eta_dot_into(eta, tau, out);
  return out;
}

void SnakeModel::eta_dot_into(const Eigen::VectorXd& eta, const Eigen::VectorXd& tau,
                              Eigen::VectorXd& out) const {
  const int k = dof();
  out.resize(2 * k);
  out.head(k) = eta.tail(k);
  ForwardDynamicsInto(robot_, friction_, eta.head(k), eta.tail(k), tau, ws_, qdd_);
  out.tail(k) = qdd_;
}

void SnakeModel::LockReactionInto(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                  const JointMask& locked, Eigen::VectorXd& tau) const {
  const int k = dof(), nj = robot_.n - 1;
  std::vector<int> L;
  for (int j = 0; j < nj && j < static_cast<int>(locked.size()); ++j)
    if (locked[j]) L.push_back(j);
  if (L.empty()) return;
  Eigen::MatrixXd H(k, k);
  Eigen::VectorXd b(k);
  H_and_h(q, qd, H, b);  // b = h
  for (int j = 0; j < nj; ++j)
    if (!(j < static_cast<int>(locked.size()) && locked[j])) b(3 + j) -= tau(j);  // b = h − E τ_A
  const Eigen::LLT<Eigen::MatrixXd> llt(H);
  const Eigen::VectorXd z = llt.solve(b);
  const int m = static_cast<int>(L.size());
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(k, m);
  for (int c = 0; c < m; ++c) C(3 + L[c], c) = 1.;
  const Eigen::MatrixXd HiC = llt.solve(C);
  Eigen::MatrixXd S(m, m);
  Eigen::VectorXd zL(m);
  for (int a = 0; a < m; ++a) {
    zL(a) = z(3 + L[a]);
    for (int c = 0; c < m; ++c) S(a, c) = HiC(3 + L[a], c);
  }
  const Eigen::VectorXd tau_L = S.llt().solve(zL);
  for (int c = 0; c < m; ++c) tau(L[c]) = tau_L(c);
}

std::vector<LinkPose> SnakeModel::links(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
  const int n = robot_.n;
  const double l = robot_.l;
  const Eigen::VectorXd th = LinkAngles<double>(q), thd = LinkAngleRates<double>(qd);
  std::vector<LinkPose> out(n);
  Eigen::Vector2d p(q(0), q(1));              // running head end of link i
  ChainVelocity<double> chain{qd(0), qd(1)};  // and its velocity
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d e(std::cos(th(i)), std::sin(th(i)));
    out[i].p = p - l * e;
    chain.centre(e.x(), e.y(), thd(i), l, out[i].v.x(), out[i].v.y());
    out[i].theta = th(i);
    out[i].omega = thd(i);
    p -= 2. * l * e;
    chain.advance(e.x(), e.y(), thd(i), l);
  }
  return out;
}

}  // namespace snakesim

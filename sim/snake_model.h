#pragma once
// The analytic snake model in double precision (paper eqs. 1-5; derivation in sim/snake_dynamics.h).
//
//   H(q) q̈ + h(q, q̇) = E τ,   η̇ = f(η) + B(η) τ,   f = [q̇; −H⁻¹h],   B = [0; H⁻¹E].
//   (The energy and momentum checks, T = ½ q̇ᵀ H q̇ and Q_f, live with their tests:
//   tests/test_snake_model.cpp.)
#include <Eigen/Dense>
#include <vector>

#include "sim/joint_mask.h"
#include "sim/robot.h"
#include "sim/snake_dynamics.h"
#include "sim/state.h"

namespace snakesim {

// Where each link is, for drawing and for comparing plants: centre, angle, velocity of the centre.
struct LinkPose {
  Eigen::Vector2d p;  // centre of link i
  double theta;       // θ_i
  Eigen::Vector2d v;  // ṗ_i
  double omega;       // θ̇_i
};

class SnakeModel {
 public:
  SnakeModel(const RobotParams& robot, const FrictionParams& friction) : robot_(robot), friction_(friction) {}

  const RobotParams& robot() const { return robot_; }
  const FrictionParams& friction() const { return friction_; }
  int n() const { return robot_.n; }
  int dof() const { return robot_.n + 2; }

  Eigen::MatrixXd H(const Eigen::VectorXd& q) const { return InertiaMatrix<double>(robot_, q); }
  Eigen::VectorXd h(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
    return BiasForces<double>(robot_, friction_, q, qd);
  }
  // H(q) and h(q, q̇) together (the links' cos and sin computed once), into the caller's storage.
  // (No allocation once H, h and the model's workspace are sized.)
  void H_and_h(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, Eigen::MatrixXd& H,
               Eigen::VectorXd& h) const {
    LinkTrigInto<double>(q, ws_.tr);
    InertiaMatrixInto<double>(robot_, ws_.tr, H);
    BiasForcesInto<double>(robot_, friction_, ws_.tr, qd, h, ws_.bias);
  }
  // E = [0_{3×(n−1)}; I_{n−1}]
  Eigen::MatrixXd E() const;
  Eigen::VectorXd qdd(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& tau) const {
    Eigen::VectorXd out;
    ForwardDynamicsInto(robot_, friction_, q, qd, tau, ws_, out);
    return out;
  }
  // f(η), B(η) of paper eq. 5.
  Eigen::VectorXd f(const Eigen::VectorXd& eta) const;
  Eigen::MatrixXd B(const Eigen::VectorXd& eta) const;
  // η̇ = f + Bτ, without forming B.
  Eigen::VectorXd eta_dot(const Eigen::VectorXd& eta, const Eigen::VectorXd& tau) const;
  // The same into out (no allocation once out and the model's workspace are sized).
  void eta_dot_into(const Eigen::VectorXd& eta, const Eigen::VectorXd& tau, Eigen::VectorXd& out) const;

  // The torques that locked joints L carry (docs/model.md eq. L2's reaction λ), given the others' torques:
  //   τ_L = (CᵀH⁻¹C)⁻¹ CᵀH⁻¹ (h − E τ_A),
  // which makes this model's q̈_L = 0 at (q, q̇): tau's L entries are replaced (the estimator's model, which
  // has no constraint, is told the lock's reaction as the joint's torque).
  void LockReactionInto(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const JointMask& locked,
                        Eigen::VectorXd& tau) const;

  std::vector<LinkPose> links(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;
  std::vector<LinkPose> links(const State& s) const { return links(s.q, s.qd); }

 private:
  RobotParams robot_;
  FrictionParams friction_;
  mutable DynamicsWorkspace ws_;  // storage of qdd(), H_and_h(), eta_dot() (one thread at a time)
  mutable Eigen::VectorXd qdd_;   // eta_dot_into()'s q̈
};

}  // namespace snakesim

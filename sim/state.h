#pragma once
// Plain data exchanged between plant, controller, estimator and logger.
//
//   q = [x_h, y_h, θ_1, φ_1 … φ_{n−1}]ᵀ ∈ R^{n+2},  η = [qᵀ q̇ᵀ]ᵀ (paper Sec. II, model.md "Coordinates").
#include <Eigen/Core>

namespace snakesim {

struct State {
  Eigen::VectorXd q;   // [x_h, y_h, θ_1, φ_1 … φ_{n−1}]
  Eigen::VectorXd qd;  // q̇

  State() = default;
  explicit State(int n) : q(Eigen::VectorXd::Zero(n + 2)), qd(Eigen::VectorXd::Zero(n + 2)) {}
  int links() const { return static_cast<int>(q.size()) - 2; }
  Eigen::VectorXd eta() const {
    Eigen::VectorXd e(2 * q.size());
    e << q, qd;
    return e;
  }
  static State FromEta(const Eigen::VectorXd& eta) {
    State s;
    const Eigen::Index k = eta.size() / 2;
    s.q = eta.head(k);
    s.qd = eta.tail(k);
    return s;
  }
};

// What the actuators are told for one control period. In `torque` mode tau is applied as is; in `servo`
// mode each joint motor tracks servo_speed with |torque| ≤ servo_max_torque (paper Sec. VI).
struct ActuatorCommand {
  Eigen::VectorXd tau;               // joint torques τ [N m], n−1
  Eigen::VectorXd servo_speed;       // commanded φ̇ [rad/s], n−1 (servo mode only)
  Eigen::VectorXd servo_max_torque;  // motor torque limits [N m], n−1 (servo mode only)
};

}  // namespace snakesim

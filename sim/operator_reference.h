#pragma once
#include <memory>
// The operator's reference: "a trajectory specified by velocity commands from the operator" (paper Sec. V).
// A unicycle integrated from the commanded forward speed u and turn rate ω:
//   ẋ^r = u cos θ^r,  ẏ^r = u sin θ^r,  θ̇^r = ω,   so ẇ^r = [u cos θ^r, u sin θ^r, ω]ᵀ,
// integrated exactly over each control step (arcs of radius u/ω). A steady command traces a circle of
// radius |u/ω|. In target mode the commands steer towards a point: ω = k_θ wrap(atan2(Δy, Δx) − θ^r),
// u = min(u_max, k_p |Δp|) · max(0, cos(heading error)).
#include <Eigen/Core>

#include "sim/reference.h"

namespace snakesim {

struct OperatorCommand {
  double speed = 0.;      // u [m/s]
  double turn_rate = 0.;  // ω [rad/s], counter-clockwise positive
};

struct OperatorTargetGains {
  double k_theta = 0.5;    // [1/s]
  double k_p = 0.2;        // [1/s]
  double max_speed = 0.1;  // [m/s]
};

class OperatorReference : public Reference {
 public:
  explicit OperatorReference(const Eigen::Vector3d& w0 = Eigen::Vector3d::Zero(), double t0 = 0.)
      : w_(w0), t_(t0) {}
  RefSample sample(double t) override;
  std::string name() const override { return "operator"; }
  std::unique_ptr<Reference> clone() const override { return std::make_unique<OperatorReference>(*this); }

  void set_command(const OperatorCommand& c) {
    cmd_ = c;
    target_mode_ = false;
  }
  const OperatorCommand& command() const { return cmd_; }
  void set_target(const Eigen::Vector2d& p, const OperatorTargetGains& g = {}) {
    target_ = p;
    gains_ = g;
    target_mode_ = true;
  }
  void clear_target() { target_mode_ = false; }
  bool target_mode() const { return target_mode_; }
  const Eigen::Vector2d& target() const { return target_; }
  // Restart the reference at pose w at time t (e.g. at the head's pose when switching to it).
  void reset_at(const Eigen::Vector3d& w, double t) {
    w_ = w;
    t_ = t;
  }
  const Eigen::Vector3d& pose() const { return w_; }

 private:
  void update_target_command();
  Eigen::Vector3d w_;
  double t_;
  OperatorCommand cmd_;
  bool target_mode_ = false;
  Eigen::Vector2d target_ = Eigen::Vector2d::Zero();
  OperatorTargetGains gains_;
};

}  // namespace snakesim

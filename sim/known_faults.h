#pragma once
// What the controller and the estimator are told about the joints (plain data, per control step). The
// Simulation makes it in one place (Simulation::known_faults_at: today an oracle told at the failure time);
// a fault detector replaces that function.
//
//   free            τ_i ≡ 0: column i of B removed (paper eqs. 10-13)
//   locked          φ̇_i ≡ 0 at lock_angle(i): the constrained model, τ_i no decision variable
//                   (sim/cost_descent_controller.h, docs/model.md eqs. L1-L7)
//   torque_scale    applied τ_i = torque_scale(i) × commanded (1 = healthy): the controller divides by it
//   sensor_dropped  y_i is not used by the estimator (a free joint's angle is lost, paper Sec. IV; a locked
//                   joint's is still measured)
// An empty mask or vector means "none" / "1" for every joint, so a test or a bench can pass KnownFaults{}.
#include <Eigen/Core>

#include "sim/joint_mask.h"

namespace snakesim {

struct KnownFaults {
  JointMask free;
  JointMask locked;
  Eigen::VectorXd lock_angle;    // [rad], where locked (else unused)
  Eigen::VectorXd torque_scale;  // 1 = healthy
  JointMask sensor_dropped;

  bool is_free(int j) const { return j < static_cast<int>(free.size()) && free[j]; }
  bool is_locked(int j) const { return j < static_cast<int>(locked.size()) && locked[j]; }
  bool is_dropped(int j) const { return j < static_cast<int>(sensor_dropped.size()) && sensor_dropped[j]; }
  double scale(int j) const { return j < torque_scale.size() ? torque_scale(j) : 1.; }
  // Powered and free to move: a decision variable of the controller.
  bool actuated(int j) const { return !is_free(j) && !is_locked(j) && scale(j) > 0.; }
  bool any_locked() const { return CountFailed(locked) > 0; }
  // Everything healthy, sized for `joints` joints (no allocation when already sized).
  void clear(int joints) {
    free.assign(joints, false);
    locked.assign(joints, false);
    lock_angle.setZero(joints);
    torque_scale.setOnes(joints);
    sensor_dropped.assign(joints, false);
  }
  // Only free joints, from a mask (the paper's case): what `JointMask failed` meant before.
  static KnownFaults FreeJoints(const JointMask& failed) {
    KnownFaults k;
    k.clear(static_cast<int>(failed.size()));
    k.free = failed;
    k.sensor_dropped = failed;
    return k;
  }
  bool operator==(const KnownFaults& o) const {
    const auto same = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
      return a.size() == b.size() && (a.array() == b.array()).all();
    };
    return free == o.free && locked == o.locked && same(lock_angle, o.lock_angle) &&
           same(torque_scale, o.torque_scale) && sensor_dropped == o.sensor_dropped;
  }
  bool operator!=(const KnownFaults& o) const { return !(*this == o); }
};

}  // namespace snakesim

#include "sim/plant.h"

#include <algorithm>

namespace snakesim {

const EnumTable<PlantType>& PlantTypes() {
  static const EnumTable<PlantType> table = {
      {PlantType::kBox2d, "box2d", "a Box2D world: contacts, obstacles, joint stops, drags, servos"},
      {PlantType::kModel, "model", "the analytic model (paper eqs. 1-5) integrated with RK4"},
  };
  return table;
}

const EnumTable<Actuation>& Actuations() {
  static const EnumTable<Actuation> table = {
      {Actuation::kTorque, "torque", "the joint torques are applied as commanded"},
      {Actuation::kServo, "servo",
       "joint motors track a speed with a torque cap (paper Sec. VI; box2d only)"},
  };
  return table;
}

const char* ToString(PlantType t) { return NameOf(PlantTypes(), t); }
const char* ToString(Actuation a) { return NameOf(Actuations(), a); }

double JointConditions::applied(int j, double tau) const {
  if (is_free(j)) return 0.;
  if (j >= torque_scale.size()) return tau;
  const double s = torque_scale(j);
  if (s == 1. && !(torque_limit(j) < std::numeric_limits<double>::infinity())) return tau;
  return std::clamp(s * tau, -torque_limit(j), torque_limit(j));
}

bool JointConditions::operator==(const JointConditions& o) const {
  const auto same = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return a.size() == b.size() && (a.array() == b.array()).all();
  };
  return free == o.free && locked == o.locked && same(lock_angle, o.lock_angle) &&
         same(torque_scale, o.torque_scale) && same(torque_limit, o.torque_limit);
}

std::string Plant::set_perturbation(const std::optional<Perturbation>& p) {
  if (!p) return "";
  return "dragging needs the Box2D plant (the " + name() + " plant of eqs. 1-5 has no external forces)";
}

std::string Plant::set_obstacles(const std::vector<Obstacle>&) {
  return "obstacles need the Box2D plant (the " + name() + " plant has no contacts)";
}

std::string Plant::set_joint_limits(bool, double) {
  return "joint stops need the Box2D plant (the " + name() + " plant has none)";
}

}  // namespace snakesim

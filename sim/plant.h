#pragma once
// The plant: what the controller acts on. Two implementations share this interface:
//   ModelPlant  — the analytic model (paper eqs. 1-5) integrated with RK4 at the plant step;
//   Box2dPlant  — a Box2D 2.4 world with per-link anisotropic ground friction.
// MakePlant (sim/factories.h) builds one. Both take joint commands for one plant step and report q, q̇ in the
// model's coordinates (model.md).
#include <Eigen/Core>
#include <memory>
#include <string>

#include "sim/robot.h"
#include "sim/state.h"

namespace snakesim {

enum class PlantType { kBox2d, kModel };
enum class Actuation { kTorque, kServo };

struct Box2dOptions {
  int velocity_iterations = 20;  // Box2D solver iterations per step; 20 keeps a 10-link chain stiff
  int position_iterations = 4;   // at least 1, or the chain comes apart
  bool joint_limits = false;     // revolute limits on φ (off, as in the paper's model)
  double joint_limit = 1.5707963267948966;  // |φ_i| ≤ joint_limit [rad] when joint_limits is on
};

struct PlantOptions {
  PlantType type = PlantType::kBox2d;
  Actuation actuation = Actuation::kTorque;
  double dt = 1e-3;  // plant step [s]
  Box2dOptions box2d;
};

class Plant {
 public:
  virtual ~Plant() = default;
  virtual void reset(const State& s) = 0;
  // Advance one plant step of length dt under the command (torque or servo, per the plant's actuation).
  virtual void step(const ActuatorCommand& cmd, double dt) = 0;
  // The state now, into s (no allocation once s has n links: the Simulation's per-step path).
  virtual void state_into(State& s) const = 0;
  State state() const {
    State s;
    state_into(s);
    return s;
  }
  // Joint torques the plant actually applied during the last step (servo: the motors' torques).
  virtual const Eigen::VectorXd& applied_torque() const = 0;
  virtual const RobotParams& robot() const = 0;
  virtual const FrictionParams& friction() const = 0;
  virtual std::string name() const = 0;
};

const char* ToString(PlantType t);
const char* ToString(Actuation a);

}  // namespace snakesim

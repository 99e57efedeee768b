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
#include "sim/world.h"

namespace snakesim {

enum class PlantType { kBox2d, kModel };
enum class Actuation { kTorque, kServo };

struct Box2dOptions {
  // Solver effort. 0 = the rule of Box2dSolverRule (sim/box2d_plant.h), which follows n and the step.
  int velocity_iterations = 0;  // Box2D velocity iterations per world step
  int position_iterations = 0;  // position iterations per world step (at least 1, or the chain comes apart)
  int substeps = 0;             // world steps of dt / substeps per plant step
  bool joint_limits = false;    // revolute limits on φ (off, as in the paper's model)
  double joint_limit = 1.5707963267948966;  // |φ_i| ≤ joint_limit [rad] when joint_limits is on
  // Non-adjacent links collide (a box of 2l × link_width per link); adjacent links never do (they share a
  // joint). On for new scenarios; the paper's scenarios turn it off (their model has no contacts).
  bool self_collision = true;
  double link_width = 0.04;  // [m], the links' collision shape across the body (self_collision, obstacles)
};

struct PlantOptions {
  PlantType type = PlantType::kBox2d;
  Actuation actuation = Actuation::kTorque;
  double dt = 1e-3;  // plant step [s]
  Box2dOptions box2d;
  WorldSpec world;  // obstacles (box2d only: the model plant has no contacts) and contact friction
};

class Plant;

// A plant's complete state between two steps, from which restore() builds a plant that steps to the same
// bits as the one it was taken from would (keyframes: session/keyframes.h).
class PlantSnapshot {
 public:
  virtual ~PlantSnapshot() = default;
  virtual std::unique_ptr<Plant> restore() const = 0;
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
  // Norm of the contact force on each link during the last step (n values, N; 0 without contacts, always 0
  // on the model plant), world.h.
  virtual const Eigen::VectorXd& contact_force() const = 0;
  virtual const RobotParams& robot() const = 0;
  virtual const FrictionParams& friction() const = 0;
  virtual std::string name() const = 0;
  // The state to rebuild this plant exactly, or nullptr if this plant cannot give it (then a session
  // resumes by resimulating from t = 0).
  virtual std::unique_ptr<PlantSnapshot> snapshot() const { return nullptr; }
};

const char* ToString(PlantType t);
const char* ToString(Actuation a);

}  // namespace snakesim

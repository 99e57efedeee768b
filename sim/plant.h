#pragma once
// The plant: what the controller acts on. Two implementations share this interface:
//   ModelPlant  — the analytic model (paper eqs. 1-5) integrated with RK4 at the plant step;
//   Box2dPlant  — a Box2D 2.4 world with per-link anisotropic ground friction.
// MakePlant (sim/factories.h) builds one. Both take joint commands for one plant step and report q, q̇ in the
// model's coordinates (model.md).
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/enum_table.h"
#include "sim/joint_mask.h"
#include "sim/perturbation.h"
#include "sim/robot.h"
#include "sim/state.h"
#include "sim/world.h"

namespace snakesim {

enum class PlantType { kBox2d, kModel };
enum class Actuation { kTorque, kServo };
const EnumTable<PlantType>& PlantTypes();  // "box2d", "model"
const EnumTable<Actuation>& Actuations();  // "torque", "servo"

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

// What each joint's actuator and bearing do, set on the plant between steps (Simulation, from the failures
// of sim/failures.h) and applied exactly by both plants:
//   free    τ_i = 0 (servo: no motor torque);
//   locked  φ̇_i = 0 and φ_i = lock_angle(i): model plant, the holonomic constraint in the equations of
//           motion (reduced coordinates, docs/model.md eqs. L1-L6); Box2D, the revolute joint's limits
//           closed at lock_angle. Locking a moving joint is an inelastic jam (eq. L5). The commanded torque
//           still acts on the two links, and the joint's reaction holds it;
//   weak    applied τ_i = clamp(torque_scale(i) τ_i, ±torque_limit(i)) (servo: the motor's torque cap alike).
// Empty masks and vectors mean every joint healthy.
struct JointConditions {
  JointMask free;
  JointMask locked;
  Eigen::VectorXd lock_angle;    // [rad]
  Eigen::VectorXd torque_scale;  // 1 = healthy
  Eigen::VectorXd torque_limit;  // [N m], +inf = none

  bool is_free(int j) const { return j < static_cast<int>(free.size()) && free[j]; }
  bool is_locked(int j) const { return j < static_cast<int>(locked.size()) && locked[j]; }
  void clear(int joints) {
    free.assign(joints, false);
    locked.assign(joints, false);
    lock_angle.setZero(joints);
    torque_scale.setOnes(joints);
    torque_limit.setConstant(joints, std::numeric_limits<double>::infinity());
  }
  // The torque the actuator of joint j delivers for a command tau.
  double applied(int j, double tau) const;
  bool operator==(const JointConditions& o) const;
  bool operator!=(const JointConditions& o) const { return !(*this == o); }
};

// What a plant can do beyond eqs. 1-5, so that callers ask instead of casting to a plant type.
struct PlantFeatures {
  bool contacts = false;         // link-link and link-obstacle contacts, contact_force()
  bool obstacles = false;        // set_obstacles()
  bool external_forces = false;  // set_perturbation() (a drag)
  bool joint_stops = false;      // set_joint_limits()
  bool locks = true;             // JointConditions::locked
  bool servo = false;            // Actuation::kServo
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
  virtual PlantFeatures features() const = 0;

  // The joints' conditions from the next step on (a reset() keeps them; the Simulation sets them again).
  virtual void set_joint_conditions(const JointConditions& c) = 0;
  const JointConditions& joint_conditions() const { return conditions_; }

  // A drag (sim/perturbation.h) from the next step on, until cleared (nullopt) or reset(): "" or what is
  // wrong (then nothing changes). Plants without external forces refuse one.
  virtual std::string set_perturbation(const std::optional<Perturbation>& p);
  virtual const std::optional<Perturbation>& perturbation() const { return no_perturbation_; }
  virtual double perturbation_work() const { return 0.; }  // its work over the last step [J]
  // Static obstacles from now on (sim/world.h): "" or why not.
  virtual std::string set_obstacles(const std::vector<Obstacle>& obstacles);
  // Joint stops |φ_i| ≤ limit from now on: "" or why not.
  virtual std::string set_joint_limits(bool on, double limit);

 protected:
  JointConditions conditions_;

 private:
  std::optional<Perturbation> no_perturbation_;
};

const char* ToString(PlantType t);
const char* ToString(Actuation a);

}  // namespace snakesim

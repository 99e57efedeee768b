#pragma once
// The Box2D 2.4 plant: n rigid links in a zero-gravity world, revolute joints at the shared link ends, and
// per-link ground friction applied as external forces every step (model.md, viscous + regularised Coulomb):
//   F_i = −c_t (eᵀv_i) e − c_n (êᵀv_i) ê − m g (μ_t sgn(eᵀv_i) e + μ_n sgn(êᵀv_i) ê),  torque −c_θ ω_i,
// with v_i the velocity of the link's geometric centre. Joint torque τ_i acts +τ_i on link i+1 and −τ_i on
// link i. Servo actuation uses the revolute motor: speed φ̇_i^cmd, max torque per joint.
//
// Bodies (0 = head link): the body origin is the link's geometric centre, local x along e(θ_i) (tail → head),
// head end at local (+l, 0). Mass m with its centre at local (d, 0), d = RobotParams::com_offset, and inertia
// J about that centre (Box2D is given I = J + m d² about the origin). Each link has one box fixture, 2l ×
// link_width, of density 0 (the mass data above is set by hand) when it can touch something: other links
// (self_collision; adjacent links are filtered out by the joint's collideConnected = false) or the world's
// obstacles (static bodies, sim/world.h), with friction μ_c = contact_friction. Ground friction acts at the
// geometric centre (the wheels). Joint i joins body i (A, anchor (−l, 0)) and body i+1
// (B, anchor (+l, 0)) with reference angle 0, so GetJointAngle() = θ_B − θ_A = φ_i.
//
// Box2D integrates in float with semi-implicit Euler (v⁺ = v + dt M⁻¹(F + constraint impulses), x⁺ = x +
// dt v⁺). To keep float coordinates small, each reset puts Box2D's origin at the head and its zero angle at
// the multiple of 2π nearest θ_1, and step() moves the origin to the head (b2World::ShiftOrigin) whenever the
// head is over 1 m from it; the offsets are kept in double and added back in state(). Body angles are not
// re-wrapped during a run (the float resolution of an angle of 100 rad is ~1e-5 rad).
//
// Joint conditions (sim/plant.h): free and weak joints scale the torque (servo: the motor's cap). A locked
// joint's revolute joint is replaced by a rigid b2WeldJoint (stiffness 0) at the same anchors with the lock
// angle as its reference angle; unlocking puts the revolute joint back (with the stops of plant.box2d). Why
// not the revolute joint's limits closed at the lock angle, lower = upper: Box2D 2.4.1 solves them as two
// one-sided limits with a speculative term each (b2RevoluteJoint::SolveVelocityConstraints: Cdot +
// max(C, 0)/dt), so with an angle error e any rate in [−e/dt, 0] satisfies both, and the float angle error
// of a few 1e-6 rad let φ̇_i reach 4.5e-3 rad/s (measured, tests/test_failure_modes.cpp); the weld solves the
// point and the angle together with no slack (Cdot = 0 in its 3 × 3 block). Measured drift in docs/model.md.
#include <box2d/box2d.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/box2d_world_state.h"
#include "sim/perturbation.h"
#include "sim/plant.h"

namespace snakesim {

// The solver settings a plant step uses: the options' values where they are > 0, else the rule
//   substeps = (n ≤ 25 ? 1 : max(⌈2n / 25⌉, ⌈n² / 1250⌉)) · ⌈dt / 1 ms⌉ (4, 8, 32 at n = 50, 100, 200),
//   velocity_iterations = 20,  position_iterations = 4,
// measured in docs/model.md ("Long bodies on Box2D"): n ≤ 25 at 1 ms keeps the settings every earlier
// result was computed with (one world step, 20 + 4 iterations).
struct Box2dSolver {
  int substeps = 1, velocity_iterations = 20, position_iterations = 4;
};
Box2dSolver Box2dSolverRule(const Box2dOptions& o, int n, double dt);

class Box2dPlant : public Plant {
 public:
  Box2dPlant(const RobotParams& robot, const FrictionParams& friction, const PlantOptions& options);
  ~Box2dPlant() override;
  void reset(const State& s) override;
  void step(const ActuatorCommand& cmd, double dt) override;
  void state_into(State& s) const override;
  const Eigen::VectorXd& applied_torque() const override { return applied_; }
  const Eigen::VectorXd& contact_force() const override { return contact_; }
  const RobotParams& robot() const override { return robot_; }
  const FrictionParams& friction() const override { return friction_; }
  std::string name() const override { return "box2d"; }
  // The world to the last bit (sim/box2d_world_state.h), with the plant's own state (float frame, drag,
  // last step's torques and contact forces).
  std::unique_ptr<PlantSnapshot> snapshot() const override;
  PlantFeatures features() const override;
  void set_joint_conditions(const JointConditions& c) override;
  // The drag (sim/perturbation.h) from the next step on, until cleared (nullopt) or reset(). Returns "" or
  // what is wrong with it (then nothing changes).
  std::string set_perturbation(const std::optional<Perturbation>& p) override;
  const std::optional<Perturbation>& perturbation() const override { return perturbation_; }
  double perturbation_work() const override { return perturbation_work_; }  // over the last step [J]
  // The world's obstacles from now on (the app's obstacle tool: add, move, delete live): the static bodies
  // are replaced by these (the links get their collision boxes if they had none). Returns "" or what is wrong
  // with them (ValidateWorld, sim/world.h; then nothing changes). A reset() keeps them.
  std::string set_obstacles(const std::vector<Obstacle>& obstacles) override;
  // Joint stops (plant.box2d.joint_limits, joint_limit) from now on, on every revolute joint that is not
  // locked; a reset() keeps them. "" or why not (limit outside (0, π]).
  std::string set_joint_limits(bool on, double limit) override;

 private:
  friend struct Box2dPlantSnapshot;
  void build(const State& s);
  // The world in the float frame (origin, angle0), the links at state *at (straight at the origin if null).
  void build_frame(const Eigen::Vector2d& origin, double angle0, const State* at = nullptr);
  std::vector<b2Body*> bodies() const;  // links_, then obstacles_
  // Joint i as its condition says: a revolute joint (with the stops of plant.box2d, and its motor in servo
  // mode), or a rigid weld at the lock angle when locked (replacing whichever it had).
  void make_joint(int i);
  void apply_friction();
  // The drag's spring force at its point (plant.h), for the coming world step; returns F · ṗ now [W].
  double apply_perturbation();
  double perturbation_power() const;
  void build_world_shapes();
  void add_link_shape(b2Body* body, int index);
  // Adds each touching contact's impulses (normal and tangent, world frame) to impulse_ (per link).
  void accumulate_contact_impulses();

  RobotParams robot_;
  FrictionParams friction_;
  PlantOptions options_;
  std::unique_ptr<b2World> world_;
  std::vector<b2Body*> links_;
  std::vector<b2RevoluteJoint*> joints_;  // null where welded
  std::vector<b2WeldJoint*> welds_;       // the locked joints' welds, null elsewhere
  std::vector<b2Body*> obstacles_;        // the static bodies of options_.world.obstacles, in order
  Eigen::VectorXd applied_;
  Eigen::VectorXd contact_;   // ‖contact force‖ per link over the last step [N]
  Eigen::Matrix2Xd impulse_;  // Σ contact impulses per link over the last step [N s]
  Box2dSolver solver_;
  double solver_dt_ = -1.;                            // the dt solver_ was chosen for
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();  // world position of Box2D's origin [m]
  double angle0_ = 0.;                                // world angle of Box2D's zero angle, k·2π [rad]
  std::optional<Perturbation> perturbation_;
  Eigen::Vector2d perturbation_force_ = Eigen::Vector2d::Zero();  // F of the current world step [N]
  double perturbation_work_ = 0.;                                 // over the last step [J]
};

}  // namespace snakesim

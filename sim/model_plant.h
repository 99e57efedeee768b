#pragma once
// The analytic model as a plant: η̇ = f(η) + B(η)τ (paper eq. 4) integrated with classic RK4 (sim/rk4.h)
// with τ held constant over the step. Torque actuation only (the servo mode is the Box2D plant's).
//
// Joint conditions (sim/plant.h): a free joint gets τ_i = 0, a weak one the scaled torque. Locked joints L
// are holonomic constraints φ_i = φ_i* (docs/model.md eqs. L1-L6), integrated in reduced coordinates: with
// R the other coordinates,
//   H_RR q̈_R = (E τ − h)_R,   q̈_L = 0                                                        (eq. L3)
// so every RK4 stage has q̇_L = 0 and q̈_L = 0 exactly, and φ_L stays exactly at its angle (no stiff spring,
// no drift). A joint that is locked while moving jams inelastically: the generalised momentum of R is kept,
//   H_RR q̇_R⁺ = (H q̇⁻)_R,   q̇_L⁺ = 0                                                         (eq. L5).
// With no joint locked the step is the unconstrained one, operation for operation.
#include "sim/plant.h"
#include "sim/rk4.h"
#include "sim/snake_model.h"

namespace snakesim {

class ModelPlant : public Plant {
 public:
  ModelPlant(const RobotParams& robot, const FrictionParams& friction);
  void reset(const State& s) override;
  void step(const ActuatorCommand& cmd, double dt) override;
  void state_into(State& s) const override;
  const Eigen::VectorXd& applied_torque() const override { return tau_; }
  const Eigen::VectorXd& contact_force() const override { return no_contact_; }  // no contacts (world.h)
  const RobotParams& robot() const override { return model_.robot(); }
  const FrictionParams& friction() const override { return model_.friction(); }
  std::string name() const override { return "model"; }
  std::unique_ptr<PlantSnapshot> snapshot() const override;  // a copy: every member is plain data
  PlantFeatures features() const override { return PlantFeatures{}; }  // locks only
  void set_joint_conditions(const JointConditions& c) override;

 private:
  // η̇ at eta under tau_, with the locked joints' constraints (eq. L3) when there are any.
  void derivative(const Eigen::VectorXd& eta, Eigen::VectorXd& out);
  // The jam of eq. L5 on eta_'s rates.
  void jam();
  void update_kept();

  SnakeModel model_;
  Eigen::VectorXd eta_;
  Eigen::VectorXd tau_;
  Eigen::VectorXd no_contact_;  // n zeros
  Eigen::VectorXd k1_;          // RK4 workspaces (sim/rk4.h; no allocation per step)
  Rk4Stages rk4_;
  std::vector<int> kept_;  // R: the coordinates that are not locked (empty: none locked)
  Eigen::MatrixXd H_, H_RR_;
  Eigen::VectorXd h_, rhs_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

}  // namespace snakesim

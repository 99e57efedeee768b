#pragma once
// The analytic model as a plant: η̇ = f(η) + B(η)τ (paper eq. 4) integrated with classic RK4 (sim/rk4.h)
// with τ held constant over the step. Torque actuation only (the servo mode is the Box2D plant's).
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

 private:
  SnakeModel model_;
  Eigen::VectorXd eta_;
  Eigen::VectorXd tau_;
  Eigen::VectorXd no_contact_;  // n zeros
  Eigen::VectorXd k1_;          // RK4 workspaces (sim/rk4.h; no allocation per step)
  Rk4Stages rk4_;
};

}  // namespace snakesim

#pragma once
// The analytic model as a plant: η̇ = f(η) + B(η)τ (paper eq. 4) integrated with classic RK4,
//   k1 = F(η), k2 = F(η + dt/2 k1), k3 = F(η + dt/2 k2), k4 = F(η + dt k3),
//   η⁺ = η + dt/6 (k1 + 2k2 + 2k3 + k4),
// with τ held constant over the step. Torque actuation only (the servo mode is the Box2D plant's).
#include "sim/plant.h"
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

 private:
  SnakeModel model_;
  Eigen::VectorXd eta_;
  Eigen::VectorXd tau_;
  Eigen::VectorXd no_contact_;                 // n zeros
  Eigen::VectorXd k1_, k2_, k3_, k4_, stage_;  // RK4 workspaces (no allocation per step)
};

}  // namespace snakesim

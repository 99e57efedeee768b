#include "sim/model_plant.h"

namespace snakesim {

ModelPlant::ModelPlant(const RobotParams& robot, const FrictionParams& friction)
    : model_(robot, friction),
      eta_(Eigen::VectorXd::Zero(2 * (robot.n + 2))),
      tau_(Eigen::VectorXd::Zero(robot.n - 1)),
      no_contact_(Eigen::VectorXd::Zero(robot.n)) {}

void ModelPlant::reset(const State& s) {
  eta_ = s.eta();
  tau_.setZero();
}

void ModelPlant::step(const ActuatorCommand& cmd, double dt) {
  tau_ = cmd.tau;
  model_.eta_dot_into(eta_, tau_, k1_);
  stage_ = eta_ + 0.5 * dt * k1_;
  model_.eta_dot_into(stage_, tau_, k2_);
  stage_ = eta_ + 0.5 * dt * k2_;
  model_.eta_dot_into(stage_, tau_, k3_);
  stage_ = eta_ + dt * k3_;
  model_.eta_dot_into(stage_, tau_, k4_);
  eta_ += (dt / 6.) * (k1_ + 2. * k2_ + 2. * k3_ + k4_);
}

namespace {
struct ModelPlantSnapshot : PlantSnapshot {
  explicit ModelPlantSnapshot(const ModelPlant& p) : plant(p) {}
  std::unique_ptr<Plant> restore() const override { return std::make_unique<ModelPlant>(plant); }
  ModelPlant plant;
};
}  // namespace

std::unique_ptr<PlantSnapshot> ModelPlant::snapshot() const { return std::make_unique<ModelPlantSnapshot>(*this); }

void ModelPlant::state_into(State& s) const {
  const Eigen::Index k = eta_.size() / 2;
  s.q = eta_.head(k);
  s.qd = eta_.tail(k);
}

}  // namespace snakesim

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
  Rk4StepInPlace(
      [this](const Eigen::VectorXd& at, Eigen::VectorXd& out) { model_.eta_dot_into(at, tau_, out); }, eta_,
      dt, k1_, rk4_);
}

void ModelPlant::state_into(State& s) const {
  const Eigen::Index k = eta_.size() / 2;
  s.q = eta_.head(k);
  s.qd = eta_.tail(k);
}

}  // namespace snakesim

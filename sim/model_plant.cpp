#include "sim/model_plant.h"

namespace snakesim {

ModelPlant::ModelPlant(const RobotParams& robot, const FrictionParams& friction)
    : model_(robot, friction),
      eta_(Eigen::VectorXd::Zero(2 * (robot.n + 2))),
      tau_(Eigen::VectorXd::Zero(robot.n - 1)) {}

void ModelPlant::reset(const State& s) {
  eta_ = s.eta();
  tau_.setZero();
}

void ModelPlant::step(const ActuatorCommand& cmd, double dt) {
  tau_ = cmd.tau;
  const Eigen::VectorXd k1 = model_.eta_dot(eta_, tau_);
  const Eigen::VectorXd k2 = model_.eta_dot(eta_ + 0.5 * dt * k1, tau_);
  const Eigen::VectorXd k3 = model_.eta_dot(eta_ + 0.5 * dt * k2, tau_);
  const Eigen::VectorXd k4 = model_.eta_dot(eta_ + dt * k3, tau_);
  eta_ += (dt / 6.) * (k1 + 2. * k2 + 2. * k3 + k4);
}

}  // namespace snakesim

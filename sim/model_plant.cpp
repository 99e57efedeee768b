#include "sim/model_plant.h"

namespace snakesim {

ModelPlant::ModelPlant(const RobotParams& robot, const FrictionParams& friction)
    : model_(robot, friction),
      eta_(Eigen::VectorXd::Zero(2 * (robot.n + 2))),
      tau_(Eigen::VectorXd::Zero(robot.n - 1)),
      no_contact_(Eigen::VectorXd::Zero(robot.n)) {
  conditions_.clear(robot.n - 1);
  // Eigen's LLT leaves its status unset until compute(), and copying the plant (Plant::snapshot, the
  // keyframes) would read it (UBSan: an invalid ComputationInfo): a factorisation of its own from the start.
  // step() factorises H_RR before it uses llt_.
  llt_.compute(Eigen::MatrixXd::Identity(1, 1));
}

void ModelPlant::reset(const State& s) {
  eta_ = s.eta();
  tau_.setZero();
  if (!kept_.empty()) jam();  // a run that starts locked starts with φ̇_L = 0
}

void ModelPlant::update_kept() {
  const int k = model_.dof();
  kept_.clear();
  if (CountFailed(conditions_.locked) == 0) return;
  for (int i = 0; i < k; ++i)
    if (i < 3 || !conditions_.is_locked(i - 3)) kept_.push_back(i);
}

void ModelPlant::set_joint_conditions(const JointConditions& c) {
  const JointMask before = conditions_.locked;
  conditions_ = c;
  update_kept();
  bool newly_locked = false;
  for (int j = 0; j < static_cast<int>(c.locked.size()); ++j)
    newly_locked = newly_locked || (c.locked[j] && !(j < static_cast<int>(before.size()) && before[j]));
  if (newly_locked) jam();
}

void ModelPlant::jam() {
  // H_RR q̇_R⁺ = (H q̇⁻)_R, q̇_L⁺ = 0 (eq. L5).
  const int k = model_.dof(), r = static_cast<int>(kept_.size());
  model_.H_and_h(eta_.head(k), eta_.tail(k), H_, h_);
  const Eigen::VectorXd p = H_ * eta_.tail(k);
  H_RR_.resize(r, r);
  rhs_.resize(r);
  for (int a = 0; a < r; ++a) {
    rhs_(a) = p(kept_[a]);
    for (int b = 0; b < r; ++b) H_RR_(a, b) = H_(kept_[a], kept_[b]);
  }
  llt_.compute(H_RR_);
  const Eigen::VectorXd qd_R = llt_.solve(rhs_);
  eta_.tail(k).setZero();
  for (int a = 0; a < r; ++a) eta_(k + kept_[a]) = qd_R(a);
}

void ModelPlant::derivative(const Eigen::VectorXd& eta, Eigen::VectorXd& out) {
  if (kept_.empty()) {
    model_.eta_dot_into(eta, tau_, out);
    return;
  }
  // H_RR q̈_R = (E τ − h)_R, q̈_L = 0 (eq. L3); q̇_L is 0 in every stage.
  const int k = model_.dof(), r = static_cast<int>(kept_.size());
  model_.H_and_h(eta.head(k), eta.tail(k), H_, h_);
  H_RR_.resize(r, r);
  rhs_.resize(r);
  for (int a = 0; a < r; ++a) {
    const int i = kept_[a];
    rhs_(a) = (i >= 3 ? tau_(i - 3) : 0.) - h_(i);
    for (int b = 0; b < r; ++b) H_RR_(a, b) = H_(i, kept_[b]);
  }
  llt_.compute(H_RR_);
  llt_.solveInPlace(rhs_);
  out.resize(2 * k);
  out.head(k) = eta.tail(k);
  out.tail(k).setZero();
  for (int a = 0; a < r; ++a) out(k + kept_[a]) = rhs_(a);
}

void ModelPlant::step(const ActuatorCommand& cmd, double dt) {
  tau_ = cmd.tau;
  for (Eigen::Index j = 0; j < tau_.size(); ++j) tau_(j) = conditions_.applied(static_cast<int>(j), tau_(j));
  Rk4StepInPlace([this](const Eigen::VectorXd& at, Eigen::VectorXd& out) { derivative(at, out); }, eta_, dt, k1_,
                 rk4_);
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

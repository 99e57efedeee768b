#include "sim/factories.h"

#include <cmath>

#include "sim/box2d_plant.h"
#include "sim/cost_descent_adaptive_controller.h"
#include "sim/cost_descent_controller.h"
#include "sim/ekf.h"
#include "sim/los_path_following.h"
#include "sim/model_plant.h"
#include "sim/operator_reference.h"
#include "sim/pseudo_diff_estimator.h"
#include "sim/references.h"

namespace snakesim {

std::unique_ptr<Plant> MakePlant(const PlantOptions& options, const RobotParams& robot,
                                 const FrictionParams& friction) {
  if (options.type == PlantType::kModel) return std::make_unique<ModelPlant>(robot, friction);
  return std::make_unique<Box2dPlant>(robot, friction, options);
}

std::unique_ptr<Controller> MakeController(const Scenario& s) {
  if (s.controller == ControllerKind::kGait) return std::make_unique<GaitController>(s.robot.n, s.gait);
  if (s.controller == ControllerKind::kLosPathFollowing) {
    // The gait is the scenario's serpenoid: α, ω = v, δ = 2πT/n (sim/los_path_following.h).
    LosOptions o = s.los;
    o.alpha = s.gains.serpenoid.alpha;
    o.omega = s.gains.serpenoid.v;
    o.delta = SerpenoidJointPhaseStep(s.gains.serpenoid, s.robot.n);
    o.torque_limit = s.gains.torque_limit;
    return std::make_unique<LosPathFollowingController>(s.robot, o);
  }
  // The controller's model has the controller's friction, which may differ from the plant's (Case 3).
  if (s.controller == ControllerKind::kCostDescentAdaptive)
    return std::make_unique<CostDescentAdaptiveController>(s.robot, s.controller_friction, s.gains,
                                                           s.adaptive);
  return std::make_unique<CostDescentController>(s.robot, s.controller_friction, s.gains);
}

std::unique_ptr<Reference> MakeReference(const Scenario& s) {
  const ReferenceSpec& r = s.reference;
  const Eigen::Vector2d p0 = r.origin.allFinite() ? r.origin : Eigen::Vector2d(s.initial.x_h, s.initial.y_h);
  const double th0 = std::isfinite(r.heading) ? r.heading : s.initial.theta_1;
  switch (r.kind) {
    case ReferenceKind::kStraight:
      return std::make_unique<StraightReference>(p0, th0, r.speed);
    case ReferenceKind::kRightTurn:
      return std::make_unique<RightTurnReference>(p0, r.speed, r.turn_time);
    case ReferenceKind::kSine:
      return std::make_unique<SineReference>(p0, r.vx);
    case ReferenceKind::kSineSec6: {
      const double L = std::isfinite(r.L) ? r.L : s.robot.total_length();
      const double b = std::isfinite(r.b) ? r.b : r.vx / 3.;
      return std::make_unique<SineSec6Reference>(p0, r.vx, L, b);
    }
    case ReferenceKind::kCircle:
      return std::make_unique<CircleReference>(p0, th0, r.radius, r.speed, r.direction);
    case ReferenceKind::kOperator:
      return MakeOperatorReference(s);
  }
  return nullptr;
}

std::unique_ptr<OperatorReference> MakeOperatorReference(const Scenario& s) {
  const ReferenceSpec& r = s.reference;
  const Eigen::Vector2d p0 = r.origin.allFinite() ? r.origin : Eigen::Vector2d(s.initial.x_h, s.initial.y_h);
  const double th0 = std::isfinite(r.heading) ? r.heading : s.initial.theta_1;
  auto op = std::make_unique<OperatorReference>(Eigen::Vector3d(p0.x(), p0.y(), th0), 0.);
  op->set_command(OperatorCommand{r.speed, r.turn_rate});
  return op;
}

std::unique_ptr<Estimator> MakeEstimator(const Scenario& s) {
  // The EKF's model is the controller's: the controller's friction (Table I), not the plant's (Case 3).
  if (s.estimator == EstimatorKind::kEkf)
    return std::make_unique<SnakeEkf>(s.robot, s.controller_friction, s.ekf);
  if (s.estimator == EstimatorKind::kPseudoDiff) return std::make_unique<PseudoDiffEstimator>(s.pseudo_diff);
  return std::make_unique<TruthEstimator>();
}

}  // namespace snakesim

#pragma once
// The builders that turn a scenario (or its plant options) into the parts of a run: plant, controller,
// reference and estimator. Simulation::reset() calls them, and so does every other place that needs one
// part on its own (the Session's scripted reference, the benchmarks, the tests), so all build the same thing.
#include <memory>

#include "sim/controller.h"
#include "sim/estimator.h"
#include "sim/operator_reference.h"
#include "sim/plant.h"
#include "sim/reference.h"
#include "sim/robot.h"
#include "sim/scenario.h"

namespace snakesim {

// ModelPlant or Box2dPlant by options.type, with this robot and ground friction.
std::unique_ptr<Plant> MakePlant(const PlantOptions& options, const RobotParams& robot,
                                 const FrictionParams& friction);
// The gait, the cost-descent controller, its failure-aware variant or the LOS path follower (Scenario::
// controller); the cost-descent ones with the controller's friction (Case 3: it may differ from the plant's)
// and the scenario's gains, the LOS one with the scenario's serpenoid as its gait.
std::unique_ptr<Controller> MakeController(const Scenario& s);
// The head reference, starting on the initial head pose unless the scenario gives an origin or heading.
std::unique_ptr<Reference> MakeReference(const Scenario& s);
// MakeReference's answer for reference.type = operator, with its type (the Session steers it).
std::unique_ptr<OperatorReference> MakeOperatorReference(const Scenario& s);
// The EKF (with the controller's friction), the pseudo-differentiator or the true state.
std::unique_ptr<Estimator> MakeEstimator(const Scenario& s);

}  // namespace snakesim

#include "sim/plant.h"

#include "sim/box2d_plant.h"
#include "sim/model_plant.h"

namespace snakesim {

std::unique_ptr<Plant> MakePlant(const PlantOptions& options, const RobotParams& robot,
                                 const FrictionParams& friction) {
  if (options.type == PlantType::kModel) return std::make_unique<ModelPlant>(robot, friction);
  return std::make_unique<Box2dPlant>(robot, friction, options);
}

const char* ToString(PlantType t) { return t == PlantType::kModel ? "model" : "box2d"; }
const char* ToString(Actuation a) { return a == Actuation::kServo ? "servo" : "torque"; }

}  // namespace snakesim

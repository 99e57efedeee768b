#include "sim/plant.h"

namespace snakesim {

const char* ToString(PlantType t) { return t == PlantType::kModel ? "model" : "box2d"; }
const char* ToString(Actuation a) { return a == Actuation::kServo ? "servo" : "torque"; }

}  // namespace snakesim

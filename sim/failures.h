#pragma once
// Joint failures: what a `failures` entry of a scenario describes, and what it does at time t.
//
//   free          τ_i ≡ 0, the angle data lost (paper Sec. IV, eqs. 10-13)
//   locked        φ̇_i ≡ 0 at φ_i* (the angle at `at`, or `angle` with at = 0): a holonomic constraint
//                 (docs/model.md "Locked joints", eqs. L1-L7); `release`: free from at + release_after
//   weak          applied τ_i = clamp(torque_scale × commanded τ_i, ±torque_limit)
//   intermittent  free (no torque, angle data lost) during [at + k(on + off), at + k(on + off) + on), working
//                 in between (k = 0, 1, …)
//   sensor_frozen the actuator works; y_i is held at its value at `at`
//   sensor_bias   the actuator works; y_i = φ_i + bias (+ the measurement noise)
//
// A failure acts on [at, until) (the plant and the sensor), sampled at the control steps: it starts at the
// first control step with t ≥ at, and so do the intermittent phases and a release. When several entries of
// one joint are active at once the last one in the list holds. What the controller and the estimator are told
// of it is a separate question (sim/known_faults.h, Simulation::known_faults_at).
#include <limits>
#include <string>
#include <vector>

#include "sim/enum_table.h"

namespace snakesim {

enum class FailureMode { kFree, kLocked, kWeak, kIntermittent, kSensorFrozen, kSensorBias };
const EnumTable<FailureMode>& FailureModes();  // "free", "locked", "weak", "intermittent", "sensor_frozen", …
const char* ToString(FailureMode m);
// A human label ("sensor frozen") for the UI's choices.
const char* LabelOf(FailureMode m);
inline bool IsSensorMode(FailureMode m) {
  return m == FailureMode::kSensorFrozen || m == FailureMode::kSensorBias;
}

struct FailureSpec {
  int joint = 0;  // 0-based (joint 5 of the paper is 4)
  double at = 0.;
  double until = std::numeric_limits<double>::infinity();
  FailureMode mode = FailureMode::kFree;
  // locked
  double angle = std::numeric_limits<double>::quiet_NaN();  // φ_i* [rad]; NaN: φ_i at `at`; given: at = 0
  bool release = false;       // the jam is freed by cutting the power: free from at + release_after
  double release_after = 1.;  // [s], > 0
  // weak
  double torque_scale = 0.3;                                      // in [0, 1]
  double torque_limit = std::numeric_limits<double>::infinity();  // [N m], > 0
  // intermittent
  double on = 1.;   // free for this long [s], > 0
  double off = 2.;  // then working for this long [s], > 0, repeating from `at`
  // sensor_bias
  double bias = 0.2;  // [rad]

  bool active_at(double t) const { return t >= at && t < until; }
};

// What a joint's actuator does now.
enum class ActuatorState { kHealthy, kFree, kLocked, kWeak };

// One joint's fault at time t, from its active entry (nullptr: healthy).
struct JointFaultNow {
  ActuatorState actuator = ActuatorState::kHealthy;
  bool sensor_lost = false;    // a free joint's angle (paper Sec. IV)
  bool sensor_frozen = false;  // y_i held
  double sensor_bias = 0.;     // added to y_i [rad]
};
JointFaultNow FaultNow(const FailureSpec* active, double t);

// The keys a failure entry may have beyond joint, at, until and mode, per mode (the parser refuses the
// others): locked {angle, release, release_after}, weak {torque_scale, torque_limit}, intermittent {on, off},
// sensor_bias {bias}; free and sensor_frozen none.
bool FailureKeyApplies(FailureMode m, const char* key);
// Every mode key, for "did you mean" and for the modes a key belongs to.
const std::vector<const char*>& FailureModeKeys();

// "" or what is wrong with the entry for a robot of n links (ValidateScenario's failure check).
std::string ValidateFailure(const FailureSpec& f, int n);

}  // namespace snakesim

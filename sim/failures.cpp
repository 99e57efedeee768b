#include "sim/failures.h"

#include <cmath>
#include <cstring>
#include <sstream>

namespace snakesim {

namespace {
// Switching times are met to this [s]: control-step times are whole multiples of the plant step, and
// at + k (on + off) rounds differently, so a switch that falls on a step must not slip to the next one.
constexpr double kSwitchSlack = 1e-9;
}  // namespace

const EnumTable<FailureMode>& FailureModes() {
  static const EnumTable<FailureMode> table = {
      {FailureMode::kFree, "free", "no torque, angle data lost (the paper's failure, Sec. IV)"},
      {FailureMode::kLocked, "locked", "jammed: φ̇ = 0 at its angle whatever the torque; still measured"},
      {FailureMode::kWeak, "weak", "delivers torque_scale × the commanded torque, capped at torque_limit"},
      {FailureMode::kIntermittent, "intermittent", "free for `on` s, working for `off` s, repeating"},
      {FailureMode::kSensorFrozen, "sensor_frozen", "actuator works; its angle reading is frozen"},
      {FailureMode::kSensorBias, "sensor_bias", "actuator works; its angle reads φ + bias"},
  };
  return table;
}

const char* ToString(FailureMode m) { return NameOf(FailureModes(), m); }

const char* LabelOf(FailureMode m) {
  switch (m) {
    case FailureMode::kSensorFrozen:
      return "sensor frozen";
    case FailureMode::kSensorBias:
      return "sensor bias";
    default:
      return ToString(m);
  }
}

JointFaultNow FaultNow(const FailureSpec* f, double t) {
  JointFaultNow now;
  if (!f) return now;
  switch (f->mode) {
    case FailureMode::kFree:
      now.actuator = ActuatorState::kFree;
      now.sensor_lost = true;
      break;
    case FailureMode::kLocked: {
      const bool released = f->release && t >= f->at + f->release_after - kSwitchSlack;
      now.actuator = released ? ActuatorState::kFree : ActuatorState::kLocked;
      now.sensor_lost = released;  // a released joint is a free one (the paper's recipe)
      break;
    }
    case FailureMode::kWeak:
      now.actuator = ActuatorState::kWeak;
      break;
    case FailureMode::kIntermittent: {
      const double period = f->on + f->off;
      double phase = std::fmod(t - f->at, period);
      if (period - phase <= kSwitchSlack) phase = 0.;  // t is a whole number of periods (to rounding)
      if (phase < f->on - kSwitchSlack) {  // free: no power, and the angle data with it (as a free joint's)
        now.actuator = ActuatorState::kFree;
        now.sensor_lost = true;
      }
      break;
    }
    case FailureMode::kSensorFrozen:
      now.sensor_frozen = true;
      break;
    case FailureMode::kSensorBias:
      now.sensor_bias = f->bias;
      break;
  }
  return now;
}

const std::vector<const char*>& FailureModeKeys() {
  static const std::vector<const char*> keys = {"angle",        "release", "release_after", "torque_scale",
                                                "torque_limit", "on",      "off",           "bias"};
  return keys;
}

bool FailureKeyApplies(FailureMode m, const char* key) {
  const auto is = [key](const char* k) { return std::strcmp(key, k) == 0; };
  switch (m) {
    case FailureMode::kLocked:
      return is("angle") || is("release") || is("release_after");
    case FailureMode::kWeak:
      return is("torque_scale") || is("torque_limit");
    case FailureMode::kIntermittent:
      return is("on") || is("off");
    case FailureMode::kSensorBias:
      return is("bias");
    case FailureMode::kFree:
    case FailureMode::kSensorFrozen:
      break;
  }
  return false;
}

std::string ValidateFailure(const FailureSpec& f, int n) {
  std::ostringstream e;
  const std::string who = "failures: joint " + std::to_string(f.joint + 1);
  if (f.joint < 0 || f.joint >= n - 1)
    e << "failures: joint " << f.joint + 1 << " does not exist (joints are 1.." << n - 1 << ")";
  else if (!(f.at >= 0.))
    e << who << ": at = " << f.at << ": must be >= 0";
  else if (!(f.until > f.at))
    e << who << ": until must be later than at";
  else if (f.mode == FailureMode::kLocked && !std::isnan(f.angle) && f.at != 0.)
    e << who << ": angle = " << f.angle << " needs at = 0 (the run starts locked there; at = " << f.at
      << " would need the joint to jump): leave angle out to lock the joint where it is at `at`";
  else if (f.mode == FailureMode::kLocked && !std::isnan(f.angle) && !(std::abs(f.angle) <= 1e3))
    e << who << ": angle = " << f.angle << ": must be a finite angle [rad]";
  else if (!(f.release_after > 0.) || !std::isfinite(f.release_after))
    e << who << ": release_after = " << f.release_after << ": must be > 0";
  else if (!(f.torque_scale >= 0. && f.torque_scale <= 1.))
    e << who << ": torque_scale = " << f.torque_scale << ": must be in [0, 1]";
  else if (!(f.torque_limit > 0.))
    e << who << ": torque_limit = " << f.torque_limit << ": must be > 0";
  else if (!(f.on > 0.) || !std::isfinite(f.on) || !(f.off > 0.) || !std::isfinite(f.off))
    e << who << ": on = " << f.on << ", off = " << f.off << ": both must be > 0";
  else if (!std::isfinite(f.bias) || std::abs(f.bias) > 1e3)
    e << who << ": bias = " << f.bias << ": must be a finite angle [rad]";
  return e.str();
}

}  // namespace snakesim

#include "sim/gain_schedule.h"

#include <algorithm>
#include <string>
#include <utility>

namespace snakesim {

int MatchGainSchedule(const GainSchedule& s, const JointMask& failed) {
  for (size_t k = 0; k < s.size(); ++k) {
    size_t next = 0;
    bool same = true;
    for (size_t j = 0; j < failed.size() && same; ++j) {
      const bool listed = next < s[k].failed.size() && s[k].failed[next] == static_cast<int>(j);
      if (listed) ++next;
      same = listed == static_cast<bool>(failed[j]);
    }
    if (same && next == s[k].failed.size()) return static_cast<int>(k);
  }
  return -1;
}

std::string ValidateGainSchedule(const GainSchedule& s, int n) {
  for (const GainScheduleEntry& en : s)
    for (int j : en.failed)
      if (j < 0 || j >= n - 1)
        return "controller.schedule: joint " + std::to_string(j + 1) + " does not exist (joints are 1.." +
               std::to_string(n - 1) + ")";
  return "";
}

void FaultyJoints(const KnownFaults& known, JointMask* out) {
  const size_t n = std::max({known.free.size(), known.locked.size(), known.sensor_dropped.size(),
                             static_cast<size_t>(known.torque_scale.size())});
  out->assign(n, false);
  for (size_t j = 0; j < n; ++j) {
    const int i = static_cast<int>(j);
    (*out)[j] = known.is_free(i) || known.is_locked(i) || known.scale(i) != 1. || known.is_dropped(i);
  }
}

ScheduledController::ScheduledController(std::unique_ptr<Controller> inner, GainSchedule schedule)
    : inner_(std::move(inner)),
      schedule_(std::move(schedule)),
      base_(inner_->gains().value_or(ControllerGains{})) {}

const ControlOutput& ScheduledController::compute(double t, const State& x, const RefSample& ref,
                                                  const KnownFaults& known) {
  FaultyJoints(known, &faulty_);
  const int k = MatchGainSchedule(schedule_, faulty_);
  if (k != active_) {
    inner_->set_gains(k < 0 ? base_ : schedule_[k].gains);
    active_ = k;
  }
  return inner_->compute(t, x, ref, known);
}

void ScheduledController::set_gains(const ControllerGains& g) {
  base_ = g;
  if (active_ < 0) inner_->set_gains(base_);
}

}  // namespace snakesim

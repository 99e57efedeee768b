#include "sim/gain_schedule.h"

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

ScheduledController::ScheduledController(std::unique_ptr<Controller> inner, GainSchedule schedule)
    : inner_(std::move(inner)),
      schedule_(std::move(schedule)),
      base_(inner_->gains().value_or(ControllerGains{})) {}

const ControlOutput& ScheduledController::compute(double t, const State& x, const RefSample& ref,
                                                  const JointMask& failed) {
  const int k = MatchGainSchedule(schedule_, failed);
  if (k != active_) {
    inner_->set_gains(k < 0 ? base_ : schedule_[k].gains);
    active_ = k;
  }
  return inner_->compute(t, x, ref, failed);
}

void ScheduledController::set_gains(const ControllerGains& g) {
  base_ = g;
  if (active_ < 0) inner_->set_gains(base_);
}

}  // namespace snakesim

#pragma once
// Gain schedules (scenario key controller.schedule): gains per set of failed joints. With entries
//   S = {(F_k, G_k)},  F_k ⊆ {1 … n−1},
// the controller uses G_k while the set of joints it knows to be faulty, F(t) (what it is told, KnownFaults:
// free, locked, weakened or with a dropped sensor, whatever the mode; known failures, or those a diagnosis
// reports), equals F_k, and the base gains G_0 otherwise:
//   G(t) = G_k if F(t) = F_k (the first such k), else G_0.
// A schedule switches gains between control steps only, through Controller::set_gains, so the wrapped
// controller computes eq. 7 (or 13) with the gains of the step; with an empty F(t) and no entry for it the
// run is the unscheduled one bit for bit. `snakesim tune --per-joint` writes one entry per joint.
#include <memory>
#include <string>
#include <vector>

#include "sim/controller.h"

namespace snakesim {

struct GainScheduleEntry {
  std::vector<int> failed;  // 0-based joint indices, sorted, unique (1-based in files)
  ControllerGains gains;
};
using GainSchedule = std::vector<GainScheduleEntry>;

// The first entry whose failed set equals the mask's, or -1.
int MatchGainSchedule(const GainSchedule& s, const JointMask& failed);

// "" or what is wrong with the schedule for a robot of n links (ValidateScenario's check): a joint that does
// not exist.
std::string ValidateGainSchedule(const GainSchedule& s, int n);

// F(t): the joints the controller is told are free, locked, weakened (torque_scale ≠ 1) or without their
// sensor, into *out (resized; no allocation once sized).
void FaultyJoints(const KnownFaults& known, JointMask* out);

// A controller with gains, switched by a schedule. set_gains() sets the base gains G_0 (live tuning: the
// entries keep theirs); gains() reports G_0.
class ScheduledController : public Controller {
 public:
  ScheduledController(std::unique_ptr<Controller> inner, GainSchedule schedule);

  const ControlOutput& compute(double t, const State& x, const RefSample& ref,
                               const KnownFaults& known) override;
  std::string name() const override { return inner_->name(); }
  std::optional<ControllerGains> gains() const override { return base_; }
  void set_gains(const ControllerGains& g) override;
  int active_entry() const { return active_; }  // -1: the base gains

 private:
  std::unique_ptr<Controller> inner_;
  GainSchedule schedule_;
  ControllerGains base_;
  int active_ = -1;
  JointMask faulty_;  // F(t) of the last step
};

}  // namespace snakesim

#pragma once
// The fault detector's declarations as events of a live session (issue 23): with diagnosis.detector =
// residual, the control step at which a joint joins the set the controller is told about (TraceRow::known)
// is a detection, or a false alarm when that joint has no active failure. The window logs each event, and
// the plots and the timeline mark it. With the oracle the controller is told at the failure itself, and with
// `none` never, so neither has events.
//   delay = t_declared − t_onset, the onset being the first control step of the joint's current failure
#include <limits>
#include <vector>

#include "sim/simulation.h"

namespace snakesim {

struct DiagnosisEvent {
  double t = 0.;                                            // the control step's time [s]
  int joint = 0;                                            // 0-based
  int mode = 0;                                             // the FaultCode told (sim/simulation.h), 1 free
  bool false_alarm = false;                                 // the joint had no active failure
  double delay = std::numeric_limits<double>::quiet_NaN();  // [s] after the onset (NaN: a false alarm)
};

class DiagnosisEvents {
 public:
  void clear(int joints);
  // Each control step's row, in order.
  void add(const TraceRow& row);
  // A resume that continues after `row` (the last row of the resumed run): the events after row.t are
  // dropped and the joints' state is the row's.
  void truncate_to(const TraceRow& row);
  const std::vector<DiagnosisEvent>& events() const { return events_; }

 private:
  std::vector<char> known_;    // per joint: told at the last row
  std::vector<double> onset_;  // per joint: the current failure's first row time, NaN when healthy
  std::vector<DiagnosisEvent> events_;
};

}  // namespace snakesim

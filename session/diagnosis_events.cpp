#include "session/diagnosis_events.h"

#include <algorithm>
#include <cmath>

namespace snakesim {

void DiagnosisEvents::clear(int joints) {
  known_.assign(static_cast<std::size_t>(std::max(0, joints)), 0);
  onset_.assign(known_.size(), std::numeric_limits<double>::quiet_NaN());
  events_.clear();
}

void DiagnosisEvents::add(const TraceRow& row) {
  const std::size_t n = std::min({known_.size(), row.known.size(), row.fault.size()});
  for (std::size_t j = 0; j < n; ++j) {
    const bool failed = row.fault[j] != 0;
    if (!failed) onset_[j] = std::numeric_limits<double>::quiet_NaN();
    if (failed && std::isnan(onset_[j])) onset_[j] = row.t;
    const bool known = row.known[j];
    if (known && !known_[j]) {
      DiagnosisEvent e;
      e.t = row.t;
      e.joint = static_cast<int>(j);
      e.mode = j < row.known_mode.size() ? row.known_mode[j] : 1;
      e.false_alarm = !failed;
      if (failed) e.delay = row.t - onset_[j];
      events_.push_back(e);
    }
    known_[j] = known;
  }
}

void DiagnosisEvents::truncate_to(const TraceRow& row) {
  events_.erase(std::remove_if(events_.begin(), events_.end(),
                               [&](const DiagnosisEvent& e) { return e.t > row.t + 1e-12; }),
                events_.end());
  for (std::size_t j = 0; j < known_.size(); ++j) {
    known_[j] = j < row.known.size() && row.known[j];
    if (!std::isnan(onset_[j]) && onset_[j] > row.t + 1e-12)
      onset_[j] = std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace snakesim

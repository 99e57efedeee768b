#pragma once
// The plots and the trail of an instant older than the live history keeps (History::capacity samples,
// about 33 minutes at 10 ms): the same channels read back from the session's record (the full-rate trace
// spool on disk, Session::read_record), sampled at the history's period over [t_from, t_to]:
//   sample j = row k_j of the record, k_{j+1} = k_j + max(1, ⌊T_s / (t_{k_j + 1} − t_{k_j})⌋),
// T_s = History::sample_period, so a window costs about (t_to − t_from) / T_s row reads whatever the
// session's length (a live change of the control period changes the stride from that row on).
#include "session/history.h"
#include "session/timeline.h"

namespace snakesim {

class Session;

// A history of s's record over [t_from, t_to] (clamped to the record), generation = generation.
void FillHistoryFromRecord(const Session& s, double t_from, double t_to, unsigned generation, History* out);

// What the plots and the viewport draw at the instant a front end shows: s.history(), or, when the
// timeline is scrubbed to an instant whose window [t − behind, t + ahead] reaches back before the oldest
// sample the history kept, that window read from the record. The copy from the record is kept between
// frames and re-read only when the instant, the window or the run changes.
class ShownHistory {
 public:
  // Brings the history shown up to date with the cursor (after SyncTimeline). behind, ahead [s].
  void update(const TimelineCursor& c, const Session& s, double behind, double ahead);
  const History& get(const Session& s) const;
  bool from_record() const { return from_record_; }
  long reads() const { return reads_; }  // windows read from the record so far (a test checks the cache)

 private:
  History recorded_;
  bool from_record_ = false;
  long row_ = -1;
  unsigned run_ = 0;
  double behind_ = 0., ahead_ = 0.;
  long reads_ = 0;
};

}  // namespace snakesim

#include "session/record_history.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "io/trace_csv.h"
#include "session/session.h"

namespace snakesim {

void FillHistoryFromRecord(const Session& s, double t_from, double t_to, unsigned generation, History* out) {
  const int n = s.scenario().robot.n;
  out->sample_period = s.history().sample_period;
  out->capacity = s.history().capacity;
  out->clear(n - 1);
  out->generation = generation;
  if (s.rows() == 0 || t_to < t_from) return;
  const std::size_t width = static_cast<std::size_t>(TraceWidth(n));
  std::vector<double> row(width), next(width);
  long k = RecordRowAtTime(s, t_from);
  if (s.read_record(k, row.data()) && row[0] < t_from - 1e-12 && k + 1 < s.rows())
    ++k;  // the first at ≥ t_from
  const double period = out->sample_period;
  double next_t = -1e300;  // as History::add decides: a row at least `period` after the last one kept
  while (k < s.rows() && s.read_record(k, row.data()) && row[0] <= t_to + 1e-12) {
    if (row[0] < next_t - 1e-12) {  // landed short of the period (the control period changed): row by row
      ++k;
      continue;
    }
    out->add(TraceRowFromValues(row.data(), n));
    next_t = row[0] + period;
    long stride = 1;
    if (k + 1 < s.rows() && s.read_record(k + 1, next.data())) {
      const double dt = next[0] - row[0];
      if (dt > 0.) stride = std::max(1L, static_cast<long>(std::floor(period / dt + 1e-6)));
    }
    k += stride;
  }
}

const History& ShownHistory::get(const Session& s) const { return from_record_ ? recorded_ : s.history(); }

void ShownHistory::update(const TimelineCursor& c, const Session& s, double behind, double ahead) {
  const History& h = s.history();
  bool need = false;
  if (!c.live() && h.dropped > 0) {
    const double t = c.shown->t;
    need = h.empty() || t - behind < h.t.front();
  }
  if (!need) {
    if (from_record_) recorded_ = History{};  // the memory back
    from_record_ = false;
    row_ = -1;
    return;
  }
  if (from_record_ && row_ == c.row && run_ == h.generation && behind_ == behind && ahead_ == ahead) return;
  // A generation the live history never has (its count starts at 1), different for each window read, so
  // that what follows a history incrementally (session/history_path.h) starts again.
  const unsigned generation = 0x80000000u | static_cast<unsigned>(++reads_);
  FillHistoryFromRecord(s, c.shown->t - behind, c.shown->t + ahead, generation, &recorded_);
  from_record_ = true;
  row_ = c.row;
  run_ = h.generation;
  behind_ = behind, ahead_ = ahead;
}

}  // namespace snakesim

#include "session/timeline.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "io/json_reader.h"
#include "io/trace_csv.h"
#include "session/session.h"

namespace snakesim {

const State& ShownState(const TimelineCursor& c, const Session& s) {
  return c.live() ? s.sim().true_state() : c.shown->x;
}

const TraceRow& ShownRow(const TimelineCursor& c, const Session& s) {
  return c.live() ? s.sim().last_row() : *c.shown;
}

double ShownTime(const TimelineCursor& c, const Session& s) { return c.live() ? s.sim().time() : c.shown->t; }

bool ShownJointFailed(const TimelineCursor& c, const Session& s, int joint) {
  if (c.live()) return s.joint_failed(joint);
  return joint >= 0 && joint < static_cast<int>(c.shown->failed.size()) && c.shown->failed[joint];
}

std::optional<FailureMode> ShownJointFault(const TimelineCursor& c, const Session& s, int joint) {
  if (c.live()) return s.joint_fault(joint);
  if (!ShownJointFailed(c, s, joint)) return std::nullopt;
  const int code = joint < static_cast<int>(c.shown->fault.size()) ? c.shown->fault[joint] : 1;
  return static_cast<FailureMode>(std::clamp(code - 1, 0, static_cast<int>(FailureModes().size()) - 1));
}

TraceRow TraceRowFromValues(const double* p, int n) {
  // The columns of io/trace_csv.h, in order.
  auto take = [&p](Eigen::VectorXd& out, int count) {
    out = Eigen::Map<const Eigen::VectorXd>(p, count);
    p += count;
  };
  TraceRow r;
  r.t = *p++;
  take(r.x.q, n + 2);
  take(r.x.qd, n + 2);
  take(r.tau, n - 1);
  r.ref.w = Eigen::Vector3d(p[0], p[1], p[2]);
  r.ref.wd.setZero();
  p += 3;
  r.V = *p++;
  r.tau_norm = *p++;
  r.failed.assign(static_cast<std::size_t>(n - 1), false);
  r.fault.assign(static_cast<std::size_t>(n - 1), 0);
  for (int j = 0; j < n - 1; ++j) {
    r.fault[static_cast<std::size_t>(j)] = static_cast<int>(*p);
    r.failed[static_cast<std::size_t>(j)] = *p++ != 0.;
  }
  take(r.estimate.q, n + 2);
  take(r.estimate.qd, n + 2);
  take(r.tau_cmd, n - 1);
  take(r.contact_force, n);
  take(r.y_phi, n - 1);
  return r;
}

std::optional<TraceRow> RecordedRow(const Session& s, long k) {
  const int n = s.scenario().robot.n;
  std::vector<double> v(static_cast<std::size_t>(TraceWidth(n)));
  if (!s.read_record(k, v.data())) return std::nullopt;
  return TraceRowFromValues(v.data(), n);
}

void LoadRecord(Session& s, const TraceData& trace) {
  const int n = s.scenario().robot.n;
  const std::vector<std::string> want = TraceColumns(n);
  std::vector<const std::vector<double>*> cols;
  for (const std::string& c : want) {
    const std::vector<double>* v = trace.column(c);
    if (!v)
      throw InputError(
          fmt::format("{}: no column '{}' (a trace of n = {} links has {} columns: io/trace_csv.h)",
                      trace.source, c, n, want.size()));
    cols.push_back(v);
  }
  std::vector<double> row(want.size());
  for (std::size_t k = 0; k < trace.rows; ++k) {
    for (std::size_t c = 0; c < cols.size(); ++c) row[c] = (*cols[c])[k];
    s.append_record(row.data());
  }
}

double RecordEndTime(const Session& s) {
  const std::optional<TraceRow> r = RecordedRow(s, s.rows() - 1);
  return r ? r->t : 0.;
}

long RecordRowAtTime(const Session& s, double t) {
  const int width = TraceWidth(s.scenario().robot.n);
  std::vector<double> v(static_cast<std::size_t>(width));
  long lo = s.first_row(), hi = s.rows();  // the answer is in [lo, hi): rows before lo have t ≤ t
  while (hi - lo > 1) {
    const long mid = lo + (hi - lo) / 2;
    if (s.read_record(mid, v.data()) && v[0] <= t + 1e-12)
      lo = mid;
    else
      hi = mid;
  }
  return lo;
}

void SyncTimeline(TimelineCursor& c, const Session& s) {
  if (c.replay && s.rows() > 0) c.row = std::clamp<long>(c.row, 0, s.rows() - 1);  // no live run to go to
  if (c.row >= 0 && c.row < s.first_row()) c.row = s.first_row();  // dropped by the record's cap
  if (c.row < 0 || c.row >= s.rows()) {
    c.row = -1;
    c.shown.reset();
    return;
  }
  // Re-read when the row changed or the record under it did (a reset, a resume).
  if (!c.shown || c.shown_row != c.row || c.shown_generation != s.history().generation) {
    std::optional<TraceRow> r = RecordedRow(s, c.row);
    if (!r) {
      c.row = -1;
      c.shown.reset();
      return;
    }
    c.shown = std::move(r);
    c.shown_row = c.row;
    c.shown_generation = s.history().generation;
  }
}

void ScrubBy(TimelineCursor& c, const Session& s, double dt) {
  if (s.rows() == 0) return;
  const double from = c.live() ? s.sim().time() : c.shown->t;
  const double to = std::max(0., from + dt);
  if (c.replay) {
    c.row = RecordRowAtTime(s, to);
    SyncTimeline(c, s);
    return;
  }
  if (to >= s.sim().time() - 1e-12) {
    c.row = -1;
    c.shown.reset();
    return;
  }
  c.row = RecordRowAtTime(s, to);
  SyncTimeline(c, s);
}

std::string ResumeSession(Session& s, long row) { return s.begin_resume(row, false); }

}  // namespace snakesim

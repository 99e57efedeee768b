#pragma once
// The timeline of a session: its record (session/record.h: a row every record_period since the last reset,
// full precision: Session::read_record) shown at any past instant, and "resume from here", which rebuilds
// the run at that instant from the nearest keyframe and its recorded inputs (session/resume.h):
//   row j of the record = the TraceRow of control step k_j, whose x is the state after k_j steps, at t_k;
//   resuming at row j: s becomes what a fresh Session(scenario) given the log's prologue at step 0 and its
//   inputs with k_i < k_j at their steps is after k_j steps — bit for bit, since it runs that very code. The
//   inputs from step k_j on and the record from row j on are dropped (the future is the user's again).
// Plain C++ (no ImGui): the toolbar's slider, ←/→ and G post requests and set the cursor; tests call these.
#include <optional>

#include "sim/simulation.h"

namespace snakesim {

class Session;

// What a front end shows: the live run (row < 0), or row `row` of the record.
struct TimelineCursor {
  long row = -1;
  bool replay = false;  // a recorded trace (LoadRecord): no live run, the cursor stays on the record
  std::optional<TraceRow> shown;  // the row read from the record (when row ≥ 0)
  long shown_row = -1;            // which row `shown` is, of which run (History::generation)
  unsigned shown_generation = 0;
  bool live() const { return row < 0 || !shown; }
};

// What the front end shows: the cursor's row when scrubbed, else the live run.
const State& ShownState(const TimelineCursor& c, const Session& s);   // the true state
const TraceRow& ShownRow(const TimelineCursor& c, const Session& s);  // the estimate, τ, w^r (last step's)
double ShownTime(const TimelineCursor& c, const Session& s);
bool ShownJointFailed(const TimelineCursor& c, const Session& s, int joint);
// Its mode (nullopt: healthy): the live fault, or the recorded row's failed_i code.
std::optional<FailureMode> ShownJointFault(const TimelineCursor& c, const Session& s, int joint);

// Row k of s's record as a TraceRow (ref.wd is not recorded: zero). Empty if k is outside [0, rows()).
std::optional<TraceRow> RecordedRow(const Session& s, long k);
// The last row with t ≤ t (bisection over the record's t column); 0 if t is before the first.
long RecordRowAtTime(const Session& s, double t);
// Reads the cursor's row if it changed (or the session was reset under it); a row at or past the end of
// the record goes back to live.
void SyncTimeline(TimelineCursor& c, const Session& s);
// Moves the cursor by dt [s] of sim time (negative: back), from live or from the row shown.
void ScrubBy(TimelineCursor& c, const Session& s, double dt);

// Row values in the order of TraceColumns(n) (io/trace_csv.h) as a TraceRow (ref.wd is not recorded: zero).
TraceRow TraceRowFromValues(const double* values, int n);
// Replay (`snakesim replay`, `render --trace`): a recorded trace's rows become s's record (and its
// history), with s's scenario giving the robot; the run itself stays at t = 0. Throws InputError naming the
// trace when its columns are not those of s's n.
struct TraceData;
void LoadRecord(Session& s, const TraceData& trace);
// The time of the record's last row (0 if empty).
double RecordEndTime(const Session& s);

// Rebuilds s at row `row` of its record (clamped to the record) from the nearest keyframe, to completion
// (session/resume.h; the window resumes in the background: ResumeFrom::background); a message for the log.
std::string ResumeSession(Session& s, long row);

}  // namespace snakesim

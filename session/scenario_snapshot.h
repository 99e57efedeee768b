#pragma once
// File -> Save scenario: the current session as a scenario (robot, plant and world with the obstacles
// and joint stops set live, the gains and control period in force, the reference, and the failures: the
// scenario's own, those scheduled in the joints panel and those failed or repaired live, each at the time it
// acted), written as a scenario JSON (io/scenario_json.h) that `snakesim run` replays.
//
// The run since the last reset is a function of the scenario and the input log (session/input_log.h); a
// scenario file can hold only what holds from t = 0 or acts at a time on a joint. So the saved file replays
// the session to the last bit when every other input was applied before the first step: gains, control
// period, joint stops, obstacles (an obstacle added later is saved as present from t = 0, which is the same
// run only if nothing touched its place before). What a file cannot hold (a reference switched or steered
// live, a drag, gains or the period changed mid-run, obstacles edited mid-run) is listed in `notes`, and
// the file has the state in force now.
#include <string>
#include <vector>

#include "session/session.h"
#include "sim/scenario.h"

namespace snakesim {

// Failures as FailureSpec intervals (0-based joints, [at, until) [s]) from the scenario's own, the session's
// schedule and the live fail / repair / toggle inputs of its log, in the order the Session applies them
// (a live input overrides the scenario's schedule for that joint from then on, sim/simulation.h).
std::vector<FailureSpec> SessionFailures(const Session& s);

// The session as a scenario; *notes (if given) gets one line per input the file cannot hold exactly.
Scenario SessionScenario(const Session& s, std::vector<std::string>* notes = nullptr);

// Writes SessionScenario(s) as JSON to dir/scenario-STAMP.json (session/output_dir.h: never over another
// file). Returns the message for the log: "saved the scenario as /abs/path.json" (+ the notes), or an error
// starting "save failed".
std::string SaveSessionScenario(const Session& s, const std::string& dir);

}  // namespace snakesim

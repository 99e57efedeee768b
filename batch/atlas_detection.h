#pragma once
// The atlas's detection table (atlas.md with --detectors; batch/atlas_report.h): per failed joint, for the
// single failures of one controller, detector and mode, how the runs' diagnosis went
// (sim/diagnosis_metrics.h):
//   isolated     the first declaration after the failure named the failed joint and its mode
//                (detected_joint = j, detected_mode = the mode's code)
//   wrong        something was declared after the failure, but another joint or another mode
//   missed       nothing was declared after the failure (detect_delay NaN)
//   detect_delay the median and the worst over the runs that declared anything [s]
//   false alarms the runs with at least one declaration of a joint that had not failed (false_alarms > 0)
//   e_pos after  the mean over the runs of mean_err_pos_after_failure [m]
// And per detector, over its healthy baselines: the runs with a false alarm.
#include <string>
#include <vector>

#include "batch/atlas.h"

namespace snakesim {

// rows: any atlas rows; only the single failures of (controller, detector, mode) are counted, per joint of
// `joints` (1-based). Returns a markdown table ("" when no row matches).
std::string AtlasDetectionTable(const std::vector<AtlasRow>& rows, const std::string& controller,
                                const std::string& detector, const std::string& mode,
                                const std::vector<int>& joints);

// The healthy baselines of (controller, detector) that raised an alarm, as "k/N" (every declaration on a
// healthy run is a false alarm).
std::string AtlasBaselineAlarms(const std::vector<AtlasRow>& rows, const std::string& controller,
                                const std::string& detector);

}  // namespace snakesim

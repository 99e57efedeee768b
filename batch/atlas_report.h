#pragma once
// atlas.md of `snakesim atlas` (batch/atlas.h) and the heatmaps it shows, as data: this file computes the
// numbers, tables and figure descriptions from the rows of atlas.csv; the command draws the figures with
// the app's heatmap widget (ui/heatmap.h) into DIR/fig/*.png, headless. Both the unsharded command and
// `snakesim merge` build the report from atlas.csv as read back, so their atlas.md and figures are the same.
//   the baseline (no failure) over the seeds; the recovered cells (batch/recovery.h) per controller and mode;
//   per controller and failure mode: joint × failure time → mean over seeds of mean_err_pos [m] and the
//   success rate over seeds (the fraction of tracked runs), the joints ranked by their mean over times and
//   seeds (most critical first); with pairs, per mode and failure time, joint × joint → mean over seeds of
//   mean_err_pos (the diagonal: the joint alone).
#include <limits>
#include <string>
#include <vector>

#include "batch/atlas.h"

namespace snakesim {

struct AtlasFigure {
  std::string file;  // relative to the output directory: fig/<name>.png
  std::string title, x_label, y_label, colorbar_label;
  std::vector<std::string> columns, rows;  // labels
  std::vector<double> values;              // row-major, rows × columns
  double v_min = std::numeric_limits<double>::quiet_NaN(), v_max = std::numeric_limits<double>::quiet_NaN();
  bool reverse = false;  // high values dark (success rates)
  std::string format = "%.3g";
};

struct AtlasReportMeta {
  std::string name, file;  // the scenario
  double duration = 0.;
  double tracked_below = 0.15;
  double recovered_within = kDefaultRecoveredWithin;
  std::string command;  // the command line, without --shard, --out and --jobs
};

struct AtlasReport {
  std::string markdown;
  std::vector<AtlasFigure> figures;
};

AtlasReport MakeAtlasReport(const std::vector<AtlasRow>& rows, const AtlasReportMeta& meta);

}  // namespace snakesim

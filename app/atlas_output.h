#pragma once
// What `snakesim atlas` and `snakesim merge` of atlas shards write after the runs: DIR/atlas.md and its
// heatmaps DIR/fig/*.png (batch/atlas_report.h), drawn headless with the app's heatmap widget (ui/heatmap.h),
// from atlas.csv's text as written, so that both commands write the same files.
#include <nlohmann/json.hpp>
#include <string>

#include "batch/atlas_report.h"

namespace snakesim::app {

// The report's identity as stored in a shard's shard.json ("meta"), and back.
nlohmann::json AtlasMetaJson(const AtlasReportMeta& m);
AtlasReportMeta AtlasMetaFromJson(const nlohmann::json& j);

// Writes DIR/atlas.md and the figures; returns the number of figures drawn, or -1 when the headless
// renderer could not start (*error says why; atlas.md is written without the figures' pixels then).
int WriteAtlasReport(const std::string& out, const std::string& atlas_csv, const AtlasReportMeta& meta,
                     std::string* error);

}  // namespace snakesim::app

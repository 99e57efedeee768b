// What `snakesim atlas` and `snakesim merge` of atlas shards write after the runs (app/atlas_output.h):
// atlas.md and its heatmaps, drawn headless with the app's heatmap widget.
#include "app/atlas_output.h"

#include <filesystem>

#include "batch/atlas.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "ui/headless/renderer.h"
#include "ui/heatmap.h"
#include "ui/screenshot.h"

namespace snakesim::app {

namespace {
namespace fs = std::filesystem;
}  // namespace

nlohmann::json AtlasMetaJson(const AtlasReportMeta& m) {
  return {{"name", m.name},
          {"file", m.file},
          {"duration", m.duration},
          {"tracked_below", m.tracked_below},
          {"recovered_within", m.recovered_within},
          {"command", m.command}};
}

AtlasReportMeta AtlasMetaFromJson(const nlohmann::json& j) {
  AtlasReportMeta m;
  try {
    m.name = j.at("name").get<std::string>();
    m.file = j.at("file").get<std::string>();
    m.duration = j.at("duration").get<double>();
    m.tracked_below = j.at("tracked_below").get<double>();
    m.recovered_within = j.at("recovered_within").get<double>();
    m.command = j.at("command").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("shard.json: bad atlas meta (") + e.what() + ")");
  }
  return m;
}

int WriteAtlasReport(const std::string& out, const std::string& atlas_csv, const AtlasReportMeta& meta,
                     std::string* error) {
  std::vector<AtlasRow> rows = ParseAtlasCsv(atlas_csv, (fs::path(out) / "atlas.csv").string());
  // Recovered needs each run's baseline, which a shard may not hold: marked again over all the rows.
  MarkRecovered(rows, meta.recovered_within);
  WriteFileAtomically((fs::path(out) / "atlas.csv").string(), AtlasCsv(rows));
  const AtlasReport rep = MakeAtlasReport(rows, meta);
  int drawn = 0;
  if (!rep.figures.empty()) {
    constexpr int kW = 1100, kH = 750;
    ui::HeadlessRenderer r(kW, kH);
    if (!r.ok()) {
      *error = r.error();
      drawn = -1;
    } else {
      fs::create_directories(fs::path(out) / "fig");
      for (const AtlasFigure& f : rep.figures) {
        ui::HeatmapOptions ho;
        ho.light();
        ho.title = f.title, ho.x_label = f.x_label, ho.y_label = f.y_label,
        ho.colorbar_label = f.colorbar_label;
        ho.columns = f.columns, ho.rows = f.rows, ho.v_min = f.v_min, ho.v_max = f.v_max,
        ho.reverse = f.reverse;
        ho.format = f.format.c_str();
        for (int k = 0; k < 2; ++k)  // the first frame builds the font atlas
          r.draw([&](ImDrawList* dl) {
            ui::DrawHeatmap(dl, ImVec2(0, 0), ImVec2(kW, kH), ho, f.values, static_cast<int>(f.rows.size()),
                            static_cast<int>(f.columns.size()));
          });
        if (const std::string e = ui::WritePng((fs::path(out) / f.file).string(), r.pixels(), kW, kH);
            !e.empty())
          throw InputError(e);
        ++drawn;
      }
    }
  }
  WriteFileAtomically((fs::path(out) / "atlas.md").string(), rep.markdown);
  return drawn;
}

}  // namespace snakesim::app

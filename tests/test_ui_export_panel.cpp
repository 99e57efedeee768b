// The Export panel's trace options (ui/panels_misc.cpp): a script opens it, chooses h5 and clicks export;
// the new timestamped folder holds trace.h5 with every k-th recorded row (the panel's every-k field).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "io/scenario_file.h"
#include "io/trace_csv.h"
#include "io/trace_h5.h"
#include "tests/test_support.h"
#include "ui/headless/script_run.h"

namespace snakesim::ui {
namespace {

TEST(UiExportPanel, ExportsTheChosenTraceFormatEveryKthStep) {
  const Script script = LoadScript(std::string(SNAKESIM_SOURCE_DIR) + "/tests/scripts/export_h5.txt");
  Session s(LoadScenario(ResolveScenarioPath(script.scenario)));
  UiState ui;
  ui.export_dir = test::TempDir("export_panel");
  ui.export_trace.trace_every = 3;  // as typed into the panel's "every k-th step" field
  const ScriptRunResult r = RunScriptHeadless(script, s, ui, ScriptRunOptions{});
  ASSERT_EQ(r.error, "");
  EXPECT_EQ(ui.export_trace.format, TraceFormat::kH5);  // the click chose it
  int exports = 0;
  for (const auto& e : std::filesystem::directory_iterator(ui.export_dir)) {
    if (!e.is_directory()) continue;
    ++exports;
    EXPECT_FALSE(std::filesystem::exists(e.path() / "trace.csv"));
    ASSERT_TRUE(std::filesystem::exists(e.path() / "trace.h5")) << e.path();
    EXPECT_TRUE(std::filesystem::exists(e.path() / "metrics.json"));
    const TraceData t = LoadTrace((e.path() / "trace.h5").string());
    // The window's record keeps a row every record_period (docs/live_sessions.md): every 3rd of those, over
    // the 0.2 s before the click.
    const double row_dt = std::max(s.options().record_period, s.control_dt());
    ASSERT_GE(t.rows, 6u);
    const std::vector<double>& time = *t.column("t");
    EXPECT_NEAR(time[1] - time[0], 3. * row_dt, 1e-9);
    EXPECT_FALSE(ReadTraceH5Info((e.path() / "trace.h5").string()).scenario_json.empty());  // as run
  }
  EXPECT_EQ(exports, 1);
}

}  // namespace
}  // namespace snakesim::ui

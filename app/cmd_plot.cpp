// `snakesim plot TRACE [--size WxH] [--scale S] [--title T] --out fig.png|fig.svg|fig.pdf`: the paper's
// panels from a trace.csv or trace.h5 (figure/trace_figures.h, the figure the app's plot widget draws),
// written by cairo in the format of --out's extension (figure/cairo_figure.h).
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/gui.h"
#include "figure/cairo_figure.h"
#include "figure/trace_figures.h"
#include "io/atomic_file.h"
#include "io/json_reader.h"
#include "io/trace_h5.h"

namespace snakesim::app {

namespace {
struct PlotArgs {
  std::string trace, out, size = "1400x1000", title;
  bool title_given = false;
  double scale = 1.;
};

// The scenario a trace belongs to: trace.h5's attribute, else the "scenario" of the metrics.json beside it;
// "" when neither says.
std::string PlotScenarioName(const std::string& trace_path) {
  const std::string ext = std::filesystem::path(trace_path).extension().string();
  if (ext == ".h5" || ext == ".hdf5")
    if (const std::string name = ReadTraceH5Info(trace_path).scenario_name; !name.empty()) return name;
  const std::filesystem::path metrics = std::filesystem::path(trace_path).parent_path() / "metrics.json";
  std::ifstream in(metrics);
  if (!in) return "";
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  return !j.is_discarded() && j.is_object() && j.contains("scenario") && j["scenario"].is_string()
             ? j["scenario"].get<std::string>()
             : "";
}

int DoPlot(const PlotArgs& a) {
  int w = 0, h = 0;
  if (std::sscanf(a.size.c_str(), "%dx%d", &w, &h) != 2 || w < 200 || h < 200 || w > 8192 || h > 8192)
    throw InputError("--size " + a.size + ": expected WxH, e.g. 1400x1000");
  const figure::FigureFormat format = figure::FigureFormatOf(a.out, "--out");  // before reading the trace
  if (const std::filesystem::path dir = std::filesystem::path(a.out).parent_path(); !dir.empty())
    PrepareOutputDir(dir.string(), "--out");
  const TraceData trace = LoadTrace(a.trace);
  const std::string title = a.title_given ? a.title : PlotScenarioName(a.trace);
  const figure::FigureSize size{w, h, a.scale};
  WriteFileAtomically(a.out, figure::RenderFigure(figure::TraceFigure(trace, title), format, size));
  std::cout << fmt::format("wrote {} ({}, {}x{}, {} rows of {})\n", a.out, figure::ToString(format), w, h,
                           trace.rows, a.trace);
  return 0;
}
}  // namespace

Action AddPlotCommand(CLI::App& app) {
  auto a = std::make_shared<PlotArgs>();
  CLI::App* c = app.add_subcommand("plot",
                                   "Draw the paper's panels from a trace.csv or trace.h5 into a PNG, SVG or "
                                   "PDF file (by --out's extension)");
  c->add_option("trace", a->trace,
                "trace.csv or trace.h5 written by run, sweep, reproduce or the app's export")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--out", a->out, "Figure file to write: .png, .svg or .pdf")->required();
  c->add_option("--size", a->size, "Size WxH (pixels for PNG, points for SVG and PDF)")
      ->capture_default_str();
  c->add_option("--title", a->title, "Figure title (default: the trace's scenario name; '' for none)");
  c->add_option("--scale", a->scale, "Text and line scale")
      ->check(CLI::Range(0.5, 4.))
      ->capture_default_str();
  return [c, a]() -> int {
    if (!c->parsed()) return -1;
    a->title_given = c->count("--title") > 0;
    return DoPlot(*a);
  };
}

}  // namespace snakesim::app

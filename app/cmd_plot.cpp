// `snakesim plot TRACE.csv [--size WxH] [--title T] --out fig.png`: the paper's panels from a trace, drawn
// headless with the app's plot widget (ui/trace_figure.h).
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "app/gui.h"
#include "io/json_reader.h"
#include "ui/headless/renderer.h"
#include "ui/screenshot.h"
#include "ui/trace_figure.h"

namespace snakesim::app {

namespace {
struct PlotArgs {
  std::string trace, out, size = "1400x1000", title;
  double scale = 1.;
};

int DoPlot(const PlotArgs& a) {
  int w = 0, h = 0;
  if (std::sscanf(a.size.c_str(), "%dx%d", &w, &h) != 2 || w < 200 || h < 200 || w > 8192 || h > 8192)
    throw InputError("--size " + a.size + ": expected WxH, e.g. 1400x1000");
  const TraceData trace = LoadTrace(a.trace);
  ui::HeadlessRenderer r(w, h, static_cast<float>(a.scale));
  if (!r.ok()) {
    std::cerr << "snakesim: plot: " << r.error() << "\n";
    return 1;
  }
  const std::string title =
      a.title.empty() ? std::filesystem::path(a.trace).parent_path().filename().string() + "/trace.csv"
                      : a.title;
  for (int k = 0; k < 2; ++k)
    r.draw([&](ImDrawList* dl) {
      ui::DrawTraceFigure(dl, ImVec2(0, 0), ImVec2(static_cast<float>(w), static_cast<float>(h)), trace,
                          title);
    });
  if (const std::string e = ui::WritePng(a.out, r.pixels(), w, h); !e.empty()) throw InputError(e);
  std::cout << fmt::format("wrote {} ({}x{}, {} rows of {})\n", a.out, w, h, trace.rows, a.trace);
  return 0;
}
}  // namespace

Action AddPlotCommand(CLI::App& app) {
  auto a = std::make_shared<PlotArgs>();
  CLI::App* c = app.add_subcommand("plot", "Draw the paper's panels from a trace.csv into a PNG (headless)");
  c->add_option("trace", a->trace, "trace.csv written by run, sweep, gui export or script")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--out", a->out, "PNG file to write")->required();
  c->add_option("--size", a->size, "Image size WxH")->capture_default_str();
  c->add_option("--title", a->title, "Figure title (default: the trace's directory)");
  c->add_option("--scale", a->scale, "Text and line scale")
      ->check(CLI::Range(0.5, 4.))
      ->capture_default_str();
  return [c, a]() -> int {
    if (!c->parsed()) return -1;
    return DoPlot(*a);
  };
}

}  // namespace snakesim::app

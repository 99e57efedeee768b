#include "app/tune_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "figure/cairo_figure.h"
#include "figure/figure.h"
#include "io/atomic_file.h"

namespace snakesim::app {

namespace {
namespace fs = std::filesystem;
}  // namespace

void WriteConvergencePlot(const std::vector<TuneRun>& runs, const std::string& objective,
                          const std::string& path) {
  figure::Figure f;
  f.title = "snakesim tune: objective per evaluation";
  f.columns = runs.size() > 1 ? 2 : 1;
  for (const TuneRun& r : runs) {
    std::vector<double> x, y, best;
    for (const TuneEval& e : r.history) {
      x.push_back(e.index);
      y.push_back(e.score.objective);
      best.push_back(best.empty() ? e.score.objective : std::min(best.back(), e.score.objective));
    }
    figure::Axes a;
    a.title = r.label.empty() ? "" : r.label;
    a.x_label = "evaluation";
    std::string name;  // the metric's name as text: its underscores are not subscripts (figure/markup.h)
    for (char ch : objective) name += ch == '_' ? std::string("\\_") : std::string(1, ch);
    a.y_label = "objective (" + name + ")";
    const int n = static_cast<int>(x.size());
    const double* px = f.keep(x);
    a.series.push_back({"each evaluation", px, f.keep(y), n, {90, 120, 200, 255}, 1.2f, true});
    a.series.push_back({"best so far", px, f.keep(best), n, {200, 60, 40, 255}, 2.2f, false});
    f.panels.push_back(std::move(a));
  }
  const int rows = static_cast<int>((runs.size() + f.columns - 1) / f.columns);
  figure::WriteFigure(f, path, figure::FigureSize{1200, std::min(2400, 500 * rows + 200), 1.});
}

std::string WriteTuneOutputs(const std::string& out, const TuneOptions& o, const std::vector<TuneRun>& runs,
                             const nlohmann::json& tuned_doc, const TuneEvaluation& e, TuneReportMeta meta) {
  const fs::path dir(out);
  WriteFileAtomically((dir / "tuned.json").string(), tuned_doc.dump(2) + "\n");
  fs::create_directories(dir / "fig");
  meta.figure = "fig/convergence.png";
  WriteConvergencePlot(runs, o.problem.objective, (dir / meta.figure).string());
  if (!o.eval_seeds.empty()) {
    WriteFileAtomically((dir / "eval_scenario.csv").string(), AtlasCsv(e.start_rows));
    WriteFileAtomically((dir / "eval_tuned.csv").string(), AtlasCsv(e.tuned_rows));
  }
  WriteFileAtomically((dir / "tune.json").string(), TuneJson(o, runs, tuned_doc, e, meta).dump(2) + "\n");
  const std::string md = TuneMarkdown(o, runs, e, meta);
  WriteFileAtomically((dir / "tune.md").string(), md);
  return md;
}

}  // namespace snakesim::app

#include "app/tune_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "figure/cairo_figure.h"
#include "figure/figure.h"
#include "io/atomic_file.h"
#include "io/input_error.h"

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

namespace {

constexpr const char* kEvalFile = "eval.csv";

// "scenario,<atlas line>" and "tuned,<atlas line>" lines, in the order of `rows`.
std::string EvalLines(const std::vector<AtlasRow>& rows, const std::vector<bool>& tuned) {
  const std::string csv = AtlasCsv(rows);
  std::string out;
  size_t p = csv.find('\n') + 1, k = 0;
  while (p < csv.size()) {
    const size_t e = csv.find('\n', p);
    out += std::string(tuned[k++] ? "tuned," : "scenario,") + csv.substr(p, e - p + 1);
    p = e + 1;
  }
  return out;
}

std::vector<AtlasRow> EvalRowsOf(const std::string& text, const std::string& which, double within) {
  const std::string header = AtlasCsv({});
  std::string csv = header;
  size_t p = text.find('\n') + 1;  // after eval.csv's header
  while (p < text.size()) {
    const size_t e = text.find('\n', p);
    const std::string line = text.substr(p, e - p + 1);
    if (line.rfind(which + ",", 0) == 0) csv += line.substr(which.size() + 1);
    p = e + 1;
  }
  std::vector<AtlasRow> rows = ParseAtlasCsv(csv, std::string(kEvalFile) + " (" + which + ")");
  MarkRecovered(rows, within);
  return rows;
}

}  // namespace

int WriteTuneEvaluationShard(const std::string& out, const TuneOptions& o, const std::vector<TuneRun>& runs,
                             const nlohmann::json& tuned_doc, const ShardSpec& shard, TuneReportMeta meta) {
  const AtlasPlan a = MakeTuneSetPlan(o.problem, o.problem.doc, o.eval_seeds);
  const AtlasPlan b = MakeTuneSetPlan(o.problem, tuned_doc, o.eval_seeds);
  const int na = static_cast<int>(a.cases.size()), total = na + static_cast<int>(b.cases.size());
  const std::vector<int> mine = ShardRuns(total, shard);
  std::vector<int> ra, rb;
  for (int k : mine) (k < na ? ra : rb).push_back(k < na ? k : k - na);
  std::vector<AtlasRow> rows = ra.empty() ? std::vector<AtlasRow>{} : RunAtlas(a, o.problem.jobs, ra);
  std::vector<bool> tuned(rows.size(), false);
  if (!rb.empty())
    for (AtlasRow& r : RunAtlas(b, o.problem.jobs, rb)) rows.push_back(std::move(r)), tuned.push_back(true);
  WriteFileAtomically((fs::path(out) / kEvalFile).string(), "gains," + AtlasCsv({}) + EvalLines(rows, tuned));
  ShardManifest m;
  m.command = "tune";
  m.index = shard.index, m.count = shard.count, m.total = total, m.runs = mine;
  std::vector<std::string> keys = AtlasRunKeys(a);
  for (const std::string& k : AtlasRunKeys(b)) keys.push_back("tuned|" + k);
  m.fingerprint = ShardFingerprint(keys);
  m.files = {{kEvalFile, 1}};
  nlohmann::json history = nlohmann::json::array();
  for (const TuneRun& r : runs) {
    std::vector<double> f;
    for (const TuneEval& e : r.history) f.push_back(e.score.objective);
    history.push_back({{"label", r.label}, {"objectives", f}});
  }
  meta.figure = "fig/convergence.png";
  m.meta = {{"head_md", TuneMarkdownHead(o, runs, meta)},
            {"tune_json", TuneJson(o, runs, tuned_doc, TuneEvaluation{}, meta)},
            {"scoring", TuneScoringJson(o.problem)},
            {"eval_seeds", o.eval_seeds},
            {"history", history}};
  WriteShardManifest(out, m);
  std::cout << fmt::format(
      "wrote {}/{} and {}/shard.json (shard {}/{}: {} of {} evaluation runs); combine the shards "
      "with snakesim merge\n",
      out, kEvalFile, out, shard.index, shard.count, mine.size(), total);
  return 0;
}

int MergeTune(const MergedShards& m, const std::string& out) {
  const nlohmann::json& meta = m.manifest.meta;
  TuneProblem p;
  std::vector<unsigned> seeds;
  std::vector<TuneRun> runs;
  nlohmann::json tune_json;
  std::string head;
  try {
    p = TuneScoringFromJson(meta.at("scoring"));
    seeds = meta.at("eval_seeds").get<std::vector<unsigned>>();
    head = meta.at("head_md").get<std::string>();
    tune_json = meta.at("tune_json");
    for (const nlohmann::json& h : meta.at("history")) {
      TuneRun r;
      r.label = h.at("label").get<std::string>();
      int k = 0;
      for (double f : h.at("objectives").get<std::vector<double>>()) {
        TuneEval e;
        e.index = ++k, e.score.objective = f;
        r.history.push_back(e);
      }
      runs.push_back(std::move(r));
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(m.dirs.at(0) + "/shard.json: bad tune meta (" + e.what() + ")");
  }
  const std::string& text = m.files.at(kEvalFile);
  TuneEvaluation e;
  e.start_rows = EvalRowsOf(text, "scenario", p.recovered_within);
  e.tuned_rows = EvalRowsOf(text, "tuned", p.recovered_within);
  e.start = ScoreTuneRows(p, e.start_rows);
  e.tuned = ScoreTuneRows(p, e.tuned_rows);
  const fs::path dir(out);
  fs::create_directories(dir / "fig");
  WriteConvergencePlot(runs, p.objective, (dir / "fig/convergence.png").string());
  WriteFileAtomically((dir / "tuned.json").string(), tune_json.at("scenario").dump(2) + "\n");
  WriteFileAtomically((dir / "eval_scenario.csv").string(), AtlasCsv(e.start_rows));
  WriteFileAtomically((dir / "eval_tuned.csv").string(), AtlasCsv(e.tuned_rows));
  tune_json["evaluation"] = TuneEvaluationJson(seeds, e);
  WriteFileAtomically((dir / "tune.json").string(), tune_json.dump(2) + "\n");
  WriteFileAtomically((dir / "tune.md").string(), head + TuneEvaluationMarkdown(seeds, p.objective, e));
  std::cout << fmt::format(
      "merged {} shard(s) of the evaluation ({} runs) into {}: tune.md, tune.json, tuned.json; "
      "recovered cells {}/{} (scenario's) -> {}/{} (tuned)\n",
      m.dirs.size(), m.manifest.total, out, e.start.recovered_cells, e.start.cells, e.tuned.recovered_cells,
      e.tuned.cells);
  return 0;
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

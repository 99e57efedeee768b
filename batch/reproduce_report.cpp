#include "batch/reproduce_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "batch/paper_table.h"

namespace snakesim {

namespace {

// The initial shape of the paper scenarios (docs/model.md), the first row of each base in the shape table.
constexpr const char* kDefaultShape = "serpenoid";

double PaperValue(const Scenario& s, const std::string& key) { return s.paper_figure(key); }

std::string Num(double v) { return std::isfinite(v) ? fmt::format("{:.3g}", v) : "–"; }

const ReproRun* Find(const std::vector<ReproRun>& runs, const std::string& name, PlantType plant) {
  for (const ReproRun& r : runs)
    if (r.scenario.name == name && r.scenario.plant.type == plant) return &r;
  return nullptr;
}

// The distinct scenario names (or, for variants, the names they vary), in order of appearance.
std::vector<std::string> Names(const std::vector<ReproRun>& runs, bool variant_of = false) {
  std::vector<std::string> names;
  for (const ReproRun& r : runs) {
    const std::string& n = variant_of ? r.variant_of : r.scenario.name;
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  }
  return names;
}

// "box2d / model (paper)" for one metric of one scenario.
std::string BothPlants(const std::vector<ReproRun>& runs, const std::string& name, const std::string& key) {
  const ReproRun* b = Find(runs, name, PlantType::kBox2d);
  const ReproRun* m = Find(runs, name, PlantType::kModel);
  std::string cell = b ? Num(b->metrics.get(key)) : "–";
  cell += " / " + (m ? Num(m->metrics.get(key)) : std::string("–"));
  const ReproRun* any = b ? b : m;
  const double p = any ? PaperValue(any->scenario, key) : std::nan("");
  if (std::isfinite(p)) cell += " (" + Num(p) + ")";
  return cell;
}

std::string FirstSentence(const std::string& text) {
  const size_t dot = text.find(". ");
  return dot == std::string::npos ? text : text.substr(0, dot + 1);
}

double Median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t k = v.size() / 2;
  return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
}

std::string Chomp(std::string s) {
  if (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

std::string JoinWith(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : sep) + p;
  return out;
}

// Measured / paper on the Box2D plant for every figure the paper gives.
std::string Ratios(const ReproRun& r) {
  std::string out;
  for (const auto& [k, p] : r.scenario.paper) {
    const double v = r.metrics.get(k);
    if (!std::isfinite(v) || p == 0.) continue;
    out += fmt::format("{}{} {:.2f}×", out.empty() ? "" : ", ", k, v / p);
  }
  return out;
}

std::string CaseTable(const std::vector<ReproRun>& runs) {
  std::vector<TableRow> rows;
  for (const ReproRun& r : runs) rows.push_back(TableRow{r.scenario, r.metrics, r.wall_seconds});
  return Chomp(TableMarkdown(rows));
}

// Sets block `key` to figure `figure` drawn with `section` (its path added to values), to why it is missing,
// or leaves it out when it was not asked for.
void SetFigure(TemplateValues& into, const std::string& key, const ReportTemplate& t, const ReproduceData& d,
               const std::string& figure, const std::string& section, TemplateValues values = {}) {
  const auto it = d.figures.find(figure);
  if (it != d.figures.end())
    into.text(key, t.Fill(section, values.text("path", it->second)));
  else if (!d.figure_error.empty())
    into.text(key, t.Fill("figure_missing", TemplateValues().text("reason", d.figure_error)));
}

std::string SummaryText(const ReproduceData& d, const ReportTemplate& t) {
  std::vector<std::string> rows;
  for (const std::string& name : Names(d.cases)) {
    const ReproRun* b = Find(d.cases, name, PlantType::kBox2d);
    const ReproRun* any = b ? b : Find(d.cases, name, PlantType::kModel);
    const bool estimated = any->scenario.estimator != EstimatorKind::kTruth;
    rows.push_back(
        t.Fill("summary_row",
               TemplateValues()
                   .text("scenario", name)
                   .text("estimator", ToString(any->scenario.estimator))
                   .text("max_err_x", BothPlants(d.cases, name, "max_err_x"))
                   .text("max_err_y", BothPlants(d.cases, name, "max_err_y"))
                   .text("mean_err_theta", BothPlants(d.cases, name, "mean_err_theta"))
                   .text("estimation", estimated && b ? Num(b->metrics.get("rms_est_err_pos")) + " / " +
                                                            Num(b->metrics.get("rms_est_err_phi"))
                                                      : "–")));
  }
  return t.Fill("summary", TemplateValues().rows("rows", rows));
}

std::string CaseText(const ReproduceData& d, const ReportTemplate& t, const std::string& name) {
  std::vector<ReproRun> runs;
  for (const ReproRun& r : d.cases)
    if (r.scenario.name == name) runs.push_back(r);
  std::vector<std::string> lines;
  for (const ReproRun& r : runs) {
    TemplateValues v;
    v.text("plant", ToString(r.scenario.plant.type))
        .text("duration", fmt::format("{:.0f}", r.metrics.get("duration")))
        .text("wall_seconds", fmt::format("{:.1f}", r.wall_seconds))
        .text("dir", r.dir);
    if (r.scenario.estimator != EstimatorKind::kTruth)
      v.text("estimation", t.Fill("case_run_estimation",
                                  TemplateValues()
                                      .text("estimator", ToString(r.scenario.estimator))
                                      .text("rms_est_err_pos", Num(r.metrics.get("rms_est_err_pos")))
                                      .text("rms_est_err_phi", Num(r.metrics.get("rms_est_err_phi")))));
    if (const std::string ratios = Ratios(r); !ratios.empty())
      v.text("ratios", t.Fill("case_run_ratios", TemplateValues().text("ratios", ratios)));
    if (r.metrics.diverged)
      v.text("diverged", t.Fill("case_run_diverged", TemplateValues().text("reason", r.metrics.divergence)));
    lines.push_back(t.Fill("case_run", v));
  }
  TemplateValues v;
  v.text("name", name)
      .text("description", FirstSentence(runs.front().scenario.description))
      .text("table", CaseTable(runs))
      .rows("runs", lines);
  SetFigure(v, "figure", t, d, "case:" + name, "figure_case", TemplateValues().text("name", name));
  if (const std::string note = t.Note(name); !note.empty()) v.text("note", note);
  return t.Fill("case", v);
}

std::string SeedSpreadText(const ReproduceData& d, const ReportTemplate& t) {
  const char* keys[3] = {"max_err_x", "max_err_y", "mean_err_theta"};
  std::vector<std::string> rows, ranges;
  for (const std::string& base : Names(d.seed_runs, true)) {
    std::vector<const ReproRun*> runs;
    if (const ReproRun* r = Find(d.cases, base, PlantType::kBox2d)) runs.push_back(r);
    for (const ReproRun& r : d.seed_runs)
      if (r.variant_of == base) runs.push_back(&r);
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (const ReproRun* r : runs) {
      TemplateValues v;
      v.text("scenario", base).text("seed", fmt::format("{}", r->scenario.seed));
      for (int i = 0; i < 3; ++i) {
        const double x = r->metrics.get(keys[i]);
        v.text(keys[i], Num(x));
        lo[i] = std::min(lo[i], x), hi[i] = std::max(hi[i], x);
      }
      rows.push_back(t.Fill("seed_row", v));
    }
    const Scenario& sc = runs.front()->scenario;
    TemplateValues v;
    v.text("scenario", base);
    for (int i = 0; i < 3; ++i)
      v.text(std::string(keys[i]) + "_min", Num(lo[i]))
          .text(std::string(keys[i]) + "_max", Num(hi[i]))
          .text(std::string(keys[i]) + "_paper", Num(PaperValue(sc, keys[i])));
    ranges.push_back(t.Fill("seed_range", v));
  }
  return t.Fill("seed_spread", TemplateValues().rows("rows", rows).rows("ranges", ranges));
}

std::string InitialShapeText(const ReproduceData& d, const ReportTemplate& t) {
  const char* keys[4] = {"max_err_x", "max_err_y", "mean_err_theta", "max_err_theta_after_10s"};
  std::vector<std::string> rows;
  for (const std::string& base : Names(d.shape_runs, true)) {
    std::vector<std::pair<std::string, const ReproRun*>> runs;
    if (const ReproRun* r = Find(d.cases, base, PlantType::kBox2d)) runs.emplace_back(kDefaultShape, r);
    for (const ReproRun& r : d.shape_runs)
      if (r.variant_of == base) runs.emplace_back(r.label, &r);
    for (const auto& [label, r] : runs) {
      TemplateValues v;
      v.text("scenario", base).text("shape", label);
      for (const char* k : keys) v.text(k, Num(r->metrics.get(k)));
      rows.push_back(t.Fill("shape_row", v));
    }
    TemplateValues v;
    v.text("scenario", base);
    for (const char* k : keys) v.text(k, Num(PaperValue(runs.front().second->scenario, k)));
    rows.push_back(t.Fill("shape_paper_row", v));
  }
  return t.Fill("initial_shape", TemplateValues().rows("rows", rows));
}

void SetSweep(TemplateValues& into, const ReproduceData& d, const ReportTemplate& t) {
  const std::vector<bool> outlier = SweepOutliers(d.sweep);
  std::vector<std::string> rows;
  int outliers = 0;
  for (size_t k = 0; k < d.sweep.size(); ++k) {
    const SweepRow& r = d.sweep[k];
    std::vector<std::string> notes;
    if (outlier[k]) notes.push_back(t.Fill("sweep_outlier")), ++outliers;
    if (r.metrics.diverged)
      notes.push_back(t.Fill("sweep_diverged", TemplateValues().text("reason", r.metrics.divergence)));
    rows.push_back(t.Fill("sweep_row", TemplateValues()
                                           .text("value", fmt::format("{:g}", r.value))
                                           .text("e_p", Num(r.metrics.get("e_p")))
                                           .text("e_o", Num(r.metrics.get("e_o")))
                                           .text("max_err_x", Num(r.metrics.get("max_err_x")))
                                           .text("max_err_y", Num(r.metrics.get("max_err_y")))
                                           .text("note", JoinWith(notes, ", "))));
  }
  into.text("sweep_scenario", d.sweep_scenario)
      .text("sweep_from", fmt::format("{}", d.sweep.empty() ? 0. : d.sweep.front().value))
      .text("sweep_to", fmt::format("{}", d.sweep.empty() ? 0. : d.sweep.back().value))
      .text("outlier_factor", fmt::format("{:g}", kOutlierFactor))
      .rows("sweep_rows", rows)
      .text("outlier_count", fmt::format("{}", outliers))
      .text("sweep_runs", fmt::format("{}", d.sweep.size()));
}

// The J = 0.22 table's rows and the verdict, both left out without such runs.
void SetInertia(TemplateValues& into, const ReproduceData& d, const ReportTemplate& t) {
  if (d.literal_j.empty()) return;
  std::vector<std::string> rows;
  double err_rod = 0., err_literal = 0.;
  for (const ReproRun& lj : d.literal_j) {
    const ReproRun* rod = Find(d.cases, lj.variant_of, PlantType::kBox2d);
    for (const ReproRun* r : {rod, &lj}) {
      if (!r) continue;
      rows.push_back(
          t.Fill("inertia_row", TemplateValues()
                                    .text("scenario", r->scenario.name)
                                    .text("J", fmt::format("{:g}", r->scenario.robot.J))
                                    .text("max_err_x", Num(r->metrics.get("max_err_x")))
                                    .text("max_err_y", Num(r->metrics.get("max_err_y")))
                                    .text("mean_err_theta", Num(r->metrics.get("mean_err_theta")))
                                    .text("max_tau_norm", Num(r->metrics.get("max_tau_norm")))
                                    .text("note", r->metrics.diverged ? t.Fill("inertia_diverged") : "")));
      double rel = 0.;
      for (const std::string key : {"max_err_x", "max_err_y", "mean_err_theta"}) {
        const double p = PaperValue(r->scenario, key), v = r->metrics.get(key);
        rel += std::isfinite(v) && std::isfinite(p) && p > 0. ? std::abs(std::log(v / p)) : 10.;
      }
      (r == &lj ? err_literal : err_rod) += rel;
    }
    const double p_x = PaperValue(lj.scenario, "max_err_x");
    if (std::isfinite(p_x))
      rows.push_back(t.Fill("inertia_paper_row",
                            TemplateValues()
                                .text("scenario", lj.variant_of)
                                .text("max_err_x", Num(p_x))
                                .text("max_err_y", Num(PaperValue(lj.scenario, "max_err_y")))
                                .text("mean_err_theta", Num(PaperValue(lj.scenario, "mean_err_theta")))));
  }
  into.rows("inertia_rows", rows)
      .text("inertia_verdict",
            t.Fill("inertia_verdict",
                   TemplateValues()
                       .text("err_rod", fmt::format("{:.2f}", err_rod))
                       .text("err_literal", fmt::format("{:.2f}", err_literal))
                       .text("closer", t.Fill(err_rod <= err_literal ? "inertia_rod" : "inertia_literal"))));
}

}  // namespace

std::vector<bool> SweepOutliers(const std::vector<SweepRow>& rows) {
  std::vector<double> ep, eo;
  for (const SweepRow& r : rows)
    if (!r.metrics.diverged) ep.push_back(r.metrics.get("e_p")), eo.push_back(r.metrics.get("e_o"));
  const double mp = Median(ep), mo = Median(eo);
  std::vector<bool> out;
  for (const SweepRow& r : rows) {
    const double p = r.metrics.get("e_p"), o = r.metrics.get("e_o");
    out.push_back(r.metrics.diverged || !std::isfinite(p) || !std::isfinite(o) ||
                  (std::isfinite(mp) && p > kOutlierFactor * mp) ||
                  (std::isfinite(mo) && o > kOutlierFactor * mo));
  }
  return out;
}

std::string ReproduceSummaryMarkdown(const ReproduceData& d, const ReportTemplate& t) {
  return SummaryText(d, t) + "\n";
}

std::string ReproduceReportMarkdown(const ReproduceData& d, const ReportTemplate& t) {
  TemplateValues v;
  v.text("command", d.command)
      .text("jobs", fmt::format("{}", d.jobs))
      .text("wall_seconds", fmt::format("{:.0f}", d.wall_seconds))
      .text("summary", SummaryText(d, t))
      .text("all_runs", [&] {
        std::vector<ReproRun> all = d.cases;
        all.insert(all.end(), d.literal_j.begin(), d.literal_j.end());
        return CaseTable(all);
      }());
  if (d.quick) v.text("quick_notice", t.Fill("quick_notice"));
  std::vector<std::string> cases;
  for (const std::string& name : Names(d.cases)) cases.push_back(CaseText(d, t, name));
  if (!cases.empty()) v.text("cases", JoinWith(cases, "\n\n"));
  if (!d.seed_runs.empty()) v.text("seed_spread", SeedSpreadText(d, t));
  if (!d.shape_runs.empty()) v.text("initial_shape", InitialShapeText(d, t));
  v.text("fig3_max_diff_joint1", Num(d.stats.fig3_max_diff_joint1))
      .text("fig3_max_diff_joint5", Num(d.stats.fig3_max_diff_joint5));
  SetFigure(v, "fig3_figure", t, d, "fig3", "figure_fig3");
  SetSweep(v, d, t);
  SetFigure(v, "fig11_figure", t, d, "fig11", "figure_fig11");
  v.text("fig14_mean_diff_joint4", Num(d.stats.fig14_mean_diff_joint4))
      .text("fig14_mean_diff_joint7", Num(d.stats.fig14_mean_diff_joint7))
      .text("fig14_max_cmd_joint4", Num(d.stats.fig14_max_cmd_joint4))
      .text("fig14_max_cmd_joint7", Num(d.stats.fig14_max_cmd_joint7));
  SetFigure(v, "fig14_figure", t, d, "fig14", "figure_fig14");
  SetInertia(v, d, t);
  return t.Fill("report", v) + "\n";
}

std::string ReproduceSummaryMarkdown(const ReproduceData& d) {
  return ReproduceSummaryMarkdown(d, LoadReproduceTemplate());
}

std::string ReproduceReportMarkdown(const ReproduceData& d) {
  return ReproduceReportMarkdown(d, LoadReproduceTemplate());
}

}  // namespace snakesim

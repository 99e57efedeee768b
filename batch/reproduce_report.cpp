#include "batch/reproduce_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "batch/paper_table.h"
#include "batch/reproduce_notes.h"

namespace snakesim {

namespace {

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

std::string DivergedNote(const ReproRun* r) {
  return r && r->metrics.diverged ? " **diverged: " + r->metrics.divergence + "**" : "";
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

std::string Figure(const ReproduceData& d, const std::string& key, const std::string& alt) {
  const auto it = d.figures.find(key);
  if (it == d.figures.end())
    return d.figure_error.empty() ? "" : fmt::format("*(figure not drawn: {})*\n\n", d.figure_error);
  return fmt::format("![{}]({})\n\n", alt, it->second);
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

void CaseTable(std::string& out, const std::vector<ReproRun>& runs) {
  std::vector<TableRow> rows;
  for (const ReproRun& r : runs) rows.push_back(TableRow{r.scenario, r.metrics, r.wall_seconds});
  out += TableMarkdown(rows);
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

std::string ReproduceSummaryMarkdown(const ReproduceData& d) {
  std::string out =
      "| scenario | estimator | max e_x [m] | max e_y [m] | mean e_θ [rad] | est. RMS error pos [m] / φ "
      "[rad] |\n"
      "|---|---|---|---|---|---|\n";
  for (const std::string& name : Names(d.cases)) {
    const ReproRun* b = Find(d.cases, name, PlantType::kBox2d);
    const ReproRun* any = b ? b : Find(d.cases, name, PlantType::kModel);
    const bool estimated = any->scenario.estimator != EstimatorKind::kTruth;
    out += fmt::format("| {} | {} | {} | {} | {} | {} |\n", name, ToString(any->scenario.estimator),
                       BothPlants(d.cases, name, "max_err_x"), BothPlants(d.cases, name, "max_err_y"),
                       BothPlants(d.cases, name, "mean_err_theta"),
                       estimated && b ? Num(b->metrics.get("rms_est_err_pos")) + " / " +
                                            Num(b->metrics.get("rms_est_err_phi"))
                                      : "–");
  }
  out +=
      "\nCells: Box2D plant / analytic model plant (the paper's figure in parentheses); estimation errors on "
      "the Box2D plant.\n";
  return out;
}

std::string ReproduceReportMarkdown(const ReproduceData& d) {
  std::string out = "# Reproduction report\n\n";
  out += fmt::format(
      "Generated by `{}` ({} parallel runs, {:.0f} s wall time). Every measured number below comes from this "
      "run; the paper's (Ariizumi et al., Sections V and VI) are in parentheses. The runs' `trace.csv` and "
      "`metrics.json` are under `runs/`, the figures under `fig/`; the figures are drawn headless by the "
      "plot "
      "widget of the interactive app (`snakesim plot` draws the same panels from any trace).\n\n",
      d.command, d.jobs, d.wall_seconds);
  if (d.quick)
    out +=
        "**Quick mode (`--quick`): every run is shortened, so these numbers are not comparable with the "
        "paper's. Run without `--quick` for the report.**\n\n";
  out += "## Summary\n\n" + ReproduceSummaryMarkdown(d) + "\n";
  out += GeneralNotes() + "\n";

  out += "## Case by case\n\n";
  for (const std::string& name : Names(d.cases)) {
    std::vector<ReproRun> runs;
    for (const ReproRun& r : d.cases)
      if (r.scenario.name == name) runs.push_back(r);
    const ReproRun& first = runs.front();
    out += fmt::format("### {}\n\n{}\n\n", name, FirstSentence(first.scenario.description));
    CaseTable(out, runs);
    out += "\n";
    for (const ReproRun& r : runs) {
      out += fmt::format("- {} plant: {:.0f} s simulated in {:.1f} s wall", ToString(r.scenario.plant.type),
                         r.metrics.get("duration"), r.wall_seconds);
      if (r.scenario.estimator != EstimatorKind::kTruth)
        out += fmt::format("; {} RMS estimation error: position {} m, joint angles {} rad",
                           ToString(r.scenario.estimator), Num(r.metrics.get("rms_est_err_pos")),
                           Num(r.metrics.get("rms_est_err_phi")));
      const std::string ratios = Ratios(r);
      if (!ratios.empty()) out += "; measured / paper: " + ratios;
      out += DivergedNote(&r) + ". Trace: `" + r.dir + "/trace.csv`.\n";
    }
    out += "\n" + Figure(d, "case:" + name, name);
    const std::string note = CaseNote(name);
    if (!note.empty()) out += note + "\n\n";
  }

  if (!d.seed_runs.empty()) {
    out += "## Seed spread\n\n";
    out +=
        "The paper's numbers are one run each, with noise; so are the tables above (seed 1). The same "
        "scenarios on the Box2D plant with other seeds (the noise is the only difference) show how much one "
        "run's maxima move with the noise.\n\n";
    const std::vector<std::string> bases = Names(d.seed_runs, true);
    const char* keys[3] = {"max_err_x", "max_err_y", "mean_err_theta"};
    out += "| scenario | seed | max e_x [m] | max e_y [m] | mean e_θ [rad] |\n|---|---|---|---|---|\n";
    std::string ranges;
    for (const std::string& base : bases) {
      std::vector<const ReproRun*> runs;
      if (const ReproRun* r = Find(d.cases, base, PlantType::kBox2d)) runs.push_back(r);
      for (const ReproRun& r : d.seed_runs)
        if (r.variant_of == base) runs.push_back(&r);
      double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
      for (const ReproRun* r : runs) {
        out += fmt::format("| {} | {} |", base, r->scenario.seed);
        for (int i = 0; i < 3; ++i) {
          const double v = r->metrics.get(keys[i]);
          out += " " + Num(v) + " |";
          lo[i] = std::min(lo[i], v), hi[i] = std::max(hi[i], v);
        }
        out += "\n";
      }
      const Scenario& sc = runs.front()->scenario;
      ranges += fmt::format(
          "- {}: max e_x {}–{} m (paper {}), max e_y {}–{} m (paper {}), mean e_θ {}–{} rad "
          "(paper {}).\n",
          base, Num(lo[0]), Num(hi[0]), Num(PaperValue(sc, keys[0])), Num(lo[1]), Num(hi[1]),
          Num(PaperValue(sc, keys[1])), Num(lo[2]), Num(hi[2]), Num(PaperValue(sc, keys[2])));
    }
    out += "\nRange over the seeds:\n\n" + ranges + "\n";
  }

  if (!d.shape_runs.empty()) {
    out += "## Initial shape\n\n";
    out +=
        "The paper does not give the initial joint angles. These runs start the same scenarios (Box2D plant, "
        "seed 1) from the other shapes of docs/model.md: `serpenoid` (the default, eq. 14 integrated at "
        "t = 0), `serpenoid_plain` (α sin(−2πT i/n)) and `straight` (φ = 0).\n\n";
    out +=
        "| scenario | initial shape | max e_x [m] | max e_y [m] | mean e_θ [rad] |"
        " max e_θ, t ≥ 10 s [rad] |\n|---|---|---|---|---|---|\n";
    const std::vector<std::string> bases = Names(d.shape_runs, true);
    for (const std::string& base : bases) {
      std::vector<std::pair<std::string, const ReproRun*>> runs;
      if (const ReproRun* r = Find(d.cases, base, PlantType::kBox2d)) runs.emplace_back("serpenoid", r);
      for (const ReproRun& r : d.shape_runs)
        if (r.variant_of == base) runs.emplace_back(r.label, &r);
      for (const auto& [label, r] : runs)
        out += fmt::format("| {} | {} | {} | {} | {} | {} |\n", base, label, Num(r->metrics.get("max_err_x")),
                           Num(r->metrics.get("max_err_y")), Num(r->metrics.get("mean_err_theta")),
                           Num(r->metrics.get("max_err_theta_after_10s")));
      const Scenario& sc = runs.front().second->scenario;
      out += fmt::format("| {} | paper | {} | {} | {} | {} |\n", base, Num(PaperValue(sc, "max_err_x")),
                         Num(PaperValue(sc, "max_err_y")), Num(PaperValue(sc, "mean_err_theta")),
                         Num(PaperValue(sc, "max_err_theta_after_10s")));
    }
    out += "\n" + ShapeNote() + "\n\n";
  }

  out += "## Fig. 3: joint angles against the serpenoid\n\n";
  out += fmt::format(
      "Case 1 right turn, Box2D plant: φ_i − φ_i^r for joints 1 and 5, where φ_i^r(t) = φ_i(0) + ∫₀ᵗ φ̇_i^r "
      "is the angle a joint would have if it had followed eq. 14 from its start. Largest difference: joint 1 "
      "{} rad, joint 5 {} rad. As in the paper, the joints do not follow the serpenoid: the weights let the "
      "head's tracking win.\n\n",
      Num(d.stats.fig3_max_diff_joint1), Num(d.stats.fig3_max_diff_joint5));
  out += Figure(d, "fig3", "Fig. 3");

  out += "## Fig. 11: e_p and e_o against v_x\n\n";
  const std::vector<bool> outlier = SweepOutliers(d.sweep);
  out += fmt::format(
      "`{}` with `reference.vx` from {} to {} m/s, Box2D plant, e_p and e_o of eqs. 19-20. A run is an "
      "outlier "
      "(marked, left out of the figure's lines) when it diverged or its e_p or e_o exceeds {:g}× the sweep's "
      "median; the paper drops v_x = 0.145 (e_o = 7.03 × 10³) the same way.\n\n",
      d.sweep_scenario, d.sweep.empty() ? 0. : d.sweep.front().value,
      d.sweep.empty() ? 0. : d.sweep.back().value, kOutlierFactor);
  out += "| v_x [m/s] | e_p | e_o | max e_x [m] | max e_y [m] | note |\n|---|---|---|---|---|---|\n";
  int outliers = 0;
  for (size_t k = 0; k < d.sweep.size(); ++k) {
    const SweepRow& r = d.sweep[k];
    std::string note = r.metrics.diverged ? "diverged: " + r.metrics.divergence : "";
    if (outlier[k]) note = "outlier" + std::string(note.empty() ? "" : ", ") + note, ++outliers;
    out += fmt::format("| {:g} | {} | {} | {} | {} | {} |\n", r.value, Num(r.metrics.get("e_p")),
                       Num(r.metrics.get("e_o")), Num(r.metrics.get("max_err_x")),
                       Num(r.metrics.get("max_err_y")), note);
  }
  out += fmt::format("\n{} of {} runs are outliers by this rule.\n\n", outliers, d.sweep.size());
  out += Figure(d, "fig11", "Fig. 11");
  out += SweepNote() + "\n\n";

  out += "## Section VI: the physics-engine check (Figs. 13-14)\n\n";
  out += fmt::format(
      "Fig. 14: torque of eq. 7 (`tau_cmd_i`) against the torque the servo motors applied (`tau_i`), first "
      "60 s: mean |τ^cmd − τ| = {} N m at joint 4 and {} N m at joint 7 (largest |τ^cmd|: {} and {} N "
      "m).\n\n",
      Num(d.stats.fig14_mean_diff_joint4), Num(d.stats.fig14_mean_diff_joint7),
      Num(d.stats.fig14_max_cmd_joint4), Num(d.stats.fig14_max_cmd_joint7));
  out += Figure(d, "fig14", "Fig. 14");

  out += "## Table I's literal J = 0.22 kg m²\n\n";
  out +=
      "Case 1 again with `robot.inertia_variant: table1_literal` (J = 0.22 kg m², Table I as printed) on the "
      "Box2D plant, beside the default rod inertia J = 2.2 × 10⁻⁴ kg m²:\n\n";
  out += "| scenario | J [kg m²] | max e_x [m] | max e_y [m] | mean e_θ [rad] | max ‖τ‖ [N m] | note |\n";
  out += "|---|---|---|---|---|---|---|\n";
  double err_rod = 0., err_literal = 0.;
  for (const ReproRun& lj : d.literal_j) {
    const ReproRun* rod = Find(d.cases, lj.variant_of, PlantType::kBox2d);
    for (const ReproRun* r : {rod, &lj}) {
      if (!r) continue;
      out += fmt::format("| {} | {:g} | {} | {} | {} | {} | {} |\n", r->scenario.name, r->scenario.robot.J,
                         Num(r->metrics.get("max_err_x")), Num(r->metrics.get("max_err_y")),
                         Num(r->metrics.get("mean_err_theta")), Num(r->metrics.get("max_tau_norm")),
                         r->metrics.diverged ? "diverged" : "");
      double rel = 0.;
      for (const std::string key : {"max_err_x", "max_err_y", "mean_err_theta"}) {
        const double p = PaperValue(r->scenario, key), v = r->metrics.get(key);
        rel += std::isfinite(v) && std::isfinite(p) && p > 0. ? std::abs(std::log(v / p)) : 10.;
      }
      (r == &lj ? err_literal : err_rod) += rel;
    }
    const double p_x = PaperValue(lj.scenario, "max_err_x");
    if (std::isfinite(p_x))
      out += fmt::format("| {} (paper) | | {} | {} | {} | | |\n", lj.variant_of, Num(p_x),
                         Num(PaperValue(lj.scenario, "max_err_y")),
                         Num(PaperValue(lj.scenario, "mean_err_theta")));
  }
  if (!d.literal_j.empty())
    out += fmt::format(
        "\nSum over these runs of |log(measured / paper)| for max e_x, max e_y and mean e_θ: {:.2f} with the "
        "rod "
        "J, {:.2f} with J = 0.22. **The {} reproduces the paper's numbers more closely.** {}\n\n",
        err_rod, err_literal,
        err_rod <= err_literal ? "rod inertia J = 2.2 × 10⁻⁴ kg m²" : "literal J = 0.22 kg m²",
        InertiaNote());
  out += "## All runs\n\n";
  std::vector<ReproRun> all = d.cases;
  all.insert(all.end(), d.literal_j.begin(), d.literal_j.end());
  CaseTable(out, all);
  return out;
}

}  // namespace snakesim

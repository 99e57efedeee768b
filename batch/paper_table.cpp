#include "batch/paper_table.h"

#include <fmt/format.h>

#include <cmath>

namespace snakesim {

namespace {

double Paper(const Scenario& s, const std::string& key) { return s.paper_figure(key); }

std::string Cell(double v) { return std::isfinite(v) ? fmt::format("{:.3g}", v) : "–"; }

}  // namespace

const std::vector<std::string>& TableMetrics() {
  static const std::vector<std::string> keys = {"max_err_x",
                                                "max_err_y",
                                                "max_err_theta",
                                                "t_max_err_theta",
                                                "max_err_theta_after_10s",
                                                "mean_err_theta",
                                                "mean_err_y",
                                                "e_p",
                                                "e_o",
                                                "max_tau_norm",
                                                "max_abs_phi"};
  return keys;
}

std::string TableMarkdown(const std::vector<TableRow>& rows) {
  static const std::vector<std::string> heads = {
      "max e_x [m]",      "max e_y [m]",  "max e_θ [rad]", "t of max e_θ [s]", "max e_θ, t ≥ 10 s [rad]",
      "mean e_θ [rad]",   "mean e_y [m]", "e_p (19)",      "e_o (20)",         "max ‖τ‖ [N m]",
      "max \\|φ\\| [rad]"};
  std::string out = "| scenario | plant |";
  for (const std::string& h : heads) out += " " + h + " |";
  out += "\n|---|---|";
  for (size_t i = 0; i < heads.size(); ++i) out += "---|";
  out += "\n";
  for (const TableRow& r : rows) {
    out += fmt::format("| {} | {} |", r.scenario.name, ToString(r.scenario.plant.type));
    for (const std::string& k : TableMetrics()) {
      const double p = Paper(r.scenario, k);
      out += " " + Cell(r.metrics.get(k)) + (std::isfinite(p) ? " (" + Cell(p) + ")" : "") + " |";
    }
    if (r.metrics.diverged) out += " DIVERGED: " + r.metrics.divergence;
    out += "\n";
  }
  return out;
}

std::string TableCsv(const std::vector<TableRow>& rows) {
  std::string out = "scenario,plant";
  for (const std::string& k : TableMetrics()) out += "," + k + ",paper_" + k;
  out += ",diverged,wall_seconds\n";
  for (const TableRow& r : rows) {
    out += r.scenario.name + "," + ToString(r.scenario.plant.type);
    for (const std::string& k : TableMetrics())
      out += fmt::format(",{},{}", r.metrics.get(k), Paper(r.scenario, k));
    out += fmt::format(",{},{:.3f}\n", r.metrics.diverged ? 1 : 0, r.wall_seconds);
  }
  return out;
}

}  // namespace snakesim

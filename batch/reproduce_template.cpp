#include "batch/reproduce_template.h"

#include <filesystem>

#include "io/assets.h"

namespace snakesim {

std::string ReproduceTemplatePath() {
  return (std::filesystem::path(AssetsDir()) / "report" / "reproduce.md").string();
}

const TemplateSpec& ReproduceTemplateSpec() {
  static const TemplateSpec spec = {
      {"report",
       {"command",
        "jobs",
        "wall_seconds",
        "quick_notice",
        "summary",
        "cases",
        "seed_spread",
        "initial_shape",
        "fig3_max_diff_joint1",
        "fig3_max_diff_joint5",
        "fig3_figure",
        "sweep_scenario",
        "sweep_from",
        "sweep_to",
        "outlier_factor",
        "sweep_rows",
        "outlier_count",
        "sweep_runs",
        "fig11_figure",
        "fig14_mean_diff_joint4",
        "fig14_mean_diff_joint7",
        "fig14_max_cmd_joint4",
        "fig14_max_cmd_joint7",
        "fig14_figure",
        "inertia_rows",
        "inertia_verdict",
        "all_runs"}},
      {"quick_notice", {}},
      {"summary", {"rows"}},
      {"summary_row", {"scenario", "estimator", "max_err_x", "max_err_y", "mean_err_theta", "estimation"}},
      {"case", {"name", "description", "table", "runs", "figure", "note"}},
      {"case_run", {"plant", "duration", "wall_seconds", "estimation", "ratios", "diverged", "dir"}},
      {"case_run_estimation", {"estimator", "rms_est_err_pos", "rms_est_err_phi"}},
      {"case_run_ratios", {"ratios"}},
      {"case_run_diverged", {"reason"}},
      {"figure_case", {"name", "path"}},
      {"figure_fig3", {"path"}},
      {"figure_fig11", {"path"}},
      {"figure_fig14", {"path"}},
      {"figure_missing", {"reason"}},
      {"seed_spread", {"rows", "ranges"}},
      {"seed_row", {"scenario", "seed", "max_err_x", "max_err_y", "mean_err_theta"}},
      {"seed_range",
       {"scenario", "max_err_x_min", "max_err_x_max", "max_err_x_paper", "max_err_y_min", "max_err_y_max",
        "max_err_y_paper", "mean_err_theta_min", "mean_err_theta_max", "mean_err_theta_paper"}},
      {"initial_shape", {"rows"}},
      {"shape_row",
       {"scenario", "shape", "max_err_x", "max_err_y", "mean_err_theta", "max_err_theta_after_10s"}},
      {"shape_paper_row",
       {"scenario", "max_err_x", "max_err_y", "mean_err_theta", "max_err_theta_after_10s"}},
      {"sweep_row", {"value", "e_p", "e_o", "max_err_x", "max_err_y", "note"}},
      {"sweep_outlier", {}},
      {"sweep_diverged", {"reason"}},
      {"inertia_row", {"scenario", "J", "max_err_x", "max_err_y", "mean_err_theta", "max_tau_norm", "note"}},
      {"inertia_diverged", {}},
      {"inertia_paper_row", {"scenario", "max_err_x", "max_err_y", "mean_err_theta"}},
      {"inertia_verdict", {"err_rod", "err_literal", "closer"}},
      {"inertia_rod", {}},
      {"inertia_literal", {}},
  };
  return spec;
}

ReportTemplate LoadReproduceTemplate(const std::string& path) {
  return ReportTemplate::Load(path, ReproduceTemplateSpec());
}

}  // namespace snakesim

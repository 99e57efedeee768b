#pragma once
// The reproduction report's template, assets/report/reproduce.md (found through io/assets.h's AssetsDir()):
// the prose of DIR/report.md and DIR/summary.md as named sections with {{key}} placeholders, in the format
// of batch/report_template.h. batch/reproduce_report.cpp fills these sections:
//   report                 the whole document: headings, the introduction, the general, sweep and Section VI
//                          text, the tables' headings; blocks for the computed parts
//   summary, summary_row   the README's table (DIR/summary.md, also the report's Summary)
//   case, case_run[_*]     one per paper scenario: its table, a line per plant, its figure and note
//   seed_spread, seed_*    the seed spread and its range lines
//   initial_shape, shape_* the initial-shape table
//   sweep_*                the Fig. 11 table's rows and their notes
//   inertia_*              the J = 0.22 table's rows and the verdict
//   figure_*               the figure links, and why a figure is missing
//   quick_notice           quick mode's warning
// and reads `<!-- note: NAME -->`, the note under paper scenario NAME. ReproduceTemplateSpec() gives the keys
// each section may use.
#include <string>

#include "batch/report_template.h"

namespace snakesim {

// The report's template: AssetsDir()/report/reproduce.md.
std::string ReproduceTemplatePath();
// The sections the generator fills and the keys each may hold.
const TemplateSpec& ReproduceTemplateSpec();
// The template at path checked against ReproduceTemplateSpec(): InputError naming the file, the line and
// the section or placeholder if it is missing or malformed.
ReportTemplate LoadReproduceTemplate(const std::string& path = ReproduceTemplatePath());

}  // namespace snakesim

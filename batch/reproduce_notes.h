#pragma once
// The explanatory text of the reproduction report (io/reproduce_report.h): why measured and printed numbers
// differ where they do. Kept apart from the generator so that it can be revised when the measurements are.
#include <string>

namespace snakesim {

std::string GeneralNotes();                     // after the summary table
std::string CaseNote(const std::string& name);  // per paper scenario ("" if none)
std::string SweepNote();                        // after Fig. 11
std::string InertiaNote();                      // after the J = 0.22 table
std::string ShapeNote();                        // after the initial-shape table

}  // namespace snakesim

#pragma once
// The scenario file's `diagnosis` block (sim/diagnosis_options.h, docs/scenarios.md), read and written back.
#include <nlohmann/json.hpp>

#include "io/json_reader.h"
#include "sim/scenario.h"

namespace snakesim {

// diagnosis: {detector: oracle | none | residual, on_detect: cut_power | adapt, status_words, threshold,
// dwell, nis_window}. Unknown keys and out-of-range values throw InputError naming file, key and value.
void ReadDiagnosis(JsonReader& r, Scenario& s);
// The block as the scenario file spells it (every key, defaults included).
nlohmann::json DiagnosisJson(const DiagnosisOptions& d);

}  // namespace snakesim

#pragma once
// The parameters of `snakesim tune` (batch/tune.h): numeric keys of the scenario document, each searched in
// a range [lo, hi], linearly or on a log scale, the optimiser seeing one coordinate u ∈ [0, 1] per parameter:
//   value(u) = lo + u (hi − lo),   or with --log   value(u) = lo (hi / lo)^u   (lo > 0),
//   u(value) the inverse, clipped to [0, 1] (the start: the scenario's own value).
// A key names a number ("controller.gains.K_w2.0", an array entry by index) or, with --tie, an array whose
// entries all take the one value ("controller.gains.K_phi": K_φ = k·1). A key the document lacks is read
// from the parsed scenario written back (ScenarioToJson: the defaults, e.g. the paper's gains), K_phi from
// the paper's diag(10, 20, …, 20) (sim/controller_gains.h).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace snakesim {

struct TuneParam {
  std::string key;  // dotted path into the scenario document
  double lo = 0., hi = 0.;
  bool log = false;
  bool tie = false;
};

// Checks the ranges (lo < hi, finite; lo > 0 with log) and that each key holds a number (an array of numbers
// with tie) in the document or its defaults; InputError naming the key. Returns the start values.
std::vector<double> TuneStartValues(const nlohmann::json& doc, const std::string& file,
                                    const std::vector<TuneParam>& params);

double TuneValueOf(const TuneParam& p, double u);
double TuneUnitOf(const TuneParam& p, double value);

// doc with every parameter's value written in (a tied array: every entry); the file reader checks them when
// the document is parsed.
nlohmann::json ApplyTuneValues(const nlohmann::json& doc, const std::string& file,
                               const std::vector<TuneParam>& params, const std::vector<double>& values);

// Whether `key` holds an array in the document or its defaults (a number given for it ties the entries).
bool TuneKeyHoldsArray(const nlohmann::json& doc, const std::string& file, const std::string& key);

// "A:B" → (A, B); InputError naming --range otherwise.
std::pair<double, double> ParseTuneRange(const std::string& text);

}  // namespace snakesim

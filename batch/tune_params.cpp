#include "batch/tune_params.h"

#include <fmt/format.h>

#include <cmath>

#include "io/input_error.h"
#include "io/json_reader.h"
#include "io/scenario_edit.h"
#include "io/scenario_file.h"
#include "io/scenario_json.h"

namespace snakesim {

namespace {

// The node at a dotted path, or nullptr.
const nlohmann::json* AtPath(const nlohmann::json& doc, const std::string& path) {
  const nlohmann::json* node = &doc;
  size_t a = 0;
  while (true) {
    const size_t b = path.find('.', a);
    const std::string part = path.substr(a, b == std::string::npos ? std::string::npos : b - a);
    if (node->is_object()) {
      const auto it = node->find(part);
      if (it == node->end()) return nullptr;
      node = &*it;
    } else if (node->is_array() && !part.empty() &&
               part.find_first_not_of("0123456789") == std::string::npos) {
      const size_t k = std::stoul(part);
      if (k >= node->size()) return nullptr;
      node = &(*node)[k];
    } else {
      return nullptr;
    }
    if (b == std::string::npos) return node;
    a = b + 1;
  }
}

// The document with every default written in (ScenarioToJson), K_phi included.
nlohmann::json FilledDocument(const nlohmann::json& doc, const std::string& file) {
  const Scenario s = ParseScenario(doc, file);
  nlohmann::json full = ScenarioToJson(s);
  if (!AtPath(full, "controller.gains.K_phi") && full.contains("controller") &&
      full["controller"].is_object()) {
    const Eigen::VectorXd k = s.gains.K_phi_for(s.robot.n);
    full["controller"]["gains"]["K_phi"] = std::vector<double>(k.data(), k.data() + k.size());
  }
  return full;
}

// " (did you mean 'controller.gains.K_phi'?)" for a key whose last part is misspelt, or "".
std::string NearestKey(const nlohmann::json& full, const std::string& key) {
  const size_t dot = key.rfind('.');
  const std::string parent = dot == std::string::npos ? "" : key.substr(0, dot);
  const std::string last = key.substr(dot == std::string::npos ? 0 : dot + 1);
  const nlohmann::json* node = parent.empty() ? &full : AtPath(full, parent);
  if (!node || !node->is_object()) return "";
  std::string best;
  int best_d = 4;
  for (const auto& [k, v] : node->items())
    if (const int d = EditDistance(last, k); d < best_d) best_d = d, best = k;
  return best.empty() ? "" : " (did you mean '" + (parent.empty() ? best : parent + "." + best) + "'?)";
}

}  // namespace

std::pair<double, double> ParseTuneRange(const std::string& text) {
  const size_t colon = text.find(':');
  try {
    if (colon != std::string::npos) {
      size_t u1 = 0, u2 = 0;
      const std::string a = text.substr(0, colon), b = text.substr(colon + 1);
      const double lo = std::stod(a, &u1), hi = std::stod(b, &u2);
      if (u1 == a.size() && u2 == b.size()) return {lo, hi};
    }
  } catch (const std::exception&) {
  }
  throw InputError("--range " + text + ": expected A:B, two numbers, e.g. 50:2000");
}

std::vector<double> TuneStartValues(const nlohmann::json& doc, const std::string& file,
                                    const std::vector<TuneParam>& params) {
  if (params.empty()) throw InputError("tune: give at least one --param KEY --range A:B");
  const nlohmann::json full = FilledDocument(doc, file);
  std::vector<double> start;
  for (const TuneParam& p : params) {
    const std::string what = "--param " + p.key;
    if (!std::isfinite(p.lo) || !std::isfinite(p.hi) || !(p.lo < p.hi))
      throw InputError(fmt::format("{} --range {}:{}: need finite A < B", what, p.lo, p.hi));
    if (p.log && !(p.lo > 0.))
      throw InputError(fmt::format("{} --range {}:{} --log: a log scale needs A > 0", what, p.lo, p.hi));
    const nlohmann::json* v = AtPath(doc, p.key);
    if (!v || v->is_null()) v = AtPath(full, p.key);
    if (!v)
      throw InputError(fmt::format("{}: {} has no such key (nor a default for it){}", what, file,
                                   NearestKey(full, p.key)));
    double x = 0.;
    if (p.tie) {
      if (!v->is_array() || v->empty())
        throw InputError(
            fmt::format("{} --tie: {} holds {}, not an array of numbers", what, file, v->dump()));
      for (const nlohmann::json& e : *v) {
        if (!e.is_number())
          throw InputError(fmt::format("{} --tie: {} is not an array of numbers", what, v->dump()));
        x += e.get<double>() / static_cast<double>(v->size());
      }
    } else {
      if (!v->is_number())
        throw InputError(fmt::format("{}: {} holds {}, not a number{}", what, file, v->dump(),
                                     v->is_array() ? " (an array: give --tie, or an entry as KEY.0)" : ""));
      x = v->get<double>();
    }
    start.push_back(x);
  }
  return start;
}

bool TuneKeyHoldsArray(const nlohmann::json& doc, const std::string& file, const std::string& key) {
  const nlohmann::json* v = AtPath(doc, key);
  if (v && !v->is_null()) return v->is_array();
  const nlohmann::json full = FilledDocument(doc, file);
  v = AtPath(full, key);
  return v && v->is_array();
}

double TuneValueOf(const TuneParam& p, double u) {
  u = std::min(1., std::max(0., u));
  return p.log ? std::exp(std::log(p.lo) + u * (std::log(p.hi) - std::log(p.lo))) : p.lo + u * (p.hi - p.lo);
}

double TuneUnitOf(const TuneParam& p, double value) {
  const double u =
      p.log ? (std::log(std::max(value, 1e-300)) - std::log(p.lo)) / (std::log(p.hi) - std::log(p.lo))
            : (value - p.lo) / (p.hi - p.lo);
  return std::min(1., std::max(0., u));
}

nlohmann::json ApplyTuneValues(const nlohmann::json& doc, const std::string& file,
                               const std::vector<TuneParam>& params, const std::vector<double>& values) {
  nlohmann::json d = doc;
  nlohmann::json full;
  for (size_t k = 0; k < params.size(); ++k) {
    const TuneParam& p = params[k];
    // An entry of an array the document leaves at its default (K_w2.0): the default array first.
    if (!p.tie && !AtPath(d, p.key)) {
      if (full.is_null()) full = FilledDocument(doc, file);
      const size_t dot = p.key.rfind('.');
      const std::string parent = dot == std::string::npos ? "" : p.key.substr(0, dot);
      const nlohmann::json* f = parent.empty() ? nullptr : AtPath(full, parent);
      if (f && f->is_array() && !AtPath(d, parent)) SetValueAtPath(d, parent, *f, file);
    }
    if (!p.tie) {
      SetNumberAtPath(d, p.key, values[k], file);
      continue;
    }
    // The array's length: the document's, else the defaults' (TuneStartValues checked it exists).
    const nlohmann::json* v = AtPath(d, p.key);
    size_t size = v && v->is_array() ? v->size() : 0;
    if (size == 0) {
      const nlohmann::json full = FilledDocument(doc, file);
      const nlohmann::json* f = AtPath(full, p.key);
      size = f && f->is_array() ? f->size() : 0;
    }
    SetValueAtPath(d, p.key, nlohmann::json(std::vector<double>(size, values[k])), file);
  }
  return d;
}

}  // namespace snakesim

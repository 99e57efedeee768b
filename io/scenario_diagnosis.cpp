#include "io/scenario_diagnosis.h"

#include <limits>

namespace snakesim {

void ReadDiagnosis(JsonReader& r, Scenario& s) {
  DiagnosisOptions& d = s.diagnosis;
  const std::string det = r.choice("detector", DetectorName(d.detector), {"oracle", "none", "residual"});
  d.detector = det == "residual" ? DetectorKind::kResidual
               : det == "none"   ? DetectorKind::kNone
                                 : DetectorKind::kOracle;
  d.on_detect = r.choice("on_detect", OnDetectName(d.on_detect), {"cut_power", "adapt"}) == "adapt"
                    ? OnDetect::kAdapt
                    : OnDetect::kCutPower;
  d.status_words = r.boolean("status_words", d.status_words);
  const double inf = std::numeric_limits<double>::infinity();
  d.threshold = r.number("threshold", d.threshold, 0., 1e6, true);
  d.locked_threshold = r.number("locked_threshold", d.locked_threshold, 0., 1e6, true);
  d.dwell = r.number("dwell", d.dwell, 0., 1e3);
  d.locked_dwell = r.number("locked_dwell", d.locked_dwell, 0., 1e3);
  d.nis_window = r.number("nis_window", d.nis_window, 0., inf, true);
  d.settle = r.number("settle", d.settle, 0., 1e3);
  r.finish();
}

nlohmann::json DiagnosisJson(const DiagnosisOptions& d) {
  nlohmann::json j;
  j["detector"] = DetectorName(d.detector);
  j["on_detect"] = OnDetectName(d.on_detect);
  j["status_words"] = d.status_words;
  j["threshold"] = d.threshold;
  j["locked_threshold"] = d.locked_threshold;
  j["dwell"] = d.dwell;
  j["locked_dwell"] = d.locked_dwell;
  j["nis_window"] = d.nis_window;
  j["settle"] = d.settle;
  return j;
}

}  // namespace snakesim

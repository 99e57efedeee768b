#pragma once
// The scenario's `diagnosis` block (docs/scenarios.md): who tells the controller and the estimator that a
// joint failed, and what they do about it. The detector itself is sim/diagnosis.h.
//
//   detector  oracle    told at the failure time with the true mode (every run before issue 23; the default)
//             none      never told: the controller drives a body it misunderstands (the cost of an unnoticed
//                       failure)
//             residual  told by the fault detector of sim/diagnosis.h, from what the robot has: the measured
//             q,
//                       the commanded τ and the EKF's innovations (and the actuators' status words where
//                       status_words says they exist)
//   on_detect cut_power the paper's recipe (Sec. IV): the declared joint's actuator is switched off and
//   treated
//                       as free from then on, its angle data dropped
//             adapt     the controller's and the filter's models take the diagnosed mode
#include <string>

namespace snakesim {

enum class DetectorKind { kOracle, kNone, kResidual };
enum class OnDetect { kCutPower, kAdapt };

inline const char* DetectorName(DetectorKind d) {
  return d == DetectorKind::kOracle ? "oracle" : d == DetectorKind::kNone ? "none" : "residual";
}
inline const char* OnDetectName(OnDetect o) { return o == OnDetect::kCutPower ? "cut_power" : "adapt"; }

struct DiagnosisOptions {
  DetectorKind detector = DetectorKind::kOracle;
  OnDetect on_detect = OnDetect::kCutPower;
  // The actuators report a fault of their own in a status word (paper Sec. IV: "some actuators are capable
  // of sending data that tell their status"): with `residual`, a failed actuator is declared at the control
  // step after its failure, and taken back at the step after its repair (its word clears). A joint declared
  // by the residual test alone stays declared (cut_power: its actuator is off, nothing shows a repair).
  bool status_words = false;
  // A hypothesis is declared when its log-likelihood ratio against "no (further) fault", a CUSUM statistic
  // g_j (sim/diagnosis.h, docs/model.md eq. D5), has stayed at or above `threshold` for `dwell` seconds.
  // Set on healthy runs of the paper's cases, Case 3's friction mismatch included (docs/reproduction/
  // diagnosis.md): 0 false alarms with a margin.
  double threshold = 150.;  // [nats]
  // The locked hypotheses' threshold and dwell: a healthy joint that Case 3's Coulomb friction holds still
  // against a commanded torque for ~0.4 s is, to the data, a lock (locked statistics up to 228 nats on
  // healthy 100-s runs), but a short one: over 20 healthy 100-s runs of Case 3 (both references and
  // plants, seeds 1-5) no locked statistic stayed over 150 nats for more than 0.23 s, while a jam's keeps
  // growing. With the matched model no healthy statistic exceeds 13.
  double locked_threshold = 150.;  // [nats]
  double locked_dwell = 0.4;       // [s]
  double dwell = 0.1;              // [s]
  // The innovations' scale is learnt as an exponentially weighted mean of NIS/m over this time: under a model
  // mismatch (Case 3) the healthy innovations are larger than S says, and each LLR increment is divided by
  // κ = max(1, mean NIS/m) (eq. D4).
  double nis_window = 2.;  // [s]
  // After a declaration the nominal filter switches model with the error the undetected fault left in it,
  // and its innovations stay far from white until it has converged again (~0.3 s after a free joint in
  // Case 2: whitened innovation norms of 50-190 against ~3.5): every statistic is held at 0 for this long,
  // so that the transient is not read as a second fault (docs/model.md, after eq. D10).
  double settle = 0.5;  // [s]
};

}  // namespace snakesim

#pragma once
// Fault detection and isolation from what the robot has (issue 23; docs/model.md "Diagnosis", eqs. D1-D7):
// the measured q, the commanded τ and the EKF that runs on the nominal model (every joint powered, unless
// declared otherwise). A bank of hypothesis filters linearised about that EKF, with a CUSUM of their
// log-likelihood ratios (Willsky & Jones' GLR with a known fault signature; Basseville & Nikiforov ch. 2).
//
// Hypothesis j: joint j has been free since some onset k₀ (τ_j ≡ 0 in the plant while the model applies the
// commanded τ_j). The plant then receives the input τ − τ_j e_j, so the true state's error against the
// filter's model, e = η − η̂, gains the known input Γ_j each period (D1), and the hypothesis filter's mean
// differs from the nominal one by δ_j, which follows the nominal filter's error dynamics (D2, D3):
//   Γ_j = −τ_j [½ h² M_j; h M_j],   M_j = column j of M = H(q̂)⁻¹E  (the input's effect over one period h)
//   (D1) δ⁻ = F δ + Γ_j,   F = I + h A                  (the filter's transition, sim/ekf.h) (D2) μ = C δ⁻
//   (the innovation's signature),   δ⁺ = δ⁻ − K μ,   K = Mᵀ L⁻¹ (ekf_core.h's factors)           (D3)
// so that under hypothesis j the innovation is ν ~ N(μ, S) and under "no fault" ν ~ N(0, S). The log-
// likelihood ratio of one step is, with whitened vectors z = L⁻¹ ν, w = L⁻¹ μ (S = L Lᵀ),
//   ℓ = (μᵀ S⁻¹ ν − ½ μᵀ S⁻¹ μ) / κ = (wᵀ z − ½ wᵀ w) / κ,   κ = max(1, EWMA of νᵀS⁻¹ν / m)              (D4)
// (κ: the innovations' measured scale, > 1 under a model mismatch such as Case 3's friction). The onset is
// unknown; the CUSUM keeps the most likely one:
//   g_j ← max(0, g_j + ℓ_j),   and δ_j ← 0 whenever g_j = 0 (the most likely onset is now) (D5)
// E[ℓ] = −½ wᵀw/κ < 0 with no fault and +½ wᵀw/κ > 0 under it, so g_j drifts to 0 when healthy and grows
// linearly after a fault, at a rate set by how much torque joint j was commanded.
// Isolation: once some g_j has stayed ≥ h (DiagnosisOptions::threshold) for `dwell` seconds, the joint with
// the largest g_j is declared free; the nominal filter takes that hypothesis' mean and every statistic
// restarts (the nominal model now has τ_j = 0):
//   η̂ ← η̂ + δ_j,   g_i ← 0, δ_i ← 0 for every i                                                       (D7)
// Hypothesis "joint j locked" (D8-D10): the plant holds φ̇_j = 0 (a jam) while the model applies the
// commanded τ_j, so the plant receives τ + λ e_j with the lock's reaction λ, unknown but fixed by the
// constraint. Its filter is the nominal one with the input that keeps its rate at 0: with r⁻ the nominal
// prior rate of joint j (r⁻ = η̂⁺_{φ̇_j} − (K ν)_{φ̇_j}, the correction undone) and M_jj = (H⁻¹E)_{φ_j, j} > 0,
//   u_j = −(r⁻ + (F δ)_{φ̇_j}) / (h M_jj),   Γ = u_j [½ h² M_j; h M_j]   (D8: the hypothesis' prior rate = 0)
// then D2-D5 as for a free joint. At the onset u_j is the impulse that stops the joint, afterwards the torque
// that holds it: the signature is a joint whose measured angle stops following the model while its torque
// is commanded. A joint moving at the gait's rates contradicts it within a few periods (ℓ < 0, g = 0).
// Isolation and classification together: the largest g over every joint's free and locked hypotheses.
// Posterior probabilities (the Diagnosis panel's bars, the trace's p_* columns) with the prior e^{−h} per
// hypothesis, so that a hypothesis reads ½ at the threshold:
//   p_j = e^{g_j − h} / (1 + Σ_i e^{g_i − h}),   p_healthy = 1 / (1 + Σ_i e^{g_i − h}) (D6)
// Cost per step: one transition product and two triangular solves per hypothesis, O(n · N m) in all (N = 2n +
// 4, m ≤ n + 2): a few µs at n = 10 beside the EKF's update.
//
// Equivalence with a bank of filters (MMAE): a filter run on hypothesis j with the nominal gain has the
// innovation ν − μ_j, and N(ν − μ; 0, S) / N(ν; 0, S) = exp(μᵀS⁻¹ν − ½ μᵀS⁻¹μ): D4 is the ratio of the two
// filters' likelihoods, to first order in the fault's effect, at the cost of propagating δ_j only.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/diagnosis_options.h"
#include "sim/failures.h"
#include "sim/joint_mask.h"

namespace snakesim {

class SnakeEkf;

// diagnosis_state (the trace's column): nothing suspected; a statistic over its threshold (dwelling); at
// least one fault declared (the others still monitored).
enum class DiagnosisState { kNominal = 0, kSuspect = 1, kDeclared = 2 };

// The hypotheses' names, the trace's probability columns: "p_healthy", "p_free_1", ..., "p_free_{n−1}",
// "p_locked_1", ..., "p_locked_{n−1}" (the order of ResidualDetector::probabilities()).
std::vector<std::string> HypothesisColumns(int n);

// What the detector declares at a step: a joint (0-based; −1: nothing) and its mode (free or locked).
struct Declaration {
  int joint = -1;
  FailureMode mode = FailureMode::kFree;
  explicit operator bool() const { return joint >= 0; }
};

class ResidualDetector {
 public:
  ResidualDetector(int n, const DiagnosisOptions& options);
  void reset();
  // After the EKF's update at t: tau the torque commanded over the period that just ended, declared the
  // joints already declared (neither of their hypotheses is tested). Returns the joint and mode to declare
  // now, or joint −1.
  Declaration update(double t, const SnakeEkf& ekf, const Eigen::VectorXd& tau, const JointMask& declared);

  // Hypotheses: index j (0-based joint) "joint j free", index (n − 1) + j "joint j locked".
  int hypotheses() const { return 2 * (n_ - 1); }
  // Hypothesis h's threshold: DiagnosisOptions::threshold (free), locked_threshold (locked).
  double threshold(int h) const { return h >= n_ - 1 ? options_.locked_threshold : options_.threshold; }
  double dwell(int h) const { return h >= n_ - 1 ? options_.locked_dwell : options_.dwell; }
  // p_healthy, then p of each hypothesis (D6; a declared joint's hypotheses read 1 and are left out of the
  // normalisation): HypothesisColumns' order.
  const Eigen::VectorXd& probabilities() const { return p_; }
  const Eigen::VectorXd& statistics() const { return g_; }  // g_h (D5), hypothesis h at index h
  double innovation_scale() const { return kappa_; }        // κ (D4)
  // δ_h after the last update (D3): hypothesis h's filter mean minus the nominal one, to first order.
  const Eigen::VectorXd& signature(int h) const { return delta_[h]; }
  // The declared hypothesis' δ at its declaration (before the statistics restart): the nominal filter takes
  // that hypothesis' mean, η̂ ← η̂ + δ (D7).
  const Eigen::VectorXd& handover() const { return handover_; }
  DiagnosisState state() const { return state_; }

 private:
  void update_probabilities(const JointMask& declared);
  Declaration decide(double t, const JointMask& declared, bool any_declared);
  // One hypothesis' step (D1-D5, D8 for a lock): its log-likelihood ratio ℓ, δ_h updated.
  double step_hypothesis(int h, const SnakeEkf& ekf, const Eigen::VectorXd& tau);

  int n_;
  DiagnosisOptions options_;
  Eigen::VectorXd g_;                   // CUSUM statistics (D5)
  Eigen::VectorXd lock_angle_;          // φ*_j of each locked hypothesis: the estimate at its onset (D9)
  std::vector<Eigen::VectorXd> delta_;  // δ_j (D2, D3)
  std::vector<double> above_since_;     // when g_j reached the threshold (−1: below)
  std::vector<bool> locked_declared_;   // per joint: declared locked by this detector (else free)
  Eigen::VectorXd p_;
  double kappa_ = 1., nis_mean_ = 1.;
  double t_prev_ = 0.;
  double settle_until_ = -1.;  // the statistics are held at 0 before this time (DiagnosisOptions::settle)
  bool have_time_ = false;
  DiagnosisState state_ = DiagnosisState::kNominal;
  // Storage, sized by the first update.
  Eigen::VectorXd z_, kz_, mu_, w_, dm_, handover_;
};

}  // namespace snakesim

#include "batch/reproduce_notes.h"

#include <map>

namespace snakesim {

std::string GeneralNotes() {
  return "What the paper does not give, and what is chosen here (docs/model.md, each scenario's "
         "description): "
         "the initial joint angles (the serpenoid shape, eq. 14 integrated at t = 0; see Initial shape), the "
         "link inertia (a rod's J = 2.2 × 10⁻⁴ kg m²; see the J = 0.22 section), the plant and control step "
         "of "
         "Section V (1 ms), the regularisation of the Coulomb sign (tanh(v / 5 mm/s)) and, for Section VI, "
         "the "
         "centre-of-mass offset (0.02 m). The paper's numbers are one run each with unknown noise samples; "
         "the "
         "Seed spread section shows how much one run's maxima move with the noise.\n";
}

std::string CaseNote(const std::string& name) {
  static const std::map<std::string, std::string> notes = {
      {"case1_right_turn",
       "Case 1 is the closest match: compare the measured / paper ratios with the Seed spread section, whose "
       "range of maxima is of the same size as the differences."},
      {"case1_sine", "As close to the paper as the right turn (measured / paper ratios above)."},
      {"case1_right_turn_truth",
       "The true state instead of the EKF, no noise: within a few percent of the EKF run, as the paper's "
       "observation that the EKF costs little tracking."},
      {"case1_sine_truth", "The true state instead of the EKF, no noise."},
      {"case2_right_turn",
       "With joint 5 free a run depends strongly on small differences: the noise-free `_truth` variant and "
       "this EKF run differ by far more than Case 1's seed spread, and the initial shape moves the maxima by "
       "a "
       "factor of two or more (Initial shape section)."},
      {"case2_right_turn_truth", "See case2_right_turn: with a free joint one run's maxima are fragile."},
      {"case2_sine",
       "The maxima are well above the paper's on every seed tried (Seed spread section), so this is not the "
       "noise, while mean e_θ is close to the paper's. The straight initial shape comes closest to the paper "
       "here (Initial shape section); the default stays the serpenoid shape for every case because it is "
       "closer "
       "for the other cases (docs/model.md). Not explained further."},
      {"case2_sine_truth", "See case2_sine."},
      {"case3_right_turn",
       "Model mismatch: the plant runs on Table II, the controller and the EKF on Table I. The EKF's "
       "velocity process noise is raised for the mismatch (sim/ekf.h); the paper's filter settings are not "
       "given, nor how it treated the Coulomb sign (here tanh(v / 5 mm/s))."},
      {"case3_sine",
       "Below the paper's figures, which are its largest of all cases (max e_x 1.04 m). The same unknowns as "
       "case3_right_turn apply."},
      {"case1_initial_error_right_turn",
       "The head starts 0.72 m off the reference in y, so max e_y is the initial offset and matches by "
       "construction; what the case shows is how fast the error closes (x_h, y_h panels)."},
      {"case1_initial_error_sine", "As case1_initial_error_right_turn: max e_y is the initial offset."},
      {"section6_physics_engine",
       "The paper prints no numbers for Section VI, only Figs. 13-14 and that the control works reasonably "
       "well despite a large modelling error; here the head follows eq. 21 (mean position error in the "
       "table). "
       "The modelling error is smaller than the paper's: the Box2D links are the controller's bodies with "
       "the "
       "centre of mass moved 2 cm and servo motors, while the paper's Vortex robot rolls on passive wheels. "
       "Accordingly the commanded and applied torques of Fig. 14 stay close (Section VI below), where the "
       "paper saw a large difference at joint 4."},
  };
  const auto it = notes.find(name);
  return it == notes.end() ? "" : it->second;
}

std::string SweepNote() {
  return "The paper's Fig. 11 values are not in its text; it says that performance tends to become worse as "
         "v_x increases and drops v_x = 0.145 as an outlier. Both e_p and e_o divide by L = |x_h(t_f)|, "
         "which grows like v_x t_f, so a tracking error that does not grow with v_x makes e_p and e_o fall "
         "like 1 / v_x at small v_x: compare the max e_x, max e_y columns, which are not normalised. The "
         "paper's outlier, e_o = 7.03 × 10³, needs either a tiny L (with a wrapped heading error, |e_θ| ≤ π, "
         "that head ended within about 7 cm of its starting x) or an unwrapped, spinning heading error; the "
         "table's outlier count says whether any run here did either.";
}

std::string InertiaNote() {
  return "With J = 0.22 kg m² every link's rotation is about a thousand times harder to change, and eq. 7 "
         "asks for torques of hundreds of N m (max ‖τ‖ column) to keep the head on the reference, where the "
         "paper's torques are a few N m; this is why the rod value is the default (docs/model.md).";
}

std::string ShapeNote() {
  return "With a free joint the start changes one run's maxima by up to a factor of three. For the right "
         "turn the paper's figures lie within the range of these starts; for the sine the straight start "
         "comes "
         "closest.";
}

}  // namespace snakesim

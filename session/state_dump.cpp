#include "session/state_dump.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "session/commands.h"

namespace snakesim {

std::string StateJson(const FrontEnd& ui, const Session& s) {
  nlohmann::ordered_json j;
  const Simulation& sim = s.sim();
  j["scenario"] = s.scenario().name;
  j["t"] = sim.time();
  j["steps"] = sim.steps();
  j["playing"] = ui.run.playing;
  j["speed"] = ui.run.speed;
  j["diverged"] = sim.diverged();
  j["divergence"] = sim.divergence_message();
  const Eigen::Vector3d w = s.head_pose();
  j["head"] = {w(0), w(1), w(2)};
  const RefSample& r = sim.last_row().ref;
  j["reference"] = {r.w(0), r.w(1), r.w(2)};
  j["reference_mode"] = s.reference_mode() == ReferenceMode::kOperator ? "operator" : "scripted";
  j["reference_name"] =
      s.reference_mode() == ReferenceMode::kOperator ? "operator" : s.sources()[s.scripted_source()].label;
  const OperatorCommand& c = s.operator_command();
  j["operator"] = {{"speed", c.speed},
                   {"turn_rate", c.turn_rate},
                   {"target_mode", s.operator_reference() && s.operator_reference()->target_mode()}};
  const ControllerGains g = s.gains();
  j["gains"] = {{"K_w1", {g.K_w1(0), g.K_w1(1), g.K_w1(2)}}, {"K_w2", {g.K_w2(0), g.K_w2(1), g.K_w2(2)}}};
  nlohmann::json failed = nlohmann::json::array(), screen = nlohmann::json::array();
  for (int k = 0; k < s.scenario().robot.n - 1; ++k) failed.push_back(s.joint_failed(k));
  for (const Eigen::Vector2d& p : JointScreenPositions(ui.view, s)) screen.push_back({p.x(), p.y()});
  j["failed"] = failed;
  nlohmann::json fault = nlohmann::json::array();  // each joint's failure mode (sim/failures.h), or null
  for (int k = 0; k < s.scenario().robot.n - 1; ++k) {
    const std::optional<FailureMode> m = s.joint_fault(k);
    fault.push_back(m ? nlohmann::json(ToString(*m)) : nlohmann::json());
  }
  j["fault"] = fault;
  j["joints_screen"] = screen;
  j["hovered_joint"] = ui.hovered_joint;
  j["rows"] = s.rows();
  // The record, the keyframes and the last resume (docs/live_sessions.md).
  j["record_first_row"] = s.first_row();
  j["record_mb"] = s.record() ? 1e-6 * s.record()->bytes() : 0.;
  j["record_dir"] = s.record() ? s.record()->dir() : std::string();
  j["keyframes"] = s.keyframe_count();
  j["resuming"] = s.resuming();
  j["resume_frame_ms_max"] = ui.run.resume_frame_ms_max;
  j["resume_block_ms_max"] = ui.run.resume_block_ms_max;
  j["resume_frames"] = ui.run.resume_frames;
  j["unsaved_s"] = s.unsaved_seconds();
  j["fps"] = ui.run.fps;
  j["frame_ms"] = ui.run.frame_ms;
  j["sim_ms"] = ui.run.sim_ms;
  j["ui_ms"] = ui.run.ui_ms;
  j["present_ms"] = ui.run.present_ms;
  j["cpu_ms"] = ui.run.cpu_ms;
  j["rtf"] = ui.run.rtf;
  j["content_scale"] = ui.content_scale;
  j["display"] = {ui.view.size.x(), ui.view.size.y()};
  const ScreenRect& cr = ui.controls_rect;
  j["controls_rect"] = {cr.x, cr.y, cr.w, cr.h};
  j["plots_rect"] = {ui.plots_rect.x, ui.plots_rect.y, ui.plots_rect.w, ui.plots_rect.h};
  j["toolbar_rect"] = {ui.toolbar_rect.x, ui.toolbar_rect.y, ui.toolbar_rect.w, ui.toolbar_rect.h};
  j["control_period"] = s.control_dt();
  j["timeline_row"] = ui.timeline.live() ? -1 : ui.timeline.row;  // −1: live
  j["shown_t"] = ShownTime(ui.timeline, s);
  const State& shown = ShownState(ui.timeline, s);
  j["shown_head"] = {shown.q(0), shown.q(1), shown.q(2)};
  j["timeline_replay"] = ui.timeline.replay;
  nlohmann::json msgs = nlohmann::json::array();
  for (const auto& m : ui.messages) msgs.push_back(m.text);  // errors are also in "errors"
  nlohmann::json errors = nlohmann::json::array();
  for (const auto& m : ui.messages)
    if (m.error) errors.push_back(m.text);
  j["errors"] = errors;
  j["messages"] = msgs;
  return j.dump(1) + "\n";
}

std::string StateText(const FrontEnd& ui, const Session& s) {
  const Simulation& sim = s.sim();
  const Eigen::Vector3d w = s.head_pose();
  const Eigen::Vector3d& r = sim.last_row().ref.w;
  const OperatorCommand& c = s.operator_command();
  std::string out = fmt::format("t {:.6f}\nsteps {}\nplaying {}\nspeed {:g}\ndiverged {}\n", sim.time(),
                                sim.steps(), ui.run.playing ? 1 : 0, ui.run.speed, sim.diverged() ? 1 : 0);
  out += fmt::format("head {:.6f} {:.6f} {:.6f}\nreference {:.6f} {:.6f} {:.6f}\n", w(0), w(1), w(2), r(0),
                     r(1), r(2));
  out += fmt::format("reference_mode {}\noperator_speed {:.6f}\noperator_turn_rate {:.6f}\n",
                     s.reference_mode() == ReferenceMode::kOperator ? "operator" : "scripted", c.speed,
                     c.turn_rate);
  out += "failed";
  for (int k = 0; k < s.scenario().robot.n - 1; ++k) out += s.joint_failed(k) ? " 1" : " 0";
  out += "\nfault";  // each joint's failure mode, - when healthy
  for (int k = 0; k < s.scenario().robot.n - 1; ++k) {
    const std::optional<FailureMode> m = s.joint_fault(k);
    out += std::string(" ") + (m ? ToString(*m) : "-");
  }
  out += fmt::format("\nhovered_joint {}\n", ui.hovered_joint + 1);
  const std::vector<Eigen::Vector2d> joints = JointScreenPositions(ui.view, s);
  for (std::size_t k = 0; k < joints.size(); ++k)
    out += fmt::format("joint {} {:.1f} {:.1f}\n", k + 1, joints[k].x(), joints[k].y());
  const RunState& rs = ui.run;
  out += fmt::format(
      "rows {}\nfps {:.2f}\nframe_ms {:.3f}\nui_ms {:.3f}\npresent_ms {:.3f}\nsim_ms {:.3f}\ncpu_ms "
      "{:.3f}\nrtf "
      "{:.4f}\n",
      s.rows(), rs.fps, rs.frame_ms, rs.ui_ms, rs.present_ms, rs.sim_ms, rs.cpu_ms, rs.rtf);
  // The record, the keyframes and the last resume (docs/live_sessions.md), as in StateJson.
  out += fmt::format(
      "record_first_row {}\nrecord_mb {:.6f}\nrecord_dir {}\nkeyframes {}\nresuming {}\nresume_frame_ms_max "
      "{:.3f}\nresume_block_ms_max {:.3f}\nresume_frames {}\nunsaved_s {:.3f}\n",
      s.first_row(), s.record() ? 1e-6 * static_cast<double>(s.record()->bytes()) : 0.,
      s.record() ? s.record()->dir() : std::string(), s.keyframe_count(), s.resuming() ? 1 : 0,
      rs.resume_frame_ms_max, rs.resume_block_ms_max, rs.resume_frames, s.unsaved_seconds());
  const ScreenRect& cr = ui.controls_rect;
  out +=
      fmt::format("content_scale {:.3f}\ndisplay {:.0f} {:.0f}\ncontrols_rect {:.0f} {:.0f} {:.0f} {:.0f}\n",
                  ui.content_scale, ui.view.size.x(), ui.view.size.y(), cr.x, cr.y, cr.w, cr.h);
  out += fmt::format("control_period {:.6f}\n", s.control_dt());
  const State& shown = ShownState(ui.timeline, s);
  out += fmt::format(
      "timeline_row {}\nshown_t {:.6f}\nshown_head {:.9f} {:.9f} {:.9f}\nhead_exact {:.9f} {:.9f} {:.9f}\n",
      ui.timeline.live() ? -1 : ui.timeline.row, ShownTime(ui.timeline, s), shown.q(0), shown.q(1),
      shown.q(2), w(0), w(1), w(2));
  for (const ScreenRect* r : {&ui.plots_rect, &ui.toolbar_rect}) {
    out += r == &ui.plots_rect ? "plots_rect" : "toolbar_rect";
    out += fmt::format(" {:.0f} {:.0f} {:.0f} {:.0f}\n", r->x, r->y, r->w, r->h);
  }
  // The log, oldest first, one line each ("error" lines are shown red).
  for (const auto& m : ui.messages) out += fmt::format("{} {}\n", m.error ? "error" : "message", m.text);
  return out;
}

}  // namespace snakesim

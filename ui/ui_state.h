#pragma once
// Everything the UI remembers between frames, in one struct the app owns (no function-local statics).
// Plain data: the loop (ui/loop.h) and the tests use it without ImGui.
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "sim/scenario.h"
#include "ui/steering.h"
#include "ui/view_transform.h"

namespace snakesim::ui {

struct RunState {
  bool playing = true;
  double speed = 1.;       // requested sim seconds per wall second (0.05 … 20)
  double fps = 0.;         // frames per second (smoothed)
  double frame_ms = 0.;    // wall time per frame (smoothed)
  double rtf = 0.;         // achieved real-time factor (smoothed)
  double lagging = 0.;     // smoothed fraction of frames whose step budget ran out
  double sim_ms = 0.;      // wall time spent stepping per frame (smoothed)
  double ui_ms = 0.;       // wall time building and submitting the UI per frame (smoothed; set by the app)
  double present_ms = 0.;  // wall time in the buffer swap (llvmpipe rasterises there; set by the app)
  double cpu_ms = 0.;      // process CPU time per frame, all threads (llvmpipe's too; set by the app)
  bool diverged_noted = false;
};

struct ViewOptions {
  bool follow_head = true;
  bool show_grid = true;
  bool show_trail = true;
  bool show_reference = true;
  bool show_ghost = true;      // the estimate, when the estimator is not the truth
  bool show_friction = false;  // per-link ground friction forces
  double trail_seconds = 30.;
  double ahead_seconds = 10.;
  double friction_scale = 0.2;  // arrow length per newton [m/N]: 0.25 N (a link at 0.2 m/s) ≈ 5 cm
};

enum class DragKind { kNone, kPan, kJoint, kTarget };

struct ScreenRect {
  float x = 0, y = 0, w = 0, h = 0;
};

struct UiState {
  ViewTransform view;
  ViewOptions view_options;
  RunState run;
  SteeringLimits steering;
  SteeringState steering_state;
  double content_scale = 1.;

  // Viewport interaction
  int hovered_joint = -1;
  DragKind drag = DragKind::kNone;
  int drag_joint = -1;
  double drag_distance = 0.;  // pixels moved since the press
  bool fit_requested = true;  // fit the robot on the first frame

  // Panels
  bool show_toolbar = true;
  bool show_help = false;
  std::vector<std::string> open_sections;  // if set: open exactly these control sections next frame
  std::string select_plot_tab;             // if set: select this plots tab next frame
  bool show_controls = true;
  bool show_plots = true;
  ScreenRect controls_rect, plots_rect, toolbar_rect;  // last frame's, to keep the view clear of panels
  std::map<std::string, ScreenRect> widgets;           // last frame's named buttons (scripts click them)
  double plot_window = 30.;                            // [s] of the scrolling plots
  int plot_joint = -1;                                 // per-joint torque plot: −1 all joints

  // Edits in progress (applied by the panels' buttons through requests)
  std::vector<std::string> scenario_names;  // the registry, for the scenario picker
  Scenario scenario_edit;
  bool scenario_edit_valid = false;  // false: reload the edit from the session's scenario
  bool scenario_dirty = false;
  bool same_controller_friction = true;
  int schedule_joint = 0;
  double schedule_at = 5.;
  bool schedule_fail = true;

  // Output
  std::string config_dir;  // where the window size and panel layout persist ("": nowhere; set by the app)
  std::string export_dir = "snakesim-session";
  std::string screenshot_dir = ".";
  bool screenshot_requested = false;
  bool quit_requested = false;

  // Messages shown in the status line and the log
  struct Message {
    std::string text;
    double wall_time;
  };
  std::deque<Message> messages;
  double wall_time = 0.;  // seconds since start
  void log(const std::string& text);
};

}  // namespace snakesim::ui

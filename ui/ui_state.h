#pragma once
// Everything the UI remembers between frames, in one struct the app owns (no function-local statics):
// the front end's state that the engine reads (session/front_end.h), and what only the panels need.
// Plain data: tests use it without ImGui.
#include <Eigen/Core>
#include <deque>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "io/trace_writer.h"
#include "session/front_end.h"
#include "session/history_path.h"
#include "session/panel_layout.h"
#include "session/record_history.h"
#include "session/steering.h"
#include "session/view_transform.h"
#include "sim/scenario.h"

namespace snakesim::ui {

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

// kLink: Ctrl + drag pulls a link; kNewObstacle / kMoveObstacle: the obstacle tool (ui/panels_world.cpp).
enum class DragKind { kNone, kPan, kJoint, kTarget, kLink, kNewObstacle, kMoveObstacle };
enum class ObstacleTool { kNone, kCircle, kBox };

struct UiState : FrontEnd {
  ViewOptions view_options;
  SteeringLimits steering;
  SteeringState steering_state;

  // Viewport interaction
  DragKind drag = DragKind::kNone;
  int drag_joint = -1;
  double drag_distance = 0.;  // pixels moved since the press
  bool fit_requested = true;  // fit the robot on the first frame
  // The obstacle tool (the world tools, ui/panels_world.cpp): the shape a left-drag on empty ground makes,
  // the obstacle selected (Del deletes it; −1 none), and the drag in progress (start point, or the grab's
  // offset from the centre).
  ObstacleTool obstacle_tool = ObstacleTool::kNone;
  int selected_obstacle = -1;
  Eigen::Vector2d obstacle_anchor = Eigen::Vector2d::Zero();  // [m]
  Eigen::Vector2d obstacle_cursor = Eigen::Vector2d::Zero();  // [m], the cursor during kNewObstacle

  // Panels
  bool show_toolbar = true;
  bool show_help = false;
  std::vector<std::string> open_sections;  // if set: open exactly these control sections next frame
  std::string select_plot_tab;             // if set: select this plots tab next frame
  bool show_controls = true;
  bool show_plots = true;
  PanelLayout layout;  // where the control panel and the plots are, kept inside the window
  std::map<std::string, ScreenRect> widgets;  // last frame's named buttons (scripts click them)
  std::set<std::string> disabled_widgets;     // those of them drawn disabled
  bool plot_theta_unwrapped = false;          // θ_h plotted as it winds (default: wrapped to (−π, π])
  double plot_window = 30.;                   // [s] of the scrolling plots
  int plot_joint = -1;                        // per-joint torque plot: −1 all joints
  double step_seconds = 0.01;  // [s] N and the Step button step this much (whole control steps)
  // The head-path plot's polylines, decimated to its pixels and kept between frames (history_path.h).
  DecimatedPath head_path, reference_path;
  // What the plots and the trail draw: the live history, or the scrubbed instant's window read back from
  // the record when it is older than the history keeps (session/record_history.h; DrawFrame updates it).
  ShownHistory shown_history;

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
  // The output folder of Ctrl+E, F12 and the kept sessions (session/output_dir.h; the app sets it, the Export
  // panel edits it); each export or screenshot gets a new timestamped name in it.
  std::string export_dir;
  TraceExportOptions export_trace;  // the Export panel's trace format and every-k (Ctrl+E and its button)
  bool screenshot_requested = false;
  bool record_toggle_requested = false;  // V or the toolbar's Rec: start / stop a video (the window does it)
  bool recording = false;                // a video is being written (set by the window)
  double video_speed = 1.;  // playback speed of the window's video: simulated s per video s (Export panel)
  double video_fps = 30.;   // its frame rate
  // Ctrl+Q or closing the window with a session not exported for over a minute asks first
  // (ui/panels_misc.cpp DrawQuitDialog); the window acts on the answer.
  enum class QuitChoice { kNone, kExportAndQuit, kQuit, kCancel };
  bool quit_requested = false;
  bool quit_dialog = false;
  QuitChoice quit_choice = QuitChoice::kNone;
  bool rendered = false;  // a picture drawn by `snakesim render`: no frame rate to show
};

}  // namespace snakesim::ui

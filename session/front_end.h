#pragma once
// What every front end of a Session (the window, the headless renderer, scripted sessions) keeps between
// frames and the engine's parts read: whether the run plays and how fast, the frame statistics, the view
// (world ↔ screen), the joint under the cursor, where the panels are on screen, and the message log.
// Plain data: the loop (session/loop.h), the status banners, the state dump and the script player use it;
// ui::UiState extends it with what only the ImGui panels need.
#include <deque>
#include <string>

#include "session/timeline.h"
#include "session/view_transform.h"
#include "sim/failures.h"

namespace snakesim {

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
  double resume_frame_ms_max = 0.;  // the longest frame while the last resume ran (session/resume.h)
  // The longest time a frame spent on the resume itself (starting it, polling it, taking its result): what
  // the resume blocks of a frame; the rest of a frame is drawing, which competes for the cores with the
  // resume's thread (llvmpipe rasterises on the CPU).
  double resume_block_ms_max = 0.;
  long resume_frames = 0;  // frames drawn while it ran
  bool diverged_noted = false;
};

struct ScreenRect {
  float x = 0, y = 0, w = 0, h = 0;
};

struct FrontEnd {
  RunState run;
  ViewTransform view;
  double content_scale = 1.;
  int hovered_joint = -1;  // 0-based, −1 none
  FailureSpec
      fail_as;  // what a click on a joint, a number key or the joints table fails it as (sim/failures.h)
  ScreenRect controls_rect, plots_rect, toolbar_rect;  // last frame's, to keep the view clear of panels
  TimelineCursor timeline;  // the instant shown: live, or a row of the record (session/timeline.h)

  // Messages shown in the status line and the log
  struct Message {
    std::string text;
    double wall_time;      // seconds since start
    double sim_time = 0.;  // the run's t when it was logged [s]
    std::string clock;     // local wall-clock time, 21:40:12
    bool error = false;    // shown red
  };
  std::deque<Message> messages;
  double wall_time = 0.;  // seconds since start
  double sim_time = 0.;   // the run's t, as of the last AdvanceFrame
  void log(const std::string& text, bool error = false);
  // "[21:40:12  t = 12.345 s] text": a log line with its timestamps.
  static std::string Stamped(const Message& m);

  // Nothing lost by a click: a reset or another scenario after this much sim time first exports the old
  // session into keep_dir (timestamped, session/output_dir.h). "" (scripts, tests): no export.
  std::string keep_dir;
  double keep_after_s = 60.;
  std::size_t diagnosis_logged = 0;  // the session's diagnosis events already in the log
  bool duration_noted = false;       // the one-time notice that the run went past the scenario's duration
  // > 0: each playing frame advances the run by exactly this much simulated time [s], however long the
  // frame took (a video being recorded: app/window_video.h); 0: wall time × speed within a budget.
  double fixed_sim_step = 0.;
};

}  // namespace snakesim

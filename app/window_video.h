#pragma once
// The window's video (V, the toolbar's rec): frames at the video's own rate from the simulation's time, not
// from the window's frame rate. While recording, every playing frame of the window advances the run by
// exactly speed / fps of simulated time (FrontEnd::fixed_sim_step) and becomes one video frame, so
//   duration of the MP4 = recorded simulated span / speed   (speed: the Export panel's playback speed, 1×)
// whatever the window's frame rate; paused frames (and frames of the timeline scrubbed back) add nothing.
// ffmpeg finishes on a thread of its own when recording stops (the window keeps drawing); the message then
// gives the file's path, size, length and the span it shows.
#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "app/video.h"
#include "ui/ui_state.h"

namespace snakesim::app {

class WindowVideo {
 public:
  ~WindowVideo();
  bool recording() const { return writer_ != nullptr; }
  // Starts a video of the framebuffer (w × h) in dir at ui.video_fps, played back at ui.video_speed.
  void start(ui::UiState& ui, int w, int h, double sim_t);
  // After the frame at sim time t was drawn: one video frame if the run moved on by a frame since the last.
  void frame(ui::UiState& ui, int w, int h, double sim_t, bool live);
  void stop(ui::UiState& ui, const std::string& why);
  // Messages of a finished encode; true once nothing is left to finish.
  bool poll(ui::UiState& ui);
  // Simulated time per window frame while recording (0 when not).
  double sim_step() const { return writer_ ? speed_ / fps_ : 0.; }

 private:
  std::unique_ptr<VideoWriter> writer_;
  std::string path_;
  int w_ = 0, h_ = 0;
  double fps_ = 30., speed_ = 1., t_first_ = 0., t_last_ = -1e300;
  // The encode finishing in the background: its result message.
  std::thread closer_;
  std::atomic<bool> closed_{false};
  std::string close_message_;
  bool close_error_ = false;
};

}  // namespace snakesim::app

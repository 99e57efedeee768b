#include "app/window_video.h"

#include <fmt/format.h>

#include <cmath>
#include <ctime>
#include <filesystem>

#include "session/output_dir.h"
#include "ui/screenshot.h"

namespace snakesim::app {

WindowVideo::~WindowVideo() {
  if (closer_.joinable()) closer_.join();
}

void WindowVideo::start(ui::UiState& ui, int w, int h, double sim_t) {
  if (writer_ || closer_.joinable()) {
    if (closer_.joinable()) ui.log("video: the last one is still being finished; try again in a moment");
    return;
  }
  try {
    path_ = UniqueOutputPath(ui.export_dir, "snakesim", ".mp4", std::time(nullptr));
    std::filesystem::create_directories(ui.export_dir);
    fps_ = ui.video_fps > 0. ? ui.video_fps : 30.;
    speed_ = ui.video_speed > 0. ? ui.video_speed : 1.;
    writer_ = std::make_unique<VideoWriter>(VideoOptions{path_, w, h, fps_});
    w_ = w, h_ = h;
    t_first_ = sim_t;
    t_last_ = -1e300;
    ui.log(fmt::format("recording {} ({:g} fps, {:g}x: each frame {:.1f} ms of simulated time; V stops)", path_,
                       fps_, speed_, 1e3 * speed_ / fps_));
  } catch (const std::exception& e) {
    writer_.reset();
    ui.log(std::string("video failed: ") + e.what(), true);
  }
}

void WindowVideo::frame(ui::UiState& ui, int w, int h, double sim_t, bool live) {
  if (!writer_) return;
  if (w != w_ || h != h_) {
    stop(ui, " (the window was resized)");
    return;
  }
  // One frame per step of the run (the first at once); a paused or scrubbed frame is not one.
  if (!live || sim_t < t_last_ + 0.5 * speed_ / fps_) return;
  try {
    writer_->frame(ui::ReadFramebuffer(w, h));
    if (t_last_ < -1e299) t_first_ = sim_t;
    t_last_ = sim_t;
  } catch (const std::exception& e) {
    ui.log(std::string("video failed: ") + e.what(), true);
    writer_.reset();
  }
}

void WindowVideo::stop(ui::UiState& ui, const std::string& why) {
  if (!writer_) return;
  const long frames = writer_->frames();
  const double span = t_last_ > -1e299 ? t_last_ - t_first_ + speed_ / fps_ : 0.;
  ui.log(fmt::format("video: finishing {} ({} frames){}", path_, frames, why));
  closed_ = false;
  closer_ = std::thread([this, w = std::move(writer_), frames, span]() mutable {
    try {
      w->close();
      std::error_code ec;
      const double mb = 1e-6 * static_cast<double>(std::filesystem::file_size(path_, ec));
      close_message_ = fmt::format(
          "video: {} ({:.1f} MB, {} frames = {:.2f} s at {:g} fps: {:.2f} s of simulated time at {:g}x)", path_,
          mb, frames, frames / fps_, fps_, span, speed_);
      close_error_ = false;
    } catch (const std::exception& e) {
      close_message_ = std::string("video failed: ") + e.what();
      close_error_ = true;
    }
    closed_ = true;
  });
}

bool WindowVideo::poll(ui::UiState& ui) {
  if (closer_.joinable() && closed_) {
    closer_.join();
    ui.log(close_message_, close_error_);
  }
  return !closer_.joinable();
}

}  // namespace snakesim::app

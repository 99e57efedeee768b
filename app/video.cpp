#include "app/video.h"

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/atomic_file.h"
#include "io/json_reader.h"

namespace snakesim::app {

namespace {

// A word for sh -c in single quotes.
std::string VideoShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string FindFfmpeg() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');) {
    const std::string f = (std::filesystem::path(d.empty() ? "." : d) / "ffmpeg").string();
    if (::access(f.c_str(), X_OK) == 0 && std::filesystem::is_regular_file(f)) return f;
  }
  return "";
}

VideoWriter::VideoWriter(const VideoOptions& o) : o_(o) {
  const std::string ffmpeg = FindFfmpeg();
  if (ffmpeg.empty())
    throw InputError(
        fmt::format("--video {}: the ffmpeg program is not on PATH (install the Debian package "
                    "'ffmpeg': apt-get install ffmpeg, or bash scripts/setup.sh)",
                    o.path));
  if (o.width < 2 || o.height < 2 || !(o.fps > 0.))
    throw InputError(
        fmt::format("--video {}: bad size {}x{} or frame rate {}", o.path, o.width, o.height, o.fps));
  const std::filesystem::path target(o.path);
  tmp_ = (target.parent_path() /
          fmt::format("{}.tmp.{}{}", target.stem().string(), ::getpid(), target.extension().string()))
             .string();
  log_ =
      (std::filesystem::temp_directory_path() / fmt::format("snakesim-ffmpeg-{}.log", ::getpid())).string();
  // yuv420p needs even sizes: ffmpeg crops a last odd row or column.
  const std::string cmd = fmt::format(
      "{} -y -loglevel error -f rawvideo -pix_fmt rgba -s {}x{} -r {} -i - -vf "
      "'crop=trunc(iw/2)*2:trunc(ih/2)*2' "
      "-pix_fmt yuv420p {} 2> {}",
      VideoShellQuote(ffmpeg), o.width, o.height, o.fps, VideoShellQuote(tmp_), VideoShellQuote(log_));
  slot_ = RegisterTemporary(tmp_);
  old_sigpipe_ = std::signal(SIGPIPE, SIG_IGN);  // ffmpeg dying must give an error, not kill us
  pipe_ = ::popen(cmd.c_str(), "w");
  if (!pipe_) {
    std::signal(SIGPIPE, old_sigpipe_);
    throw InputError(fmt::format("--video {}: cannot start {}", o.path, ffmpeg));
  }
}

VideoWriter::~VideoWriter() {
  if (pipe_) {
    ::pclose(pipe_);
    std::signal(SIGPIPE, old_sigpipe_);
  }
  if (!log_.empty()) std::remove(log_.c_str());
  if (!tmp_.empty()) std::remove(tmp_.c_str());  // unfinished (close() renamed a finished one)
  if (slot_ >= 0) UnregisterTemporary(slot_);
}

std::string VideoWriter::fail_message(const std::string& what) const {
  std::ifstream in(log_);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string msg = ss.str();
  while (!msg.empty() && (msg.back() == '\n' || msg.back() == '\r')) msg.pop_back();
  return fmt::format("--video {}: ffmpeg {}{}", o_.path, what, msg.empty() ? "" : ": " + msg);
}

void VideoWriter::frame(const std::vector<unsigned char>& rgba) {
  const std::size_t bytes = static_cast<std::size_t>(o_.width) * static_cast<std::size_t>(o_.height) * 4;
  if (!pipe_) throw InputError(fail_message("is not running"));
  if (rgba.size() != bytes)
    throw InputError(
        fmt::format("--video {}: a frame of {} bytes, expected {}", o_.path, rgba.size(), bytes));
  if (std::fwrite(rgba.data(), 1, bytes, pipe_) != bytes) {
    const int rc = ::pclose(pipe_);
    pipe_ = nullptr;
    std::signal(SIGPIPE, old_sigpipe_);
    throw InputError(
        fail_message(fmt::format("stopped (exit status {})", WIFEXITED(rc) ? WEXITSTATUS(rc) : rc)));
  }
  ++frames_;
}

void VideoWriter::close() {
  if (!pipe_) return;
  const int rc = ::pclose(pipe_);
  pipe_ = nullptr;
  std::signal(SIGPIPE, old_sigpipe_);
  if (rc != 0)
    throw InputError(
        fail_message(fmt::format("failed (exit status {})", WIFEXITED(rc) ? WEXITSTATUS(rc) : rc)));
  std::error_code ec;
  std::filesystem::rename(tmp_, o_.path, ec);
  if (ec) throw InputError(fmt::format("--video {}: cannot rename {} ({})", o_.path, tmp_, ec.message()));
  tmp_.clear();
}

}  // namespace snakesim::app

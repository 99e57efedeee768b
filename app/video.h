#pragma once
// Video out (`render --video`, `script --video`): RGBA frames piped to the ffmpeg program, which encodes
// them (H.264 in an MP4 for a .mp4 name, whatever ffmpeg picks from the name otherwise):
//   ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgba -s WxH -r FPS -i - -vf scale=even -pix_fmt yuv420p
//   OUT
// ffmpeg writes OUT.tmp.<pid>.EXT (registered for removal on SIGINT/SIGTERM, io/atomic_file.h), renamed to
// OUT when it has finished well: the video is complete or absent.
// Frames are top row first, as ui::Image and HeadlessRenderer::pixels() give them (no flip needed).
// ffmpeg missing from PATH, or failing (a bad name, a full disk), is an InputError that says so, with
// ffmpeg's own message.
#include <cstdio>
#include <string>
#include <vector>

namespace snakesim::app {

struct VideoOptions {
  std::string path;  // OUT.mp4
  int width = 0, height = 0;
  double fps = 30.;
};

// The ffmpeg executable found on PATH, or "" if there is none.
std::string FindFfmpeg();

class VideoWriter {
 public:
  explicit VideoWriter(const VideoOptions& o);  // throws InputError (no ffmpeg, cannot start it)
  ~VideoWriter();                               // closes the pipe if close() was not called
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void frame(const std::vector<unsigned char>& rgba);  // width × height × 4 bytes; throws if ffmpeg failed
  void close();                                        // waits for ffmpeg; throws InputError if it failed
  long frames() const { return frames_; }

 private:
  std::string fail_message(const std::string& what) const;
  VideoOptions o_;
  std::FILE* pipe_ = nullptr;
  std::string log_;  // ffmpeg's stderr, a temporary file
  std::string tmp_;  // what ffmpeg writes, renamed to o_.path by close()
  int slot_ = -1;
  long frames_ = 0;
  void (*old_sigpipe_)(int) = nullptr;
};

}  // namespace snakesim::app

// Video out (app/video.h): `render --video` writes an MP4 with (T1 − T0) · fps frames as ffprobe counts them,
// `script --video` too; a PATH without ffmpeg, or ffmpeg failing, is a clear error (exit 2), never a crash
// or a silent success.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/cli/cli_runner.h"
#include "tests/missing_package.h"

namespace snakesim {
namespace {

// ffprobe's decoded frame count of the video's first stream, or -1.
long VideoFrameCount(const std::string& path) {
  const std::string cmd =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames -of csv=p=0 '" +
      path + "' 2>/dev/null";
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return -1;
  long n = -1;
  if (std::fscanf(p, "%ld", &n) != 1) n = -1;
  ::pclose(p);
  return n;
}

bool VideoHaveFfmpeg() {
  return std::system("command -v ffmpeg > /dev/null && command -v ffprobe > /dev/null") == 0;
}

TEST(CliVideo, RenderVideoWritesTheExpectedFrameCount) {
  SNAKESIM_REQUIRE_PACKAGE(VideoHaveFfmpeg(), "ffmpeg/ffprobe", "ffmpeg");
  const test::Cli cli = test::MakeCli("cli_video_render");
  const std::string out = cli.dir + "/clip.mp4";
  ASSERT_EQ(cli("render default --video " + out + " --from 1 --to 3 --fps 15 --size 320x200"), 0)
      << cli.log();
  EXPECT_NE(cli.log().find("30 frames"), std::string::npos) << cli.log();
  ASSERT_TRUE(std::filesystem::exists(out));
  const long n = VideoFrameCount(out);
  EXPECT_GE(n, 29) << "(3 - 1) s x 15 fps";
  EXPECT_LE(n, 31);
  // No temporary left beside it.
  for (const auto& e : std::filesystem::directory_iterator(cli.dir))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}

TEST(CliVideo, ScriptVideoHasOneFramePerTwoScriptFrames) {
  SNAKESIM_REQUIRE_PACKAGE(VideoHaveFfmpeg(), "ffmpeg/ffprobe", "ffmpeg");
  const test::Cli cli = test::MakeCli("cli_video_script");
  const std::string script = cli.dir + "/s.txt";
  std::FILE* f = std::fopen(script.c_str(), "w");
  ASSERT_TRUE(f);
  std::fputs("0.5 fail 3\n2 end\n", f);  // 2 s of script time: 120 frames at 60 Hz, 60 at 30 fps
  std::fclose(f);
  const std::string out = cli.dir + "/s.mp4";
  ASSERT_EQ(cli("script " + script + " --size 320x200 --video " + out), 0) << cli.log();
  EXPECT_NE(cli.log().find("wrote " + out), std::string::npos) << cli.log();
  const long n = VideoFrameCount(out);
  EXPECT_GE(n, 59);  // the script's last frame is drawn too: 121 frames, 61 of them
  EXPECT_LE(n, 62);
}

TEST(CliVideo, AMissingOrFailingFfmpegIsAClearError) {
  const test::Cli cli = test::MakeCli("cli_video_errors");
  const std::string out = cli.dir + "/clip.mp4";
  // A PATH without ffmpeg (the executable is given by its full path).
  {
    const std::string cmd = "env PATH=/nonexistent " + cli.exe + " render default --video " + out +
                            " --to 1 --size 160x100 > " + cli.dir + "/log 2>&1";
    const int st = std::system(cmd.c_str());
    EXPECT_EQ(WEXITSTATUS(st), 2);
    const std::string log = cli.log();
    EXPECT_NE(log.find("snakesim: error:"), std::string::npos) << log;
    EXPECT_NE(log.find("ffmpeg program is not on PATH"), std::string::npos) << log;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  {
    const std::string script = cli.dir + "/s.txt";
    std::FILE* f = std::fopen(script.c_str(), "w");
    ASSERT_TRUE(f);
    std::fputs("0.5 fail 3\n1 end\n", f);
    std::fclose(f);
    const std::string cmd = "env PATH=/nonexistent " + cli.exe + " script " + script + " --video " + out +
                            " > " + cli.dir + "/log 2>&1";
    const int st = std::system(cmd.c_str());
    EXPECT_EQ(WEXITSTATUS(st), 2);
    EXPECT_NE(cli.log().find("ffmpeg program is not on PATH"), std::string::npos) << cli.log();
  }
  SNAKESIM_REQUIRE_PACKAGE(VideoHaveFfmpeg(), "ffmpeg/ffprobe", "ffmpeg");
  // ffmpeg fails: a container it does not know.
  EXPECT_EQ(cli("render default --video " + cli.dir + "/clip.nosuchformat --to 0.5 --size 160x100"), 2)
      << cli.log();
  EXPECT_NE(cli.log().find("ffmpeg"), std::string::npos) << cli.log();
  EXPECT_NE(cli.log().find("snakesim: error:"), std::string::npos) << cli.log();
  EXPECT_FALSE(std::filesystem::exists(cli.dir + "/clip.nosuchformat"));
  // --out and --video together, or neither.
  EXPECT_EQ(cli("render default --video " + out + " --out " + cli.dir + "/a.png"), 2);
  EXPECT_EQ(cli("render default"), 2);
}

}  // namespace
}  // namespace snakesim

#include "app/window_glfw.h"

#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>

#include "app/replay_source.h"
#include "app/user_config.h"
#include "app/video.h"
#include "app/window_input.h"
#include "imgui_impl_glfw.h"
#include "imgui_impl_opengl3.h"
#include "imgui_impl_opengl3_loader.h"
#include "io/atomic_file.h"
#include "io/scenario_file.h"
#include "session/gamepad.h"
#include "session/keys.h"
#include "session/loop.h"
#include "session/output_dir.h"
#include "session/registry.h"
#include "session/state_dump.h"
#include "ui/frame.h"
#include "ui/headless/script_run.h"
#include "ui/screenshot.h"
#include "ui/script_player.h"
#include "ui/style.h"
#include "ui/viewport.h"

namespace snakesim::app {

// ui/keys.h uses GLFW's key numbering (ImGui 1.86's GLFW backend fills io.KeysDown[] with it).
static_assert(key::kSpace == GLFW_KEY_SPACE && key::kA == GLFW_KEY_A && key::kF1 == GLFW_KEY_F1 &&
              key::kF12 == GLFW_KEY_F12 && key::kUp == GLFW_KEY_UP && key::kLeft == GLFW_KEY_LEFT &&
              key::kEscape == GLFW_KEY_ESCAPE && key::kHome == GLFW_KEY_HOME &&
              key::kLeftBracket == GLFW_KEY_LEFT_BRACKET && key::kTab == GLFW_KEY_TAB);
// ui/gamepad.h mirrors GLFW's gamepad layout.
static_assert(gamepad::kAxes == GLFW_GAMEPAD_AXIS_LAST + 1 &&
              gamepad::kButtons == GLFW_GAMEPAD_BUTTON_LAST + 1 &&
              gamepad::kAxisLeftX == GLFW_GAMEPAD_AXIS_LEFT_X &&
              gamepad::kAxisLeftY == GLFW_GAMEPAD_AXIS_LEFT_Y &&
              gamepad::kAxisRightX == GLFW_GAMEPAD_AXIS_RIGHT_X &&
              gamepad::kButtonB == GLFW_GAMEPAD_BUTTON_B &&
              gamepad::kButtonBack == GLFW_GAMEPAD_BUTTON_BACK &&
              gamepad::kButtonStart == GLFW_GAMEPAD_BUTTON_START && gamepad::kPress == GLFW_PRESS);

namespace {

using Clock = std::chrono::steady_clock;

double ProcessCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// HiDPI: the content scale of the monitor the window is on (1 on a normal screen).
float ContentScale(GLFWwindow* window) {
  float xs = 1.f, ys = 1.f;
  glfwGetWindowContentScale(window, &xs, &ys);
  return std::clamp(std::max(xs, ys), 1.f, 4.f);
}

struct GlfwError {
  std::string last;
};
GlfwError* g_error_sink = nullptr;  // GLFW's error callback takes no user pointer

// The first gamepad GLFW knows (a joystick with a gamepad mapping), or none.
struct GamepadReader {
  gamepad::Edges edges;
  GamepadInput read() {
    for (int jid = GLFW_JOYSTICK_1; jid <= GLFW_JOYSTICK_LAST; ++jid) {
      GLFWgamepadstate st;
      if (!glfwJoystickIsGamepad(jid) || !glfwGetGamepadState(jid, &st)) continue;
      return gamepad::FromState(st.axes, st.buttons, glfwGetGamepadName(jid), &edges);
    }
    edges = {};
    return {};
  }
};

void WriteDump(const std::string& path, const ui::UiState& ui, const Session& s) {
  try {
    const bool json = path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
    WriteFileAtomically(path, json ? StateJson(ui, s) : StateText(ui, s));
  } catch (const std::exception& e) {
    std::cerr << "snakesim: cannot write the state dump: " << e.what() << "\n";
  }
}

void WindowStopRecording(ui::UiState& ui, std::unique_ptr<VideoWriter>& recorder, const std::string& path,
                         const std::string& why) {
  try {
    const long frames = recorder->frames();
    recorder->close();
    ui.log(fmt::format("video: {} ({} frames){}", path, frames, why));
  } catch (const std::exception& e) {
    ui.log(std::string("video failed: ") + e.what(), true);
  }
  recorder.reset();
}

}  // namespace

int RunWindow(const GuiOptions& opt, std::string* why) {
  // Load first: a bad scenario is an input error whether or not there is a display.
  std::unique_ptr<ui::ScriptPlayer> player;
  if (!opt.script.empty()) player = std::make_unique<ui::ScriptPlayer>(LoadScript(opt.script));
  const Scenario scenario =
      opt.replay_scenario ? *opt.replay_scenario : LoadScenario(ResolveScenarioPath(opt.scenario));
  GlfwError err;
  g_error_sink = &err;
  glfwSetErrorCallback([](int, const char* d) {
    if (g_error_sink) g_error_sink->last = d;
  });
  if (!glfwInit()) {
    *why = err.last.empty() ? "glfwInit failed" : err.last;
    return kNoDisplay;
  }
  UserConfig cfg = LoadUserConfig();
  const int w0 = opt.width > 0 ? opt.width : cfg.width, h0 = opt.height > 0 ? opt.height : cfg.height;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // HiDPI: the window grows with the content scale
  GLFWwindow* window = glfwCreateWindow(w0, h0, ("snakesim - " + scenario.name).c_str(), nullptr, nullptr);
  if (!window) {
    *why = err.last.empty() ? "cannot create an OpenGL 3.3 window" : err.last;
    glfwTerminate();
    return kNoDisplay;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  if (imgl3wInit2(reinterpret_cast<GL3WGetProcAddressProc>(glfwGetProcAddress)) != 0) {
    *why = "cannot load the OpenGL 3.3 functions";
    glfwDestroyWindow(window);
    glfwTerminate();
    return kNoDisplay;
  }
  const float scale = ContentScale(window);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = cfg.imgui_ini.empty() ? nullptr : cfg.imgui_ini.c_str();
  ui::SetupStyle(scale);
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  // Tab is the control panel's key. ImGui 1.86 also "tabs" with it into the next widget of the focused
  // window (UpdateTabFocus reads io.KeyMap[ImGuiKey_Tab], with or without NavEnableKeyboard), where a slider
  // turns into a text field that swallows every later shortcut. Unmapped, ImGui never sees Tab;
  // HandleKeys (ui/panels_run.cpp) reads the key itself.
  io.KeyMap[ImGuiKey_Tab] = -1;
  io.ConfigFlags &= ~ImGuiConfigFlags_NavEnableKeyboard;
  KeyRelay keys;
  keys.install(window);
  ImGui_ImplOpenGL3_Init("#version 330");

  Session session(scenario, RegisteredReferences());
  ui::UiState ui;
  if (!opt.replay.empty()) {  // `snakesim replay`: the trace is the record, shown on the timeline
    const long rows = LoadReplay({opt.replay, scenario, ""}, session);
    ui.timeline.replay = true;
    ui.timeline.row = 0;
    ui.log(fmt::format("replay of {} ({} rows)", opt.replay, rows));
  }
  ui.content_scale = scale;
  ui.config_dir = cfg.dir;
  ui.scenario_names = ListScenarios();
  ui.run.playing = !opt.paused;
  ui.export_dir = DefaultOutputDir();
  if (ui.export_dir.empty()) ui.export_dir = std::filesystem::absolute("snakesim-output").string();
  // The panels' layout: a saved one was laid out in the window size saved with it.
  for (PanelPlacement* p : {&ui.layout.controls, &ui.layout.plots}) {
    p->display_w = static_cast<float>(cfg.width) * scale;
    p->display_h = static_cast<float>(cfg.height) * scale;
  }
  ui.log(std::string("OpenGL ") + reinterpret_cast<const char*>(glGetString(GL_VERSION)) + ", " +
         reinterpret_cast<const char*>(glGetString(0x1F01 /* GL_RENDERER */)));
  RequestQueue queue;
  std::unique_ptr<VideoWriter> recorder;  // V: the window as a video
  std::string record_path;
  int record_w = 0, record_h = 0;
  GamepadReader pad;
  const auto start = Clock::now();
  auto last = start, last_dump = start;
  double last_cpu = ProcessCpuSeconds();
  double script_t = 0.;
  while (!glfwWindowShouldClose(window) && !ui.quit_requested) {
    keys.before_events(window);
    glfwPollEvents();
    const auto now = Clock::now();
    // A script runs on its own clock: the same frames, inputs and steps however fast the display is.
    const double dt = player ? ui::ScriptPlayer::kFrame : std::chrono::duration<double>(now - last).count();
    last = now;
    if (const float sc = ContentScale(window); std::abs(sc - ui.content_scale) > 0.01) {
      // Moved to a monitor with another scale (GLFW resizes the window): new sizes and a new font atlas.
      ImGui_ImplOpenGL3_DestroyFontsTexture();
      ui::SetupStyle(sc);
      ImGui_ImplOpenGL3_CreateFontsTexture();
      ui.content_scale = sc;
      ui.fit_requested = true;
      ui.log("content scale " + std::to_string(sc).substr(0, 4));
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    if (player) {
      if (player->done(script_t)) break;
      player->before_frame(script_t, io, ui, session, queue);
      script_t += ui::ScriptPlayer::kFrame;
    }
    ImGui::NewFrame();
    ui.keep_dir = ui.export_dir;  // a long session's reset keeps it there
    ui::DrawFrame(ui, session, queue, {dt, pad.read()});
    ImGui::Render();
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(window, &fw, &fh);
    glViewport(0, 0, fw, fh);
    const ImVec4 bg = ImGui::ColorConvertU32ToFloat4(ui::kGroundColor);
    glClearColor(bg.x, bg.y, bg.z, 1.f);  // the viewport's ground: cheaper than a full-screen quad
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    const double ui_s = std::chrono::duration<double>(Clock::now() - now).count();
    ui.run.ui_ms += 0.05 * (1e3 * ui_s - ui.run.ui_ms);
    for (const std::string& shot : player ? player->take_screenshots() : std::vector<std::string>{}) {
      const std::string path = ui::ResolveOutput(opt.out_dir, shot);
      const std::string e = ui::WritePng(path, ui::ReadFramebuffer(fw, fh), fw, fh);
      std::cout << (e.empty() ? "wrote " + path : "snakesim: screenshot failed: " + e) << "\n";
    }
    // V / the toolbar's rec: the frames as drawn, piped to ffmpeg (app/video.h) at a nominal 60 fps.
    if (ui.record_toggle_requested) {
      ui.record_toggle_requested = false;
      if (recorder) {
        WindowStopRecording(ui, recorder, record_path, "");
      } else {
        try {
          record_path = UniqueOutputPath(ui.export_dir, "snakesim", ".mp4", std::time(nullptr));
          std::filesystem::create_directories(ui.export_dir);
          recorder = std::make_unique<VideoWriter>(VideoOptions{record_path, fw, fh, 60.});
          record_w = fw, record_h = fh;
          ui.log("recording " + record_path + " (V stops)");
        } catch (const std::exception& e) {
          ui.log(std::string("video failed: ") + e.what(), true);
        }
      }
    }
    if (recorder) {
      if (fw != record_w || fh != record_h) {
        WindowStopRecording(ui, recorder, record_path, " (the window was resized)");
      } else {
        try {
          recorder->frame(ui::ReadFramebuffer(fw, fh));
        } catch (const std::exception& e) {
          ui.log(std::string("video failed: ") + e.what(), true);
          recorder.reset();
        }
      }
    }
    ui.recording = recorder != nullptr;
    if (ui.screenshot_requested) {
      ui.screenshot_requested = false;
      const std::string path = ui::ScreenshotPath(ui.export_dir);
      const std::string e = ui::WritePng(path, ui::ReadFramebuffer(fw, fh), fw, fh);
      ui.log(e.empty() ? "screenshot: " + path : "screenshot failed: " + e, !e.empty());
    }
    const auto swap0 = Clock::now();
    glfwSwapBuffers(window);
    ui.run.present_ms +=
        0.05 * (1e3 * std::chrono::duration<double>(Clock::now() - swap0).count() - ui.run.present_ms);
    AdvanceFrame(ui, session, queue, dt, player ? std::numeric_limits<double>::infinity() : -1.);
    const double cpu = ProcessCpuSeconds();
    ui.run.cpu_ms += 0.05 * (1e3 * (cpu - last_cpu) - ui.run.cpu_ms);
    last_cpu = cpu;
    if (!opt.dump_state.empty() && std::chrono::duration<double>(Clock::now() - last_dump).count() > 0.1) {
      WriteDump(opt.dump_state, ui, session);
      last_dump = Clock::now();
    }
    if (opt.quit_after > 0. && std::chrono::duration<double>(Clock::now() - start).count() > opt.quit_after)
      break;
  }
  if (recorder) {
    WindowStopRecording(ui, recorder, record_path, " (the window closed)");
    std::cout << ui.messages.back().text << "\n";
  }
  if (!opt.dump_state.empty()) WriteDump(opt.dump_state, ui, session);
  if (player && !opt.out_dir.empty()) {
    std::string tp, mp;
    const std::string e = session.export_to(opt.out_dir, &tp, &mp);
    std::cout << (e.empty() ? "wrote " + tp + " and " + mp : "snakesim: export failed: " + e) << "\n";
  }
  int ww = 0, wh = 0, fw = 0, fh = 0, sw = 0, sh = 0;
  glfwGetWindowSize(window, &ww, &wh);
  glfwGetFramebufferSize(window, &fw, &fh);
  UnscaledWindowSize(ww, wh, fw, fh, ui.content_scale, &sw, &sh);
  SaveWindowSize(cfg, sw, sh);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  g_error_sink = nullptr;
  return 0;
}

}  // namespace snakesim::app

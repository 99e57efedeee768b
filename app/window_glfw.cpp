#include "app/window_glfw.h"

#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <thread>

#include "app/replay_source.h"
#include "app/user_config.h"
#include "app/window_input.h"
#include "app/window_video.h"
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

// A session longer than this (simulated seconds since its last export) is not thrown away without asking.
constexpr double kAskBeforeQuitS = 60.;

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

// SIGTERM while the window is open: the loop exports the session and ends (a signal handler may only set
// a flag). A second SIGTERM meets the process's usual handler again (io/atomic_file.h).
volatile std::sig_atomic_t g_terminate = 0;
struct sigaction g_usual_term = {};
extern "C" void OnWindowTerminate(int) {
  g_terminate = 1;
  sigaction(SIGTERM, &g_usual_term, nullptr);  // async-signal-safe
}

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

// GLFW, the OpenGL 3.3 context and ImGui's backends; null (and *why) without a display.
GLFWwindow* OpenWindow(const GuiOptions& opt, const UserConfig& cfg, const std::string& title, std::string* why) {
  static GlfwError err;
  g_error_sink = &err;
  glfwSetErrorCallback([](int, const char* d) {
    if (g_error_sink) g_error_sink->last = d;
  });
  if (!glfwInit()) {
    *why = err.last.empty() ? "glfwInit failed" : err.last;
    return nullptr;
  }
  const int w0 = opt.width > 0 ? opt.width : cfg.width, h0 = opt.height > 0 ? opt.height : cfg.height;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // HiDPI: the window grows with the content scale
  GLFWwindow* window = glfwCreateWindow(w0, h0, title.c_str(), nullptr, nullptr);
  if (!window) {
    *why = err.last.empty() ? "cannot create an OpenGL 3.3 window" : err.last;
    glfwTerminate();
    return nullptr;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  if (imgl3wInit2(reinterpret_cast<GL3WGetProcAddressProc>(glfwGetProcAddress)) != 0) {
    *why = "cannot load the OpenGL 3.3 functions";
    glfwDestroyWindow(window);
    glfwTerminate();
    return nullptr;
  }
  return window;
}

// Everything the window's loop keeps between frames.
struct WindowApp {
  WindowApp(const GuiOptions& o, const Scenario& s, std::unique_ptr<ui::ScriptPlayer> p)
      : opt(o), session(s, RegisteredReferences(), Options(o)), player(std::move(p)) {}
  static SessionOptions Options(const GuiOptions& o) {
    SessionOptions so = o.script.empty() ? SessionOptions{} : SessionOptions::EveryStep();
    so.record_cap_mb = o.record_cap_mb;
    so.keyframe_period = o.keyframe_period;
    return so;
  }
  const GuiOptions& opt;
  GLFWwindow* window = nullptr;
  UserConfig cfg;
  Session session;
  ui::UiState ui;
  RequestQueue queue;
  KeyRelay keys;
  GamepadReader pad;
  WindowVideo video;
  std::unique_ptr<ui::ScriptPlayer> player;
  Clock::time_point start, last, last_dump;
  double last_cpu = 0.;
  double script_t = 0.;
  int fw = 0, fh = 0;
  bool quit = false;
};

// ImGui, its style and input, and the UiState the panels start from.
void SetUp(WindowApp& a) {
  const float scale = ContentScale(a.window);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = a.cfg.imgui_ini.empty() ? nullptr : a.cfg.imgui_ini.c_str();
  ui::SetupStyle(scale);
  ImGui_ImplGlfw_InitForOpenGL(a.window, true);
  // Tab is the control panel's key. ImGui 1.86 also "tabs" with it into the next widget of the focused
  // window (UpdateTabFocus reads io.KeyMap[ImGuiKey_Tab], with or without NavEnableKeyboard), where a slider
  // turns into a text field that swallows every later shortcut. Unmapped, ImGui never sees Tab;
  // HandleKeys (ui/panels_run.cpp) reads the key itself.
  io.KeyMap[ImGuiKey_Tab] = -1;
  io.ConfigFlags &= ~ImGuiConfigFlags_NavEnableKeyboard;
  a.keys.install(a.window);
  ImGui_ImplOpenGL3_Init("#version 330");
  ui::UiState& ui = a.ui;
  if (!a.opt.replay.empty()) {  // `snakesim replay`: the trace is the record, shown on the timeline
    const long rows = LoadReplay({a.opt.replay, a.session.scenario(), ""}, a.session);
    ui.timeline.replay = true;
    ui.timeline.row = 0;
    ui.log(fmt::format("replay of {} ({} rows)", a.opt.replay, rows));
  }
  ui.content_scale = scale;
  ui.config_dir = a.cfg.dir;
  ui.scenario_names = ListScenarios();
  ui.run.playing = !a.opt.paused;
  ui.export_dir = DefaultOutputDir();
  if (ui.export_dir.empty()) ui.export_dir = std::filesystem::absolute("snakesim-output").string();
  // The panels' layout: a saved one was laid out in the window size saved with it.
  for (PanelPlacement* p : {&ui.layout.controls, &ui.layout.plots}) {
    p->display_w = static_cast<float>(a.cfg.width) * scale;
    p->display_h = static_cast<float>(a.cfg.height) * scale;
  }
  ui.log(std::string("OpenGL ") + reinterpret_cast<const char*>(glGetString(GL_VERSION)) + ", " +
         reinterpret_cast<const char*>(glGetString(0x1F01 /* GL_RENDERER */)));
  if (const Record* r = a.session.record(); r && r->ok())
    ui.log(fmt::format("the record is in {} (cap {:.0f} MB: the Export panel)", r->dir(),
                       a.session.options().record_cap_mb));
  a.start = a.last = a.last_dump = Clock::now();
  a.last_cpu = ProcessCpuSeconds();
}

// Moved to a monitor with another scale (GLFW resizes the window): new sizes and a new font atlas.
void FollowContentScale(WindowApp& a) {
  const float sc = ContentScale(a.window);
  if (std::abs(sc - a.ui.content_scale) <= 0.01) return;
  ImGui_ImplOpenGL3_DestroyFontsTexture();
  ui::SetupStyle(sc);
  ImGui_ImplOpenGL3_CreateFontsTexture();
  a.ui.content_scale = sc;
  a.ui.fit_requested = true;
  a.ui.log("content scale " + std::to_string(sc).substr(0, 4));
}

// Builds and renders one frame; returns the wall time since the last one (the script's own clock).
double DrawWindowFrame(WindowApp& a, Clock::time_point now) {
  const double dt = a.player ? ui::ScriptPlayer::kFrame : std::chrono::duration<double>(now - a.last).count();
  a.last = now;
  FollowContentScale(a);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  if (a.player) {
    a.player->before_frame(a.script_t, ImGui::GetIO(), a.ui, a.session, a.queue);
    a.script_t += ui::ScriptPlayer::kFrame;
  }
  ImGui::NewFrame();
  a.ui.keep_dir = a.ui.export_dir;  // a long session's reset keeps it there
  ui::DrawFrame(a.ui, a.session, a.queue, {dt, a.pad.read()});
  ImGui::Render();
  glfwGetFramebufferSize(a.window, &a.fw, &a.fh);
  glViewport(0, 0, a.fw, a.fh);
  const ImVec4 bg = ImGui::ColorConvertU32ToFloat4(ui::kGroundColor);
  glClearColor(bg.x, bg.y, bg.z, 1.f);  // the viewport's ground: cheaper than a full-screen quad
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  const double ui_s = std::chrono::duration<double>(Clock::now() - now).count();
  a.ui.run.ui_ms += 0.05 * (1e3 * ui_s - a.ui.run.ui_ms);
  return dt;
}

// The framebuffer as the script's screenshots, F12, and the video (app/window_video.h).
void CaptureFrame(WindowApp& a) {
  ui::UiState& ui = a.ui;
  for (const std::string& shot : a.player ? a.player->take_screenshots() : std::vector<std::string>{}) {
    const std::string path = ui::ResolveOutput(a.opt.out_dir, shot);
    const std::string e = ui::WritePng(path, ui::ReadFramebuffer(a.fw, a.fh), a.fw, a.fh);
    std::cout << (e.empty() ? "wrote " + path : "snakesim: screenshot failed: " + e) << "\n";
  }
  if (ui.record_toggle_requested) {
    ui.record_toggle_requested = false;
    if (a.video.recording())
      a.video.stop(ui, "");
    else
      a.video.start(ui, a.fw, a.fh, a.session.sim().time());
  }
  a.video.frame(ui, a.fw, a.fh, a.session.sim().time(), ui.timeline.live() && !a.session.resuming());
  a.video.poll(ui);
  ui.recording = a.video.recording();
  ui.fixed_sim_step = a.video.sim_step();
  if (ui.screenshot_requested) {
    ui.screenshot_requested = false;
    const std::string path = ui::ScreenshotPath(ui.export_dir);
    const std::string e = ui::WritePng(path, ui::ReadFramebuffer(a.fw, a.fh), a.fw, a.fh);
    ui.log(e.empty() ? "screenshot: " + path : "screenshot failed: " + e, !e.empty());
  }
}

// Ctrl+Q, the window's close button and SIGTERM. A session not exported for over a minute is not thrown
// away: the first two ask (Export and quit / Quit / Cancel), SIGTERM exports it and ends.
void HandleQuit(WindowApp& a) {
  ui::UiState& ui = a.ui;
  const bool unsaved = !ui.timeline.replay && !a.player && a.session.unsaved_seconds() > kAskBeforeQuitS;
  if (g_terminate) {
    g_terminate = 0;
    if (unsaved) {
      RequestQueue q;
      q.post(ExportSession{ui.export_dir, true, "sigterm", ui.export_trace});
      for (const std::string& m : ApplyRequests(a.session, q)) std::cout << "snakesim: SIGTERM: " << m << "\n";
    }
    a.quit = true;
    return;
  }
  if (glfwWindowShouldClose(a.window) || ui.quit_requested) {
    glfwSetWindowShouldClose(a.window, GLFW_FALSE);
    ui.quit_requested = false;
    if (unsaved)
      ui.quit_dialog = true;
    else
      a.quit = true;
  }
  switch (ui.quit_choice) {
    case ui::UiState::QuitChoice::kExportAndQuit: {
      RequestQueue q;
      q.post(ExportSession{ui.export_dir, true, "session", ui.export_trace});
      for (const std::string& m : ApplyRequests(a.session, q)) std::cout << "snakesim: " << m << "\n";
      a.quit = true;
      break;
    }
    case ui::UiState::QuitChoice::kQuit:
      a.quit = true;
      break;
    default:
      break;
  }
  ui.quit_choice = ui::UiState::QuitChoice::kNone;
}

// One turn of the loop: input, the frame, captures, the swap, the run's advance, the state dump.
void RunFrame(WindowApp& a) {
  glfwPollEvents();
  a.keys.deliver(a.window);
  const auto now = Clock::now();
  if (a.player && a.player->done(a.script_t)) {
    a.quit = true;
    return;
  }
  const double dt = DrawWindowFrame(a, now);
  CaptureFrame(a);
  const auto swap0 = Clock::now();
  glfwSwapBuffers(a.window);
  a.ui.run.present_ms +=
      0.05 * (1e3 * std::chrono::duration<double>(Clock::now() - swap0).count() - a.ui.run.present_ms);
  AdvanceFrame(a.ui, a.session, a.queue, dt, a.player ? std::numeric_limits<double>::infinity() : -1.);
  const double cpu = ProcessCpuSeconds();
  a.ui.run.cpu_ms += 0.05 * (1e3 * (cpu - a.last_cpu) - a.ui.run.cpu_ms);
  a.last_cpu = cpu;
  if (!a.opt.dump_state.empty() && std::chrono::duration<double>(Clock::now() - a.last_dump).count() > 0.1) {
    WriteDump(a.opt.dump_state, a.ui, a.session);
    a.last_dump = Clock::now();
  }
  if (a.opt.quit_after > 0. && std::chrono::duration<double>(Clock::now() - a.start).count() > a.opt.quit_after)
    a.quit = true;
  HandleQuit(a);
}

// The video finished, the last dump, a script's export, the window's size saved, ImGui and GLFW closed.
void TearDown(WindowApp& a) {
  const bool recording = a.video.recording();
  if (recording) a.video.stop(a.ui, " (the window closed)");
  while (!a.video.poll(a.ui)) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  if (recording) std::cout << a.ui.messages.back().text << "\n";
  if (!a.opt.dump_state.empty()) WriteDump(a.opt.dump_state, a.ui, a.session);
  if (a.player && !a.opt.out_dir.empty()) {
    std::string tp, mp;
    const std::string e = a.session.export_to(a.opt.out_dir, &tp, &mp);
    std::cout << (e.empty() ? "wrote " + tp + " and " + mp : "snakesim: export failed: " + e) << "\n";
  }
  int ww = 0, wh = 0, fw = 0, fh = 0, sw = 0, sh = 0;
  glfwGetWindowSize(a.window, &ww, &wh);
  glfwGetFramebufferSize(a.window, &fw, &fh);
  UnscaledWindowSize(ww, wh, fw, fh, a.ui.content_scale, &sw, &sh);
  SaveWindowSize(a.cfg, sw, sh);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(a.window);
  glfwTerminate();
  g_error_sink = nullptr;
}

}  // namespace

int RunWindow(const GuiOptions& opt, std::string* why) {
  // Load first: a bad scenario is an input error whether or not there is a display.
  std::unique_ptr<ui::ScriptPlayer> player;
  if (!opt.script.empty()) player = std::make_unique<ui::ScriptPlayer>(LoadScript(opt.script));
  const Scenario scenario =
      opt.replay_scenario ? *opt.replay_scenario : LoadScenario(ResolveScenarioPath(opt.scenario));
  const UserConfig cfg = LoadUserConfig();
  GLFWwindow* window = OpenWindow(opt, cfg, "snakesim - " + scenario.name, why);
  if (!window) return kNoDisplay;
  WindowApp a(opt, scenario, std::move(player));
  a.window = window;
  a.cfg = cfg;
  SetUp(a);
  struct sigaction sa = {};
  sa.sa_handler = OnWindowTerminate;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGTERM, &sa, &g_usual_term);
  while (!a.quit) RunFrame(a);
  sigaction(SIGTERM, &g_usual_term, nullptr);
  TearDown(a);
  return 0;
}

}  // namespace snakesim::app

#pragma once
// Key codes as ImGui 1.86 sees them: the GLFW backend stores GLFW key codes in io.KeysDown[], so the UI
// uses GLFW's numbering (the app checks that these match GLFW's constants at compile time, and the
// headless renderer sets io.KeysDown[] with the same codes). The help overlay lists kBindings.
#include <string>

namespace snakesim::key {

constexpr int kSpace = 32, kPeriod = 46;
constexpr int k0 = 48, k1 = 49, k9 = 57;
constexpr int kA = 65, kC = 67, kD = 68, kE = 69, kF = 70, kG = 71, kL = 76, kN = 78, kO = 79, kP = 80,
              kQ = 81, kR = 82, kS = 83, kT = 84, kV = 86, kW = 87, kX = 88;
constexpr int kLeftBracket = 91, kRightBracket = 93;
constexpr int kEscape = 256, kEnter = 257, kTab = 258, kBackspace = 259, kDelete = 261, kRight = 262,
              kLeft = 263, kDown = 264, kUp = 265, kHome = 268;
constexpr int kF1 = 290, kF12 = 301;
constexpr int kLeftShift = 340, kLeftControl = 341, kRightShift = 344;

struct Binding {
  const char* keys;
  const char* action;
};

inline constexpr Binding kBindings[] = {
    {"Space", "play / pause"},
    {"N  or  .", "step (paused; repeats while held; the step size is in View)"},
    {"Shift+N", "step 100 ms (paused)"},
    {"R", "reset the run to t = 0"},
    {"<-  /  -> (paused)",
     "timeline: show the record 0.1 s back / forward (Shift: 1 s; also the toolbar's slider)"},
    {"G (timeline)",
     "resume the run from the instant shown (from the nearest keyframe, in the background with progress and "
     "Cancel; what came after is dropped)"},
    {"[  /  ]", "speed ×½ / ×2 (0.05× … 20×)"},
    {"W A S D  or  arrows", "steer: hold W/S to speed up/slow down, A/D to turn (takes over as operator)"},
    {"X", "stop the operator reference (u = ω = 0)"},
    {"O", "switch between the operator and the scripted reference (restarted at the head)"},
    {"right-click, or drag the target", "put / move a steering target (takes over as operator)"},
    {"T", "clear the steering target"},
    {"click a joint", "fail it / repair it (hover shows its index, angle and torque)"},
    {"1 … 9", "fail / repair joint 1 … 9"},
    {"left / middle drag", "pan the view (stops following the robot)"},
    {"Ctrl + left-drag a link", "pull it with a spring (Box2D plant; the controller keeps working)"},
    {"obstacle tool: circle / box",
     "left-drag: a circle (centre, radius) / a box (corner to corner); drag an obstacle: move it"},
    {"Del  or  right-click an obstacle", "delete it (the selected one; with the obstacle tool on)"},
    {"mouse wheel", "zoom about the cursor (about the centre while following)"},
    {"F", "follow the robot on / off (its centre of mass stays in the middle)"},
    {"C  or  Home", "fit the robot in view"},
    {"Tab", "show / hide the control panel (never moves the keyboard into a field)"},
    {"P", "show / hide the plots"},
    {"L", "reset the panel layout (also View -> Reset layout)"},
    {"Enter  or  Esc", "leave a text field (keys act as shortcuts again)"},
    {"Ctrl+E", "export trace.csv + metrics.json of the session so far (a new timestamped folder)"},
    {"Ctrl+S", "save the session as a scenario JSON for snakesim run (robot, obstacles, failures, gains)"},
    {"F12", "save a screenshot (a new timestamped PNG)"},
    {"V", "record a video on / off (a new timestamped MP4 in the export folder; needs ffmpeg)"},
    {"F1", "show / hide this list"},
    {"Esc", "close this list"},
    {"Ctrl+Q", "quit (asks first when over 60 s of the session is not exported)"},
    {"gamepad", "left stick: speed and turn; right stick x: turn; B: stop; Start: play / pause; Back: reset"},
};

}  // namespace snakesim::key

namespace snakesim::key {

// A key by name, as scripts spell it: a … z, 0 … 9, space, period, up, down, left, right, home, tab,
// escape, f1, f12, [ and ]. −1 if unknown.
int FromName(const std::string& name);

}  // namespace snakesim::key

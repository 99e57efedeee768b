#pragma once
// Scripted sessions (`snakesim script FILE`): the format, and the actions that act on the session alone.
// A script's actions are replayed frame by frame, through the same input paths as a person (ImGui's mouse
// and keys: ui/script_player.h) or as requests on the Session (here), in the window or headless.
//
// Format: one action per line, `AT VERB ARGS…`, AT in seconds of script time (frames at 60 Hz; the
// simulation advances speed × 1/60 s per frame while playing, so at 1× script time is sim time); `#`
// starts a comment. Actions at the same time run in file order. Screen coordinates are window pixels.
// A line `scenario NAME` (no time) names the scenario to run (default: "default").
//   key K                 press and release key K (ui/keys.h names; "ctrl+e" holds Ctrl)
//   hold K S              hold key K for S seconds
//   move X Y              move the mouse to a screen point        move_world X Y   … to a world point [m]
//   click X Y [B]         click (B = left, right, middle)         click_world X Y [B]
//   click_joint K         click joint K (1-based) where it is on screen now
//   drag X0 Y0 X1 Y1 [B]  press, move over 10 frames, release
//   drag K X Y [for S]    pull link K (1-based, 1 = head) by its centre towards world point (X, Y) [m] with
//                         the drag's spring (sim/perturbation.h; Box2D plant), for S seconds or until
//   release               lets go (a later `drag K …` moves the target or grabs another link)
//   fail K [MODE [KEY=V…]] / repair K   joint K (1-based) through the joints panel's request, failed as
//                         MODE (sim/failures.h: free (default), locked, weak, intermittent, sensor_frozen,
//                         sensor_bias) with its parameters: locked release=true release_after=S,
//                         weak torque_scale=S torque_limit=N, intermittent on=S off=S, sensor_bias bias=R
//                         (a live lock jams where the joint is: no angle=)
//   gain NAME V…          K_w1 x y θ | K_w2 x y θ | K_phi v (all) or v_1 … v_{n−1} | alpha | v | T |
//                         period | torque_limit (inf = none)
//   reference operator [U W] | reference scripted [INDEX]   switch (restarted at the head)
//   command U W           operator command [m/s, rad/s]       target X Y   steering target [m]
//   play | pause | speed S
//   screenshot FILE       the next rendered frame, as PNG     export DIR   trace.csv + metrics.json
//   open SECTION…         open exactly these control sections (steering joints gains scenario view export)
//   click_widget NAME     click a named panel button where it was drawn last frame (joints.schedule_add,
//                         joints.repair_all, gains.paper_defaults, gains.scenario, scenario.apply,
//                         toolbar.play, toolbar.step, toolbar.reset, export.export,
//                         export.save_scenario, world.circle, world.box)
//   schedule K AT [fail|repair]   fill the joints panel's schedule fields (then click joints.schedule_add)
//   show grid|trail|reference|ghost|friction|follow on|off    view options
//   tab tracking|errors|cost      the plots tab
//   end                   stop here (otherwise the script ends one frame after its last action)
#include <string>
#include <vector>

#include "session/front_end.h"
#include "session/requests.h"
#include "session/session.h"

namespace snakesim {

constexpr double kScriptFrame = 1. / 60.;  // script time per frame [s]

struct ScriptAction {
  double at = 0.;
  std::string verb;
  std::vector<std::string> args;
  int line = 0;
};

struct Script {
  std::string file;
  std::string scenario = "default";
  std::vector<ScriptAction> actions;  // sorted by time (stable)
  double end = 0.;                    // script time at which it stops
};

// Throws InputError naming FILE:LINE for a bad line.
Script ParseScript(const std::string& text, const std::string& file);
Script LoadScript(const std::string& path);

// Argument i of an action as a number ("inf" allowed), a mouse button (left, right, middle: 0, 1, 2; left
// if absent) or a joint (1-based in the file, 0-based returned, checked against the robot's n − 1 joints).
// Each throws InputError naming FILE:LINE.
double ScriptNumber(const ScriptAction& a, std::size_t i, const std::string& file);
int ScriptButton(const ScriptAction& a, std::size_t i, const std::string& file);
int ScriptJoint(const ScriptAction& a, std::size_t i, const std::string& file, const Session& s);
// The failure of a `fail K [MODE [KEY=V…]]` action (sim/failures.h; joint and time are set when it acts):
// an unknown mode (with "did you mean"), a key of another mode or an impossible value throws InputError.
FailureSpec ScriptFailure(const ScriptAction& a, const std::string& file);
// Whether a `drag` action is the robot's (drag K X Y [for S]) rather than the mouse's (drag X0 Y0 X1 Y1 [B]).
bool IsLinkDrag(const ScriptAction& a);

// Plays an action that acts on the session or the run alone (fail, repair, gain, reference, command, target,
// export, play, pause, speed): posts its requests to q or sets fe.run. False for the front end's verbs
// (keys, the mouse, widgets, panels, view options, screenshots), which the front end plays itself.
bool PlaySessionAction(const ScriptAction& a, const std::string& file, const Session& s, FrontEnd& fe,
                       RequestQueue& q);

}  // namespace snakesim

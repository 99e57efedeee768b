#pragma once
// The panels around the viewport. Each reads the session, edits UiState and posts requests; none changes
// the simulation directly.
#include <string>
#include <vector>

#include "session/requests.h"
#include "session/session.h"
#include "session/steering.h"
#include "ui/ui_state.h"

namespace snakesim::ui {

// Remembers the last item's rectangle as ui.widgets[name] (a script's `click_widget NAME`).
void RememberWidget(UiState& ui, const char* name);
// Text in the disabled colour, wrapped at the panel's edge.
void DisabledTextWrapped(const std::string& text);

// ImGui::Begin for the control panel or the plots, placed by session/panel_layout.h (kept inside the
// window, docked panels follow a resize, reset on request); returns the panel's rectangle this frame.
ScreenRect BeginPanel(const char* name, bool* open, Panel which, PanelPlacement* place, const UiState& ui,
                      int flags);

// Keyboard shortcuts and steering (when no text field has the keyboard).
void HandleKeys(UiState& ui, const Session& s, RequestQueue& q, const GamepadInput& pad, double dt);

// Run control along the top: play/pause, step, reset, speed, time, real-time factor, FPS.
void DrawToolbar(UiState& ui, const Session& s, RequestQueue& q);
// Divergence, "cannot keep up" and the last message, over the viewport.
void DrawStatus(UiState& ui, const Session& s);
// While a resume runs (session/resume.h): its progress, the time left and Cancel, over the view.
void DrawResumeProgress(UiState& ui, const Session& s, RequestQueue& q);
// The control panel on the right.
void DrawControls(UiState& ui, const Session& s, RequestQueue& q);
void SteeringSection(UiState& ui, const Session& s, RequestQueue& q);
void JointsSection(UiState& ui, const Session& s, RequestQueue& q);
void GainsSection(UiState& ui, const Session& s, RequestQueue& q);
void ScenarioSection(UiState& ui, const Session& s, RequestQueue& q);
void ViewSection(UiState& ui, const Session& s);
// The obstacle tool and the joint stops, live: the end of the scenario section.
void WorldSection(UiState& ui, const Session& s, RequestQueue& q);
void ExportSection(UiState& ui, const Session& s, RequestQueue& q);
// Who tells the controller of a failure, and the residual detector's hypothesis probabilities
// (ui/panels_diagnosis.cpp).
void DiagnosisSection(UiState& ui, const Session& s);
// The live plots along the bottom.
void DrawPlots(UiState& ui, const Session& s);
// F1: every key and mouse binding.
void DrawHelp(UiState& ui);
// The question before quitting a session not exported for over a minute (UiState::quit_dialog).
void DrawQuitDialog(UiState& ui, const Session& s);

}  // namespace snakesim::ui

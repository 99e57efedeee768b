#pragma once
// Where the panels go in a window of any size, as arithmetic the panels (ui/) apply with
// ImGui::SetNextWindowPos/Size and the tests check without ImGui:
// - the default layout: the control panel along the right edge (full height), the plots along the bottom
//   left of it, the toolbar across the top left of it;
// - a resize moves a panel that sits at its default place (docked) to its default place in the new size, and
//   keeps one the user placed inside the window;
// - a panel not inside the window (a saved layout from a larger window, or dragged off screen) is moved in,
//   or laid out anew if it is larger than the window;
// - a reset lays every panel out anew.
#include <optional>

#include "session/front_end.h"

namespace snakesim {

// The default rectangles in a w × h display (pixels) at a content scale.
ScreenRect DefaultControlsRect(float w, float h, double scale);
ScreenRect DefaultPlotsRect(float w, float h, double scale);

// r lies within [0, w] × [0, h], to tol pixels.
bool Inside(const ScreenRect& r, float w, float h, float tol = 1.f);
// r shrunk to the display if larger, then moved inside it.
ScreenRect ClampInto(ScreenRect r, float w, float h);
// a and b agree within tol pixels on every side.
bool SameRect(const ScreenRect& a, const ScreenRect& b, float tol = 2.f);

// What a panel remembers between frames.
struct PanelPlacement {
  bool seen = false;  // rect holds the panel's rectangle from a frame where it was drawn
  ScreenRect rect;
  float display_w = 0, display_h = 0;  // the display size rect was laid out in (0: unknown)
};

struct PanelLayout {
  PanelPlacement controls, plots;
  bool reset_requested = false;  // L, or View -> Reset layout: every panel to its default next frame
};

// The rectangle to give the panel this frame in a w × h display, or nothing (leave it where it is: the user
// may be dragging it).
enum class Panel { kControls, kPlots };
std::optional<ScreenRect> PlacePanel(const PanelPlacement& p, Panel which, float w, float h, double scale,
                                     bool reset);

// After a frame drew the panel at rect in a w × h display: what it remembers. (The first frame's rect is
// the saved layout's, laid out in the display size the app last saved, which the app puts in display_w/h
// beforehand; that size is kept until the next frame has compared it.)
void NotePanel(PanelPlacement* p, const ScreenRect& rect, float w, float h);

}  // namespace snakesim

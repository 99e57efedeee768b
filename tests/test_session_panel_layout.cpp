// The panels' layout arithmetic (session/panel_layout.h): the default layout fits any window, a docked panel
// follows a resize, a panel the user placed is kept inside, a saved layout that does not fit is repaired,
// and a reset restores the default.
#include <gtest/gtest.h>

#include "session/panel_layout.h"

namespace snakesim {
namespace {

PanelPlacement Seen(const ScreenRect& r, float w, float h) {
  PanelPlacement p;
  NotePanel(&p, r, w, h);  // the first frame keeps the display it was given (here: none)
  p.display_w = w, p.display_h = h;
  return p;
}

TEST(PanelLayout, TheDefaultLayoutFitsEveryWindowWithoutOverlap) {
  for (const auto& [w, h] : {std::pair{800.f, 500.f}, {1280.f, 800.f}, {1600.f, 1000.f}, {640.f, 360.f}}) {
    const ScreenRect c = DefaultControlsRect(w, h, 1.), p = DefaultPlotsRect(w, h, 1.);
    EXPECT_TRUE(Inside(c, w, h, 0.f)) << w << "x" << h;
    EXPECT_TRUE(Inside(p, w, h, 0.f)) << w << "x" << h;
    EXPECT_LE(p.x + p.w, c.x + 0.5f) << "the plots end where the controls begin at " << w << "x" << h;
    EXPECT_FLOAT_EQ(c.x + c.w, w);  // along the right edge
    EXPECT_FLOAT_EQ(p.y + p.h, h);  // along the bottom
    // The viewport keeps at least half of the width and of the height.
    EXPECT_GE(c.x, 0.5f * w);
    EXPECT_GE(p.y, 0.5f * h);
  }
  // As before at the size the screenshots use: 370 px of controls, 280 px of plots.
  EXPECT_FLOAT_EQ(DefaultControlsRect(1280, 800, 1.).w, 370.f);
  EXPECT_FLOAT_EQ(DefaultPlotsRect(1280, 800, 1.).h, 280.f);
}

TEST(PanelLayout, ADockedPanelFollowsAResize) {
  for (Panel which : {Panel::kControls, Panel::kPlots}) {
    auto def = [&](float w, float h) {
      return which == Panel::kControls ? DefaultControlsRect(w, h, 1.) : DefaultPlotsRect(w, h, 1.);
    };
    PanelPlacement p = Seen(def(1280, 800), 1280, 800);
    EXPECT_FALSE(PlacePanel(p, which, 1280, 800, 1., false)) << "no resize: left alone";
    for (const auto& [w, h] : {std::pair{800.f, 500.f}, {1600.f, 1000.f}, {1280.f, 800.f}}) {
      const auto r = PlacePanel(p, which, w, h, 1., false);
      ASSERT_TRUE(r) << w << "x" << h;
      EXPECT_TRUE(SameRect(*r, def(w, h), 0.f));
      NotePanel(&p, *r, w, h);
    }
  }
}

TEST(PanelLayout, APanelTheUserPlacedStaysInsideTheWindow) {
  // Dragged to the middle of a 1600 x 1000 window, then the window shrinks to 800 x 500.
  PanelPlacement p = Seen({900, 300, 370, 400}, 1600, 1000);
  EXPECT_FALSE(PlacePanel(p, Panel::kControls, 1600, 1000, 1., false));
  const auto r = PlacePanel(p, Panel::kControls, 800, 500, 1., false);
  ASSERT_TRUE(r);
  EXPECT_TRUE(Inside(*r, 800, 500, 0.f));
  EXPECT_FLOAT_EQ(r->w, 370.f);  // its own size: it fits
  EXPECT_FLOAT_EQ(r->h, 400.f);
  EXPECT_FLOAT_EQ(r->x, 430.f);  // moved just inside
  EXPECT_FLOAT_EQ(r->y, 100.f);
  // Growing again, a placed panel that is inside stays where it is (not pulled to the edge).
  NotePanel(&p, *r, 800, 500);
  EXPECT_FALSE(PlacePanel(p, Panel::kControls, 1600, 1000, 1., false));
}

TEST(PanelLayout, ASavedLayoutThatDoesNotFitIsRepairedAtStart) {
  // imgui.ini from a 1600 x 1000 window, the app now 800 x 500 and told the saved size.
  PanelPlacement p;
  p.display_w = 1600, p.display_h = 1000;
  NotePanel(&p, DefaultControlsRect(1600, 1000, 1.), 800, 500);  // the first frame: ImGui's saved rectangle
  EXPECT_FLOAT_EQ(p.display_w, 1600.f);                          // kept for the next frame's comparison
  const auto r = PlacePanel(p, Panel::kControls, 800, 500, 1., false);
  ASSERT_TRUE(r);
  EXPECT_TRUE(SameRect(*r, DefaultControlsRect(800, 500, 1.), 0.f));
  // Without a known size: a rectangle off screen is moved in, one larger than the window laid out anew.
  PanelPlacement off = Seen({700, 100, 300, 300}, 0, 0);
  const auto moved = PlacePanel(off, Panel::kPlots, 800, 500, 1., false);
  ASSERT_TRUE(moved);
  EXPECT_TRUE(Inside(*moved, 800, 500, 0.f));
  EXPECT_FLOAT_EQ(moved->w, 300.f);
  PanelPlacement big = Seen({0, 0, 1500, 400}, 0, 0);
  const auto anew = PlacePanel(big, Panel::kPlots, 800, 500, 1., false);
  ASSERT_TRUE(anew);
  EXPECT_TRUE(SameRect(*anew, DefaultPlotsRect(800, 500, 1.), 0.f));
}

TEST(PanelLayout, AResetRestoresTheDefault) {
  PanelPlacement p = Seen({10, 40, 300, 200}, 1280, 800);
  EXPECT_FALSE(PlacePanel(p, Panel::kPlots, 1280, 800, 1., false));
  const auto r = PlacePanel(p, Panel::kPlots, 1280, 800, 1., true);
  ASSERT_TRUE(r);
  EXPECT_TRUE(SameRect(*r, DefaultPlotsRect(1280, 800, 1.), 0.f));
  // Even before the panel was ever drawn.
  EXPECT_TRUE(PlacePanel(PanelPlacement{}, Panel::kControls, 800, 500, 1., true));
}

TEST(PanelLayout, ClampIntoShrinksThenMoves) {
  const ScreenRect r = ClampInto({-50, 450, 900, 200}, 800, 500);
  EXPECT_FLOAT_EQ(r.x, 0.f);
  EXPECT_FLOAT_EQ(r.w, 800.f);
  EXPECT_FLOAT_EQ(r.y, 300.f);
  EXPECT_FLOAT_EQ(r.h, 200.f);
}

}  // namespace
}  // namespace snakesim

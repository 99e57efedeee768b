// The UI style at a content scale (ui/style.h): sizes and the font scale with it, and a new scale (the window
// moved to a monitor of another DPI, app/window_glfw.cpp) restyles from scratch instead of compounding.
#include <gtest/gtest.h>
#include <imgui.h>

#include "ui/style.h"

namespace snakesim::ui {
namespace {

struct StyleSizes {
  float frame_pad_x, frame_pad_y, item_spacing_x, window_pad_x, scrollbar, rounding, font_px;
  int fonts;
};

StyleSizes SizesNow() {
  const ImGuiStyle& st = ImGui::GetStyle();
  const ImFontAtlas& atlas = *ImGui::GetIO().Fonts;
  return {st.FramePadding.x,
          st.FramePadding.y,
          st.ItemSpacing.x,
          st.WindowPadding.x,
          st.ScrollbarSize,
          st.WindowRounding,
          atlas.ConfigData.Size > 0 ? atlas.ConfigData[0].SizePixels : 0.f,
          atlas.ConfigData.Size};
}

TEST(UiStyle, ANewContentScaleRestylesFromScratch) {
  ImGuiContext* ctx = ImGui::CreateContext();
  SetupStyle(1.f);
  const StyleSizes one = SizesNow();
  SetupStyle(2.f);
  const StyleSizes two = SizesNow();
  // Twice the scale: twice the sizes (ScaleAllSizes floors to whole pixels) and twice the font.
  EXPECT_EQ(two.frame_pad_x, 2.f * one.frame_pad_x);
  EXPECT_EQ(two.frame_pad_y, 2.f * one.frame_pad_y);
  EXPECT_EQ(two.item_spacing_x, 2.f * one.item_spacing_x);
  EXPECT_EQ(two.scrollbar, 2.f * one.scrollbar);
  EXPECT_EQ(two.font_px, 2.f * one.font_px);
  EXPECT_GT(one.font_px, 10.f);
  // To a 1x monitor and back, and again: the same as the first time, one font in the atlas.
  for (int k = 0; k < 2; ++k) {
    SetupStyle(1.f);
    const StyleSizes back = SizesNow();
    EXPECT_EQ(back.frame_pad_x, one.frame_pad_x);
    EXPECT_EQ(back.window_pad_x, one.window_pad_x);
    EXPECT_EQ(back.rounding, one.rounding);
    EXPECT_EQ(back.font_px, one.font_px);
    SetupStyle(2.f);
    const StyleSizes again = SizesNow();
    EXPECT_EQ(again.frame_pad_x, two.frame_pad_x);
    EXPECT_EQ(again.item_spacing_x, two.item_spacing_x);
    EXPECT_EQ(again.scrollbar, two.scrollbar);
    EXPECT_EQ(again.font_px, two.font_px);
    EXPECT_EQ(again.fonts, 1);
  }
  // The atlas builds at the new size (what the window's new font texture is made from).
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  ImGui::GetIO().Fonts->GetTexDataAsAlpha8(&pixels, &w, &h);
  EXPECT_NE(pixels, nullptr);
  EXPECT_GT(w * h, 0);
  ImGui::DestroyContext(ctx);
}

}  // namespace
}  // namespace snakesim::ui

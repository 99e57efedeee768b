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

void ExpectSameSizes(const StyleSizes& a, const StyleSizes& b) {
  EXPECT_EQ(a.frame_pad_x, b.frame_pad_x);
  EXPECT_EQ(a.frame_pad_y, b.frame_pad_y);
  EXPECT_EQ(a.item_spacing_x, b.item_spacing_x);
  EXPECT_EQ(a.window_pad_x, b.window_pad_x);
  EXPECT_EQ(a.scrollbar, b.scrollbar);
  EXPECT_EQ(a.rounding, b.rounding);
  EXPECT_EQ(a.font_px, b.font_px);
  EXPECT_EQ(a.fonts, 1);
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
    ExpectSameSizes(SizesNow(), one);
    SetupStyle(2.f);
    ExpectSameSizes(SizesNow(), two);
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

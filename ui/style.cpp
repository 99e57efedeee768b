#include "ui/style.h"

#include <imgui.h>

#include <filesystem>

#include "io/scenario_file.h"

namespace snakesim::ui {

namespace {
// Latin-1 (ImGui's default) and the symbols the panels use, ascending. Constant: the atlas keeps a pointer.
constexpr ImWchar kGlyphRanges[] = {0x0020, 0x00FF,  // Basic Latin, Latin-1
                                    0x02B0, 0x02FF,  // modifier letters (ʰ ʳ ˣ: figure/markup.h)
                                    0x0300, 0x036F,  // combining marks (the dot of q̇)
                                    0x0370, 0x03FF,  // Greek
                                    0x2010, 0x2044,  // dashes, ‖, …
                                    0x1D2C, 0x1DBF,  // more modifier letters (ᵃ ᵖ ᵗ, ᵢ ᵣ ᵩ)
                                    0x2070, 0x209F,  // super- and subscripts
                                    0x2190, 0x21FF,  // arrows
                                    0x2200, 0x22FF,  // −, ≤, ≥, ≈
                                    0x2C7C, 0x2C7C,  // ⱼ
                                    0};

std::string FindFont() {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  try {
    candidates.push_back(fs::path(AssetsDir()) / "fonts" / "DejaVuSans.ttf");
  } catch (...) {
  }
  candidates.push_back("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
  for (const auto& p : candidates) {
    std::error_code ec;
    if (fs::exists(p, ec)) return p.string();
  }
  return "";
}
}  // namespace

std::string SetupStyle(float scale) {
  ImGuiStyle& st = ImGui::GetStyle();
  st = ImGuiStyle();  // from scratch: ScaleAllSizes multiplies, and a new content scale calls this again
  ImGui::StyleColorsDark();
  st.WindowRounding = 4.f;
  st.FrameRounding = 3.f;
  st.GrabRounding = 3.f;
  st.TabRounding = 3.f;
  st.WindowBorderSize = 1.f;
  st.FramePadding = ImVec2(6.f, 3.f);
  st.ItemSpacing = ImVec2(7.f, 4.f);
  st.WindowPadding = ImVec2(8.f, 6.f);
  ImVec4* c = st.Colors;
  c[ImGuiCol_WindowBg] = ImVec4(0.11f, 0.12f, 0.14f, 0.96f);
  c[ImGuiCol_TitleBg] = ImVec4(0.13f, 0.15f, 0.18f, 1.f);
  c[ImGuiCol_TitleBgActive] = ImVec4(0.16f, 0.22f, 0.30f, 1.f);
  c[ImGuiCol_Header] = ImVec4(0.20f, 0.30f, 0.42f, 0.80f);
  c[ImGuiCol_HeaderHovered] = ImVec4(0.26f, 0.40f, 0.56f, 0.90f);
  c[ImGuiCol_FrameBg] = ImVec4(0.17f, 0.19f, 0.23f, 1.f);
  c[ImGuiCol_Tab] = ImVec4(0.16f, 0.20f, 0.26f, 1.f);
  c[ImGuiCol_TabActive] = ImVec4(0.24f, 0.36f, 0.50f, 1.f);
  st.ScaleAllSizes(scale);

  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  const std::string font = FindFont();
  if (!font.empty()) {
    ImFontConfig cfg;
    cfg.OversampleH = 2;
    if (io.Fonts->AddFontFromFileTTF(font.c_str(), 15.f * scale, &cfg, kGlyphRanges)) return font;
  }
  ImFontConfig cfg;
  cfg.SizePixels = 13.f * scale;
  io.Fonts->AddFontDefault(&cfg);
  return "";
}

}  // namespace snakesim::ui

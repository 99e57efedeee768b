#pragma once
// Look and feel: a dark theme, sizes scaled for HiDPI, and a font with the Greek letters and symbols the
// panels use (θ, φ, τ, ‖ ‖, −, ²).
#include <string>

namespace snakesim::ui {

// Call after ImGui::CreateContext(), and again when the content scale changes (the window moved to another
// monitor): the style and the font atlas are rebuilt from scratch (the renderer must then recreate its font
// texture). scale: the monitor's content scale (1 on a normal screen).
// Returns the font file used ("" for ImGui's built-in font, which lacks the Greek letters).
std::string SetupStyle(float scale);

}  // namespace snakesim::ui

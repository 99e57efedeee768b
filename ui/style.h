#pragma once
// Look and feel: a dark theme, sizes scaled for HiDPI, and a font with the Greek letters and symbols the
// panels use (θ, φ, τ, ‖ ‖, −, ²).
#include <string>

namespace snakesim::ui {

// Call once after ImGui::CreateContext(). scale: the monitor's content scale (1 on a normal screen).
// Returns the font file used ("" for ImGui's built-in font, which lacks the Greek letters).
std::string SetupStyle(float scale);

}  // namespace snakesim::ui

#pragma once
// The markup of axis labels, panel titles and legend entries (figure/figure.h):
//   x_h      x with the subscript h           x_{ref}   a subscript of several characters
//   x^r      x with the superscript r         x_h^r     subscript h and superscript r, stacked (x_hʳ)
//   \_ \^ \{ \} \\   the character itself
// A script applies to the next character (a UTF-8 code point: θ_h, x_θ) or to a {group}. Everything else
// is text as it is, Unicode included (θ, ‖, −). cairo draws scripts in a smaller font on a shifted baseline
// (figure/cairo_figure.cpp); the ImGui widget, which has one font size, shows them as the Unicode sub- and
// superscript characters where Unicode has them (MarkupToUnicode).
#include <functional>
#include <string>
#include <vector>

namespace snakesim::figure {

enum class Script { kNormal, kSub, kSuper };

struct TextRun {
  std::string text;  // UTF-8
  Script script = Script::kNormal;
  bool operator==(const TextRun& o) const { return text == o.text && script == o.script; }
};

// Runs in order; adjacent characters of the same kind are one run. A trailing `_` or `^`, or an unclosed
// group, is kept as text (labels come from code and scenario names, never rejected).
std::vector<TextRun> ParseMarkup(const std::string& markup);

// A run placed for a renderer with font sizes (cairo): x from the label's start, the baseline's shift from
// the label's (down positive), the font size.
struct PlacedRun {
  std::string text;
  double x = 0., shift = 0., size = 0.;
};
constexpr double kScriptSize = 0.7;    // × the font size
constexpr double kSubShift = 0.22;     // × the font size, down
constexpr double kSuperShift = -0.38;  // × the font size (up)
// The runs of `markup` at font size fs, measured by width(text, size); *total: the label's width. A
// subscript and a superscript that follow each other start at the same x (x_h^r: r above h).
std::vector<PlacedRun> LayoutMarkup(const std::string& markup, double fs,
                                    const std::function<double(const std::string&, double)>& width,
                                    double* total = nullptr);

// One line of text for a renderer with one font size: scripts as Unicode sub-/superscript characters
// (x_h^r → xₕʳ, θ_h → θₕ); a script with a character Unicode lacks keeps its markup (v_x → vₓ, but
// e_{θ} → e_θ).
std::string MarkupToUnicode(const std::string& markup);

// Plain text with every markup character escaped, so that it shows as it is (a scenario name in a title).
std::string EscapeMarkup(const std::string& text);

}  // namespace snakesim::figure

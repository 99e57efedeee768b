#include "figure/markup.h"

#include <algorithm>
#include <cstring>
#include <utility>

namespace snakesim::figure {

namespace {

// The length of the UTF-8 code point that starts with byte c.
std::size_t MarkupCodePointLength(unsigned char c) {
  return c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 1;
}

void MarkupAppend(std::vector<TextRun>& runs, const std::string& text, Script script) {
  if (text.empty()) return;
  if (!runs.empty() && runs.back().script == script)
    runs.back().text += text;
  else
    runs.push_back(TextRun{text, script});
}

// Unicode's sub- and superscript forms (U+2070-209F, modifier letters U+02B0-02FF and U+1D2C-1DBF).
constexpr std::pair<const char*, const char*> kSuperscripts[] = {
    {"0", "⁰"}, {"1", "¹"}, {"2", "²"}, {"3", "³"}, {"4", "⁴"}, {"5", "⁵"}, {"6", "⁶"}, {"7", "⁷"},
    {"8", "⁸"}, {"9", "⁹"}, {"+", "⁺"}, {"-", "⁻"}, {"−", "⁻"}, {"=", "⁼"}, {"(", "⁽"}, {")", "⁾"},
    {"a", "ᵃ"}, {"b", "ᵇ"}, {"c", "ᶜ"}, {"d", "ᵈ"}, {"e", "ᵉ"}, {"f", "ᶠ"}, {"g", "ᵍ"}, {"h", "ʰ"},
    {"i", "ⁱ"}, {"j", "ʲ"}, {"k", "ᵏ"}, {"l", "ˡ"}, {"m", "ᵐ"}, {"n", "ⁿ"}, {"o", "ᵒ"}, {"p", "ᵖ"},
    {"r", "ʳ"}, {"s", "ˢ"}, {"t", "ᵗ"}, {"u", "ᵘ"}, {"v", "ᵛ"}, {"w", "ʷ"}, {"x", "ˣ"}, {"y", "ʸ"},
    {"z", "ᶻ"}, {"T", "ᵀ"}, {"*", "*"}};
constexpr std::pair<const char*, const char*> kSubscripts[] = {
    {"0", "₀"}, {"1", "₁"}, {"2", "₂"}, {"3", "₃"}, {"4", "₄"}, {"5", "₅"}, {"6", "₆"}, {"7", "₇"},
    {"8", "₈"}, {"9", "₉"}, {"+", "₊"}, {"-", "₋"}, {"−", "₋"}, {"=", "₌"}, {"(", "₍"}, {")", "₎"},
    {"a", "ₐ"}, {"e", "ₑ"}, {"h", "ₕ"}, {"i", "ᵢ"}, {"j", "ⱼ"}, {"k", "ₖ"}, {"l", "ₗ"}, {"m", "ₘ"},
    {"n", "ₙ"}, {"o", "ₒ"}, {"p", "ₚ"}, {"r", "ᵣ"}, {"s", "ₛ"}, {"t", "ₜ"}, {"u", "ᵤ"}, {"v", "ᵥ"},
    {"x", "ₓ"}, {"β", "ᵦ"}, {"γ", "ᵧ"}, {"ρ", "ᵨ"}, {"φ", "ᵩ"}, {"χ", "ᵪ"}};

// The script form of every code point of `text`, or false if one has none.
template <std::size_t N>
bool MarkupMapScript(const std::string& text, const std::pair<const char*, const char*> (&table)[N],
                     std::string* out) {
  std::string r;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t len = MarkupCodePointLength(static_cast<unsigned char>(text[i]));
    const std::string cp = text.substr(i, len);
    const char* found = nullptr;
    for (const auto& [from, to] : table)
      if (cp == from) found = to;
    if (!found) return false;
    r += found;
    i += len;
  }
  *out = r;
  return true;
}

}  // namespace

std::vector<TextRun> ParseMarkup(const std::string& m) {
  std::vector<TextRun> runs;
  std::size_t i = 0;
  while (i < m.size()) {
    const char c = m[i];
    if (c == '\\' && i + 1 < m.size() && std::strchr("_^{}\\", m[i + 1])) {
      MarkupAppend(runs, std::string(1, m[i + 1]), Script::kNormal);
      i += 2;
      continue;
    }
    if ((c == '_' || c == '^') && i + 1 < m.size()) {
      const Script script = c == '_' ? Script::kSub : Script::kSuper;
      if (m[i + 1] == '{') {
        const std::size_t close = m.find('}', i + 2);
        if (close != std::string::npos) {
          MarkupAppend(runs, m.substr(i + 2, close - i - 2), script);
          i = close + 1;
          continue;
        }
      } else {
        const std::size_t len = MarkupCodePointLength(static_cast<unsigned char>(m[i + 1]));
        MarkupAppend(runs, m.substr(i + 1, len), script);
        i += 1 + len;
        continue;
      }
    }
    const std::size_t len = MarkupCodePointLength(static_cast<unsigned char>(c));
    MarkupAppend(runs, m.substr(i, len), Script::kNormal);
    i += len;
  }
  return runs;
}

std::vector<PlacedRun> LayoutMarkup(const std::string& markup, double fs,
                                    const std::function<double(const std::string&, double)>& width,
                                    double* total) {
  std::vector<PlacedRun> out;
  double pen = 0., script_start = 0., script_end = 0.;
  Script last = Script::kNormal;
  for (const TextRun& r : ParseMarkup(markup)) {
    const bool script = r.script != Script::kNormal;
    const double size = script ? kScriptSize * fs : fs;
    const bool stacked = script && last != Script::kNormal && last != r.script;
    const double at = stacked ? script_start : pen;
    const double w = width(r.text, size);
    const double shift = r.script == Script::kSub     ? kSubShift * fs
                         : r.script == Script::kSuper ? kSuperShift * fs
                                                      : 0.;
    out.push_back(PlacedRun{r.text, at, shift, size});
    if (stacked) {
      script_end = std::max(script_end, at + w);
      pen = script_end;
      last = Script::kNormal;  // a third script follows on, not stacked again
    } else {
      if (script) script_start = at, script_end = at + w;
      pen = at + w;
      last = r.script;
    }
  }
  if (total) *total = pen;
  return out;
}

std::string MarkupToUnicode(const std::string& markup) {
  std::string out;
  for (const TextRun& r : ParseMarkup(markup)) {
    std::string mapped;
    if (r.script == Script::kNormal)
      out += r.text;
    else if (r.script == Script::kSub ? MarkupMapScript(r.text, kSubscripts, &mapped)
                                      : MarkupMapScript(r.text, kSuperscripts, &mapped))
      out += mapped;
    else
      out += (r.script == Script::kSub ? "_" : "^") +
             (MarkupCodePointLength(static_cast<unsigned char>(r.text[0])) == r.text.size()
                  ? r.text
                  : "{" + r.text + "}");
  }
  return out;
}

std::string EscapeMarkup(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (std::strchr("_^{}\\", c) && c != '\0') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace snakesim::figure

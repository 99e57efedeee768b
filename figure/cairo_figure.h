#pragma once
// Figure files drawn with cairo from the figure description (figure/figure.h) that the ImGui plot widget
// draws too: PNG (an image surface), SVG or PDF (vector surfaces: lines stay lines, text stays text-shaped
// glyphs), chosen by the file's extension. The layout is the widget's (figure/axes_layout.h): the same
// ticks, ranges, header row and legend placement; labels are markup (figure/markup.h) typeset with real
// sub- and superscripts (0.7 × the font size on a shifted baseline, a subscript and a superscript that follow
// each other stacked).
#include <string>

#include "figure/figure.h"

namespace snakesim::figure {

enum class FigureFormat { kPng, kSvg, kPdf };

// The format of `path` by its extension (.png, .svg, .pdf, in any case). Throws InputError naming `option`
// (e.g. "--out"), the path and the accepted extensions otherwise.
FigureFormat FigureFormatOf(const std::string& path, const std::string& option);
const char* ToString(FigureFormat f);  // "png", "svg", "pdf"
// "png", "svg" or "pdf"; throws InputError naming `option` and the value otherwise.
FigureFormat ParseFigureFormat(const std::string& text, const std::string& option);

struct FigureSize {
  int width = 1400, height = 1000;  // [px] for PNG, [pt] for SVG and PDF
  double scale = 1.;                // text and line scale (the font is 15 × scale)
};

// The file's bytes.
std::string RenderFigure(const Figure& f, FigureFormat format, const FigureSize& size);
// Renders f in the format of path's extension and writes it atomically (io/atomic_file.h). Throws
// InputError naming the file if it cannot be written, or for an unknown extension.
void WriteFigure(const Figure& f, const std::string& path, const FigureSize& size);

}  // namespace snakesim::figure

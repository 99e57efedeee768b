// The figure module (figure/): the label markup, the legend's placement, and cairo's PNG, SVG and PDF files
// of a trace's figure (real files of each format; an unknown extension refused).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "figure/axes_layout.h"
#include "figure/cairo_figure.h"
#include "figure/markup.h"
#include "figure/trace_figures.h"
#include "io/input_error.h"

namespace snakesim::figure {
namespace {

using S = Script;

TEST(FigureMarkup, SubscriptsSuperscriptsAndGroups) {
  EXPECT_EQ(ParseMarkup("x_h^r"),
            (std::vector<TextRun>{{"x", S::kNormal}, {"h", S::kSub}, {"r", S::kSuper}}));
  EXPECT_EQ(ParseMarkup("θ_h [rad]"),
            (std::vector<TextRun>{{"θ", S::kNormal}, {"h", S::kSub}, {" [rad]", S::kNormal}}));
  EXPECT_EQ(ParseMarkup("x_θ"), (std::vector<TextRun>{{"x", S::kNormal}, {"θ", S::kSub}}));  // a code point
  EXPECT_EQ(ParseMarkup("φ_{10}^r"),
            (std::vector<TextRun>{{"φ", S::kNormal}, {"10", S::kSub}, {"r", S::kSuper}}));
  EXPECT_EQ(ParseMarkup("a\\_b"), (std::vector<TextRun>{{"a_b", S::kNormal}}));
  EXPECT_EQ(ParseMarkup("plain [m]"), (std::vector<TextRun>{{"plain [m]", S::kNormal}}));
  // Never rejected: a trailing script mark or an unclosed group stays text.
  EXPECT_EQ(ParseMarkup("x_"), (std::vector<TextRun>{{"x_", S::kNormal}}));
  EXPECT_EQ(ParseMarkup("x^{r"), (std::vector<TextRun>{{"x^{r", S::kNormal}}));
  EXPECT_TRUE(ParseMarkup("").empty());
}

TEST(FigureMarkup, UnicodeForTheWidget) {
  EXPECT_EQ(MarkupToUnicode("x_h^r"), "xₕʳ");
  EXPECT_EQ(MarkupToUnicode("θ_h^r − θ_h [rad]"), "θₕʳ − θₕ [rad]");
  EXPECT_EQ(MarkupToUnicode("v_x [m/s]"), "vₓ [m/s]");
  EXPECT_EQ(MarkupToUnicode("φ_{10}"), "φ₁₀");
  EXPECT_EQ(MarkupToUnicode("e_θ"), "e_θ");        // no subscript θ in Unicode: the markup stays
  EXPECT_EQ(MarkupToUnicode("x_{qz}"), "x_{qz}");  // no subscript q
  EXPECT_EQ(EscapeMarkup("case1_right_turn"), "case1\\_right\\_turn");
  EXPECT_EQ(MarkupToUnicode(EscapeMarkup("case1_right_turn^2")), "case1_right_turn^2");
}

// Scripts in cairo: smaller, on a shifted baseline, a sub- and a superscript stacked (widths: 0.5 × size
// per character).
TEST(FigureMarkup, LayoutShrinksShiftsAndStacksScripts) {
  auto width = [](const std::string& t, double size) { return 0.5 * size * static_cast<double>(t.size()); };
  double total = 0.;
  const std::vector<PlacedRun> r = LayoutMarkup("x_h^r [m]", 10., width, &total);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0].text, "x");
  EXPECT_DOUBLE_EQ(r[0].size, 10.);
  EXPECT_DOUBLE_EQ(r[0].shift, 0.);
  EXPECT_EQ(r[1].text, "h");
  EXPECT_DOUBLE_EQ(r[1].size, 7.);
  EXPECT_GT(r[1].shift, 0.);  // down
  EXPECT_DOUBLE_EQ(r[1].x, 5.);
  EXPECT_EQ(r[2].text, "r");
  EXPECT_LT(r[2].shift, 0.);         // up
  EXPECT_DOUBLE_EQ(r[2].x, r[1].x);  // stacked above the subscript
  EXPECT_DOUBLE_EQ(r[3].x, 5. + 3.5);
  EXPECT_DOUBLE_EQ(total, 8.5 + 0.5 * 10. * 4);
}

// A cloud of points that fills the top-right quarter of the plot area; the legend goes elsewhere, and with
// three quarters filled, to the empty one.
TEST(FigureLegend, GoesToTheCornerWithoutData) {
  const Mapper m{Range{0., 1., 0., 1.}, Box{0., 0., 400., 300.}};  // y up in data, down on the surface
  std::vector<double> x, y;
  auto fill = [&](double x0, double y0) {
    for (int i = 0; i < 50; ++i)
      for (int j = 0; j < 50; ++j) x.push_back(x0 + 0.5 * i / 49.), y.push_back(y0 + 0.5 * j / 49.);
  };
  fill(0.5, 0.5);  // top right
  const double lw = 100., lh = 60.;
  const std::vector<Box> corners = {{400. - lw, 0., 400., lh},           // top right
                                    {0., 0., lw, lh},                    // top left
                                    {400. - lw, 300. - lh, 400., 300.},  // bottom right
                                    {0., 300. - lh, lw, 300.}};          // bottom left
  std::vector<PointSet> points = {{x.data(), y.data(), static_cast<int>(x.size())}};
  EXPECT_GT(PointsInBox(corners[0], points, m), 100);
  const int first = LeastCoveredBox(corners, points, m);
  EXPECT_NE(first, 0);
  EXPECT_EQ(PointsInBox(corners[first], points, m), 0);
  fill(0., 0.5), fill(0.5, 0.);  // top left and bottom right too: only bottom left is free
  points = {{x.data(), y.data(), static_cast<int>(x.size())}};
  EXPECT_EQ(LeastCoveredBox(corners, points, m), 3);
}

TraceData FigureTestTrace() {
  TraceData d;
  d.columns = {"t", "x_h", "y_h", "theta_1", "xr_h", "yr_h", "thetar_h", "V", "tau_norm"};
  d.rows = 2000;
  for (const std::string& c : d.columns) d.values[c].resize(d.rows);
  for (std::size_t i = 0; i < d.rows; ++i) {
    const double t = 0.01 * i;
    d.values["t"][i] = t, d.values["x_h"][i] = 0.1 * t, d.values["y_h"][i] = 0.05 * std::sin(t);
    d.values["theta_1"][i] = 0.3 * std::sin(t), d.values["xr_h"][i] = 0.1 * t, d.values["yr_h"][i] = 0.;
    d.values["thetar_h"][i] = 0., d.values["V"][i] = std::exp(-t), d.values["tau_norm"][i] = 0.2;
  }
  return d;
}

TEST(FigureCairo, WritesRealPngSvgAndPdf) {
  const TraceData d = FigureTestTrace();
  const Figure f = TraceFigure(d, "case1_right_turn");
  ASSERT_EQ(f.panels.size(), 8u);
  EXPECT_EQ(f.panels[1].series[0].label, "x_h^r");
  const FigureSize size{800, 600, 1.};
  const std::string png = RenderFigure(f, FigureFormat::kPng, size);
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const std::string svg = RenderFigure(f, FigureFormat::kSvg, size);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u) << svg.substr(0, 80);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("width=\"800"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("<path"), std::string::npos);  // the curves are vector paths
  const std::string pdf = RenderFigure(f, FigureFormat::kPdf, size);
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_NE(pdf.find("%%EOF"), std::string::npos);
  // The same figure, so the same text in both vector files: cairo embeds the glyphs it used, and a figure
  // with scripts uses the smaller size too (more distinct glyph renderings than one without).
  const std::string dir = std::string(SNAKESIM_BINARY_DIR) + "/figure_cairo";
  std::filesystem::create_directories(dir);
  WriteFigure(f, dir + "/f.SVG", size);
  EXPECT_TRUE(std::filesystem::file_size(dir + "/f.SVG") > 1000u);
}

TEST(FigureCairo, FormatByExtensionRefusesOthers) {
  EXPECT_EQ(FigureFormatOf("a/b.png", "--out"), FigureFormat::kPng);
  EXPECT_EQ(FigureFormatOf("b.Svg", "--out"), FigureFormat::kSvg);
  EXPECT_EQ(FigureFormatOf("b.pdf", "--out"), FigureFormat::kPdf);
  try {
    FigureFormatOf("out/fig.jpg", "--out");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("out/fig.jpg"), std::string::npos) << m;
    EXPECT_NE(m.find(".png, .svg or .pdf"), std::string::npos) << m;
  }
  EXPECT_THROW(FigureFormatOf("out/fig", "--out"), InputError);
  EXPECT_THROW(ParseFigureFormat("jpeg", "--figure-format"), InputError);
}

}  // namespace
}  // namespace snakesim::figure

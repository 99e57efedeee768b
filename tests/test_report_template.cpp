// The sectioned Markdown template of the reproduction report (batch/report_template.h): how sections,
// inline and block placeholders and left-out blocks fill, and that a broken file is an InputError naming the
// file, the line and the section or key. Also the shipped assets/report/reproduce.md against the generator.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "batch/report_template.h"
#include "batch/reproduce_report.h"
#include "io/assets.h"
#include "io/input_error.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

const TemplateSpec kTmplSpec = {{"doc", {"title", "para", "rows", "maybe"}}, {"row", {"a", "b"}}};

const char* const kTmplText =
    "Documentation: not used. {{anything}} here is ignored.\n"
    "\n"
    "<!-- section: doc -->\n"
    "\n"
    "# {{title}}\n"
    "\n"
    "{{maybe}}\n"
    "\n"
    "| a | b |\n"
    "|---|---|\n"
    "{{rows}}\n"
    "\n"
    "{{para}}\n"
    "\n"
    "<!-- section: row -->\n"
    "| {{a}} |{{b}} |\n"
    "<!-- note: case1 -->\n"
    "A note.\r\n"
    "\r\n"
    "Its second paragraph.\r\n";

// The error message of parsing text, "" if it parses.
std::string TmplError(const std::string& text, const TemplateSpec& spec = kTmplSpec) {
  try {
    ReportTemplate::Parse(text, "t.md", spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ReportTemplate, FillsInlineAndBlockPlaceholdersAndClosesUpLeftOutBlocks) {
  const ReportTemplate t = ReportTemplate::Parse(kTmplText, "t.md", kTmplSpec);
  EXPECT_EQ(t.path(), "t.md");
  const std::string r1 = t.Fill("row", TemplateValues().text("a", "1").text("b", " x"));
  EXPECT_EQ(r1, "| 1 | x |");
  // Every block present: a paragraph of two lines, two rows.
  EXPECT_EQ(t.Fill("doc", TemplateValues()
                              .text("title", "T")
                              .text("maybe", "M1\nM2")
                              .rows("rows", {r1, "| 2 | y |"})
                              .text("para", "P")),
            "# T\n\nM1\nM2\n\n| a | b |\n|---|---|\n| 1 | x |\n| 2 | y |\n\nP");
  // No rows: the rows line goes, the blank line after the table stays; an empty paragraph is an empty line.
  EXPECT_EQ(
      t.Fill("doc", TemplateValues().text("title", "T").text("maybe", "").rows("rows", {}).text("para", "P")),
      "# T\n\n\n\n| a | b |\n|---|---|\n\nP");
  // Left out: a block takes the blank line after it along; at the end, the text ends at its last line.
  EXPECT_EQ(t.Fill("doc", TemplateValues().text("title", "T").rows("rows", {"r"})),
            "# T\n\n| a | b |\n|---|---|\nr");
  EXPECT_EQ(t.Fill("doc", TemplateValues().text("para", "P")), "# \n\n| a | b |\n|---|---|\nP");
  // A value is not read as a template.
  EXPECT_EQ(t.Fill("row", TemplateValues().text("a", "{{b}}")), "| {{b}} | |");
  // Notes: verbatim, CR LF line ends read as LF, blank lines at the ends dropped.
  EXPECT_EQ(t.Note("case1"), "A note.\n\nIts second paragraph.");
  EXPECT_EQ(t.Note("case2"), "");
  EXPECT_EQ(t.NoteNames(), std::vector<std::string>{"case1"});
  EXPECT_THROW(t.Fill("nonesuch"), std::logic_error);
}

TEST(ReportTemplate, ABrokenTemplateNamesTheFileTheLineAndTheKey) {
  const std::string ok = kTmplText;
  EXPECT_EQ(TmplError(ok), "");
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = ok;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  EXPECT_EQ(
      TmplError(with("{{para}}", "{{paragraph}}")),
      "t.md:13: section 'doc': unknown placeholder {{paragraph}} (known here: maybe, para, rows, title)");
  // A key of another section is unknown here too.
  EXPECT_EQ(TmplError(with("| {{a}} |", "| {{title}} |")),
            "t.md:16: section 'row': unknown placeholder {{title}} (known here: a, b)");
  EXPECT_EQ(TmplError(with("<!-- section: row -->\n| {{a}} |{{b}} |\n", "")), "t.md: missing section 'row'");
  EXPECT_EQ(TmplError(with("<!-- section: row -->", "<!-- section: rows -->")),
            "t.md:15: unknown section 'rows' (known: doc, row)");
  EXPECT_EQ(TmplError(with("<!-- note: case1 -->", "<!-- section: doc -->")),
            "t.md:17: section 'doc' appears twice");
  EXPECT_EQ(
      TmplError(with("<!-- note: case1 -->", "<!-- section row -->")),
      "t.md:17: section 'row': malformed marker \"<!-- section row -->\" (a marker line is <!-- section: "
      "NAME --> or <!-- note: NAME -->)");
  EXPECT_EQ(TmplError(with("# {{title}}", "# {{title}")),
            "t.md:5: section 'doc': unclosed \"{{\" (a placeholder is {{key}})");
  EXPECT_EQ(TmplError(with("# {{title}}", "# {{ti tle}}")),
            "t.md:5: section 'doc': malformed placeholder \"{{ti tle}}\" (a key is letters, digits and '_')");
  EXPECT_EQ(TmplError(with("A note.", "A {{a}} note.")),
            "t.md:18: note 'case1': a note holds no placeholders, found {{a}}");
  EXPECT_EQ(TmplError(ok + "<!-- note: case1 -->\nagain\n"), "t.md:21: note 'case1' appears twice");
  try {
    ReportTemplate::Load("/nonexistent/reproduce.md", kTmplSpec);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/reproduce.md: cannot read the report template");
  }
}

TEST(ReportTemplate, TheShippedReproduceTemplateMeetsTheGenerator) {
  const std::string path = ReproduceTemplatePath();
  EXPECT_EQ(std::filesystem::path(path), std::filesystem::path(AssetsDir()) / "report" / "reproduce.md");
  const ReportTemplate t = LoadReproduceTemplate(path);
  // Every note is for a paper scenario (a misspelt name would silently drop the note).
  const std::vector<std::string> notes = t.NoteNames();
  EXPECT_GE(notes.size(), 10u);
  for (const std::string& name : notes)
    EXPECT_TRUE(std::filesystem::is_regular_file(std::filesystem::path(AssetsDir()) / "scenarios" / "paper" /
                                                 (name + ".json")))
        << "note '" << name << "' in " << path << " names no paper scenario";
  // A copy with one placeholder misspelt fails to load, naming the copy and the placeholder.
  std::string text = test::Slurp(path);
  const size_t at = text.find("{{fig3_max_diff_joint1}}");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 24, "{{fig3_max_diff_joint_1}}");
  try {
    ReportTemplate::Parse(text, "copy.md", ReproduceTemplateSpec());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("copy.md:", 0), 0u) << m;
    EXPECT_NE(m.find("section 'report': unknown placeholder {{fig3_max_diff_joint_1}}"), std::string::npos)
        << m;
  }
}

}  // namespace
}  // namespace snakesim

// The F1 overlay's bindings (session/keys.h) and the list in docs/window.md are the same, and the pictures
// of the app there (docs/img/) exist and stay small.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "session/keys.h"

namespace snakesim::ui {
namespace {

std::string WindowPageSection(const std::string& heading) {
  std::ifstream in(std::string(SNAKESIM_SOURCE_DIR) + "/docs/window.md");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  const std::size_t a = s.find("\n" + heading + "\n");
  if (a == std::string::npos) return "";
  const std::size_t b = s.find("\n## ", a + heading.size() + 1);
  return s.substr(a, b == std::string::npos ? std::string::npos : b - a);
}

TEST(UiHelp, TheReadmeListsEveryBindingOfTheF1Overlay) {
  const std::string section = WindowPageSection("## Keys and mouse");
  ASSERT_FALSE(section.empty()) << "docs/window.md has no '## Keys and mouse'";
  int rows = 0;
  for (const key::Binding& b : key::kBindings) {
    const std::string row = std::string("| ") + b.keys + " | " + b.action + " |";
    EXPECT_NE(section.find(row), std::string::npos) << "docs/window.md lacks the row: " << row;
    ++rows;
  }
  // And nothing the overlay does not list: the table has exactly these rows.
  const std::regex table_row(R"(\n\| [^|]+ \| [^|]+ \|)");
  const auto n =
      std::distance(std::sregex_iterator(section.begin(), section.end(), table_row), std::sregex_iterator());
  EXPECT_EQ(n, rows + 2);  // + the header and the --- rows
}

TEST(UiHelp, TheWindowPagesPicturesExistAndAreSmall) {
  const std::string section = WindowPageSection("## Pictures");
  const std::regex picture(R"(\]\((img/[^)]+\.png)\))");
  int n = 0;
  for (auto it = std::sregex_iterator(section.begin(), section.end(), picture); it != std::sregex_iterator();
       ++it, ++n) {
    const std::filesystem::path p = std::filesystem::path(SNAKESIM_SOURCE_DIR) / "docs" / (*it)[1].str();
    ASSERT_TRUE(std::filesystem::exists(p)) << p << " (bash scripts/readme_pictures.sh makes it)";
    EXPECT_LT(std::filesystem::file_size(p), 300u * 1024u) << p;
  }
  EXPECT_GE(n, 3);
}

}  // namespace
}  // namespace snakesim::ui

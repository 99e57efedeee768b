// The F1 overlay's bindings (ui/keys.h) and the README's list are the same, and the README's pictures of
// the app exist and stay small.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "session/keys.h"

namespace snakesim::ui {
namespace {

std::string ReadmeSection(const std::string& heading) {
  std::ifstream in(std::string(SNAKESIM_SOURCE_DIR) + "/README.md");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  const std::size_t a = s.find("\n" + heading + "\n");
  if (a == std::string::npos) return "";
  const std::size_t b = s.find("\n## ", a + heading.size() + 1);
  return s.substr(a, b == std::string::npos ? std::string::npos : b - a);
}

TEST(UiHelp, TheReadmeListsEveryBindingOfTheF1Overlay) {
  const std::string section = ReadmeSection("## The interactive simulator");
  ASSERT_FALSE(section.empty()) << "README.md has no '## The interactive simulator'";
  int rows = 0;
  for (const key::Binding& b : key::kBindings) {
    const std::string row = std::string("| ") + b.keys + " | " + b.action + " |";
    EXPECT_NE(section.find(row), std::string::npos) << "README.md lacks the row: " << row;
    ++rows;
  }
  // And nothing the overlay does not list: the table has exactly these rows.
  const std::regex table_row(R"(\n\| [^|]+ \| [^|]+ \|)");
  const auto n =
      std::distance(std::sregex_iterator(section.begin(), section.end(), table_row), std::sregex_iterator());
  EXPECT_EQ(n, rows + 2);  // + the header and the --- rows
}

TEST(UiHelp, TheReadmesPicturesExistAndAreSmall) {
  const std::string section = ReadmeSection("## The interactive simulator");
  const std::regex picture(R"(\]\((screenshots/readme/[^)]+\.png)\))");
  int n = 0;
  for (auto it = std::sregex_iterator(section.begin(), section.end(), picture); it != std::sregex_iterator();
       ++it, ++n) {
    const std::filesystem::path p = std::filesystem::path(SNAKESIM_SOURCE_DIR) / (*it)[1].str();
    ASSERT_TRUE(std::filesystem::exists(p)) << p << " (bash scripts/readme_pictures.sh makes it)";
    EXPECT_LT(std::filesystem::file_size(p), 300u * 1024u) << p;
  }
  EXPECT_GE(n, 3);
}

}  // namespace
}  // namespace snakesim::ui

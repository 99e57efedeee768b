#pragma once
// A Markdown file of named sections with {{key}} placeholders: the format of the reproduction report's
// prose, assets/report/reproduce.md (batch/reproduce_report.h), so that a researcher revises the text
// without touching C++:
//
//   <!-- section: NAME -->   starts section NAME; it runs up to the next marker line or the end of the file
//   <!-- note: NAME -->      the same for a note: free text, no placeholders, looked up by NAME
//   {{key}}                  replaced by the generator's text for key (letters, digits and '_')
//
// A marker is a whole line. Text before the first marker is the file's documentation and is not used.
// A section's text is its lines without the blank lines at its start and end; it is used verbatim (leading
// spaces included), and a filled section ends at its last non-blank line (the generator joins sections).
// A line that holds only {{key}} is a block: it becomes the key's lines, which may be several (a
// paragraph, a table's rows) or none (a table without rows). A block that the generator leaves out (an
// optional paragraph: Fill's values do not set it) takes its line and the blank line after it along, so
// that the text around it closes up. An inline {{key}} left out is replaced by nothing.
//
// Loading checks the file against a spec of the sections the generator fills and the keys each may hold: a
// missing file, a missing, repeated or unknown section, an unknown key, a placeholder in a note or an
// unclosed "{{" is an InputError naming the file, the line and the section or key.
#include <map>
#include <set>
#include <string>
#include <vector>

namespace snakesim {

// Section name → the keys it may hold.
using TemplateSpec = std::map<std::string, std::set<std::string>>;

// The generator's text for a section's keys; a key not set is left out.
struct TemplateValues {
  std::map<std::string, std::vector<std::string>> lines;  // key → its lines (none: an empty list)

  TemplateValues& text(const std::string& key, const std::string& text);               // split at '\n'
  TemplateValues& rows(const std::string& key, const std::vector<std::string>& rows);  // may be empty
};

class ReportTemplate {
 public:
  // The file at path; InputError if it cannot be read or does not meet spec.
  static ReportTemplate Load(const std::string& path, const TemplateSpec& spec);
  // The same from text (path names it in messages).
  static ReportTemplate Parse(const std::string& text, const std::string& path, const TemplateSpec& spec);

  // Section `name` (one of the spec's) with its placeholders replaced; no trailing newline.
  std::string Fill(const std::string& name, const TemplateValues& values = {}) const;
  // The note NAME ("" if the file has none).
  std::string Note(const std::string& name) const;
  std::vector<std::string> NoteNames() const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::map<std::string, std::vector<std::string>> sections_, notes_;  // name → lines
};

}  // namespace snakesim

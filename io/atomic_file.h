#pragma once
// Files written atomically: the content goes to a temporary file next to the target, which is renamed over
// the target once complete, so an interrupted run never leaves a truncated output.
#include <cstdio>
#include <string>

namespace snakesim {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);  // throws InputError if it cannot be created
  ~AtomicFile();                          // not committed: the temporary file is removed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* get() { return f_; }
  void write(const std::string& s);
  void commit();  // flush, close, rename over the target
  const std::string& path() const { return path_; }

 private:
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
};

void WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace snakesim

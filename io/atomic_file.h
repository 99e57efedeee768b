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
  int slot_ = -1;  // RegisterTemporary
};

void WriteFileAtomically(const std::string& path, const std::string& content);

// The temporary files being written right now (AtomicFile's and trace.h5's `*.tmp.<pid>`, the output
// locks): registered while they exist, so that an interrupted process can remove them. Thread-safe.
// RegisterTemporary returns a slot for UnregisterTemporary (-1 when the table is full: the file is then
// only removed by its owner).
int RegisterTemporary(const std::string& path);
void UnregisterTemporary(int slot);
// Installs handlers for SIGINT and SIGTERM that remove every registered temporary file, print
//   snakesim: interrupted (SIGINT): removed 2 unfinished file(s) (out/trace.csv.tmp.123, …); complete files
//   were kept
// on stderr and exit 130 (SIGINT) or 143 (SIGTERM), as a shell reports a process killed by them.
void InstallInterruptCleanup();

// An output directory that one snakesim process writes at a time: creates DIR (and its parents), refuses
// an empty name or a path that is not a writable directory, and takes DIR/.snakesim.lock (flock; it holds
// the owner's pid). A second process asking for the same directory fails at once:
//   out/c1: another snakesim (pid 4242) is writing into this directory; wait for it or choose another --out
// The lock file is removed when the OutputLock is destroyed (and by the interrupt cleanup). Throws
// InputError naming `option` (e.g. "--out") and the directory.
class OutputLock {
 public:
  OutputLock(const std::string& dir, const std::string& option);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
  int slot_ = -1;
};

// The checks of OutputLock without the lock (for outputs such as `plot --out FILE`'s directory): creates
// dir, throws InputError naming option when dir is empty, not a directory or not writable.
void PrepareOutputDir(const std::string& dir, const std::string& option);

}  // namespace snakesim

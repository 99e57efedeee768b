#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <mutex>

#include "io/json_reader.h"

namespace snakesim {

namespace {

// The registry of temporary files: fixed slots of heap copies of their paths. The signal handler only
// reads the pointers and calls unlink/write/_exit (async-signal-safe).
constexpr int kSlots = 1024;
std::atomic<char*> g_temporary[kSlots];
std::mutex g_slot_mutex;  // serialises registration (not the handler)

void WriteStderr(const char* s) {
  for (size_t n = std::strlen(s); n > 0;) {
    const ssize_t w = ::write(2, s, n);
    if (w <= 0) return;
    s += w, n -= static_cast<size_t>(w);
  }
}

extern "C" void OnInterrupt(int sig) {
  WriteStderr(sig == SIGINT ? "\nsnakesim: interrupted (SIGINT): " : "\nsnakesim: terminated (SIGTERM): ");
  int removed = 0;
  for (int k = 0; k < kSlots; ++k) {
    char* p = g_temporary[k].exchange(nullptr);
    if (!p) continue;
    const bool lock = std::strstr(p, "/.snakesim.lock") != nullptr;
    if (::unlink(p) == 0 && !lock) {
      WriteStderr(removed == 0 ? "removed the unfinished " : ", ");
      WriteStderr(p);
      ++removed;
    }
  }
  WriteStderr(removed ? "; " : "no unfinished file to remove; ");
  WriteStderr("the files that were complete are kept\n");
  ::_exit(128 + sig);
}

bool Writable(const std::string& dir) { return ::access(dir.c_str(), W_OK | X_OK) == 0; }

}  // namespace

int RegisterTemporary(const std::string& path) {
  std::lock_guard<std::mutex> lock(g_slot_mutex);
  for (int k = 0; k < kSlots; ++k) {
    if (g_temporary[k].load() != nullptr) continue;
    char* copy = new char[path.size() + 1];
    std::memcpy(copy, path.c_str(), path.size() + 1);
    g_temporary[k].store(copy);
    return k;
  }
  return -1;
}

void UnregisterTemporary(int slot) {
  if (slot < 0 || slot >= kSlots) return;
  delete[] g_temporary[slot].exchange(nullptr);
}

void InstallInterruptCleanup() {
  struct sigaction sa = {};
  sa.sa_handler = OnInterrupt;
  sigemptyset(&sa.sa_mask);
  sigaddset(&sa.sa_mask, SIGINT);
  sigaddset(&sa.sa_mask, SIGTERM);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  tmp_ = path_ + ".tmp." + std::to_string(::getpid());
  slot_ = RegisterTemporary(tmp_);
  f_ = std::fopen(tmp_.c_str(), "wb");
  if (!f_) {
    const int e = errno;
    UnregisterTemporary(slot_);
    throw InputError(path_ + ": cannot write (" + std::strerror(e) + ")");
  }
}

AtomicFile::~AtomicFile() {
  if (f_) {
    std::fclose(f_);
    std::remove(tmp_.c_str());
  }
  UnregisterTemporary(slot_);
}

void AtomicFile::write(const std::string& s) { std::fwrite(s.data(), 1, s.size(), f_); }

void AtomicFile::commit() {
  const bool ok = !std::ferror(f_) && std::fflush(f_) == 0 && ::fsync(::fileno(f_)) == 0;
  const int e = errno;
  std::fclose(f_);
  f_ = nullptr;
  if (!ok || std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const int e2 = ok ? errno : e;
    std::remove(tmp_.c_str());
    UnregisterTemporary(slot_);
    slot_ = -1;
    throw InputError(path_ + ": write failed (" + std::strerror(e2) + ")");
  }
  UnregisterTemporary(slot_);
  slot_ = -1;
}

void WriteFileAtomically(const std::string& path, const std::string& content) {
  AtomicFile f(path);
  f.write(content);
  f.commit();
}

void PrepareOutputDir(const std::string& dir, const std::string& option) {
  namespace fs = std::filesystem;
  if (dir.empty()) throw InputError(option + " '': empty output directory name");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(option + " " + dir + ": exists and is not a directory");
  fs::create_directories(dir, ec);
  if (ec) throw InputError(option + " " + dir + ": cannot create the directory (" + ec.message() + ")");
  if (!Writable(dir)) throw InputError(option + " " + dir + ": the directory is not writable");
}

OutputLock::OutputLock(const std::string& dir, const std::string& option) {
  PrepareOutputDir(dir, option);
  path_ = (std::filesystem::path(dir) / ".snakesim.lock").string();
  for (int attempt = 0; attempt < 20; ++attempt) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
      throw InputError(option + " " + dir + ": cannot create " + path_ + " (" + std::strerror(errno) + ")");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      char buf[32] = {};
      const ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
      ::close(fd_);
      fd_ = -1;
      const std::string pid = n > 0 ? std::string(buf, static_cast<size_t>(n)) : std::string("unknown");
      throw InputError(dir + ": another snakesim (pid " + pid.substr(0, pid.find_first_of("\n ")) +
                       ") is writing into this directory; wait for it or choose another " + option);
    }
    // The holder before us may have removed the file after we opened it: then ours is not the one in
    // the directory, and we try again.
    struct stat a, b;
    if (::fstat(fd_, &a) == 0 && ::stat(path_.c_str(), &b) == 0 && a.st_ino == b.st_ino &&
        a.st_dev == b.st_dev) {
      const std::string pid = std::to_string(::getpid()) + "\n";
      if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
        // the lock holds anyway; the pid is only for the message of the other process
      }
      slot_ = RegisterTemporary(path_);
      return;
    }
    ::close(fd_);
    fd_ = -1;
  }
  throw InputError(dir + ": cannot take the lock " + path_ + " (it keeps being replaced)");
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  UnregisterTemporary(slot_);
  ::unlink(path_.c_str());  // still holding the lock: a process waiting on the old file retries
  ::close(fd_);
}

}  // namespace snakesim

#include "session/record.h"

#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace snakesim {

namespace fs = std::filesystem;

namespace {

std::atomic<int> g_records{0};  // records made by this process: part of each folder's name

// Removes record-PID-* folders whose process is gone (a crashed session's).
void RemoveStale(const fs::path& root) {
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(root, ec)) {
    const std::string name = e.path().filename().string();
    int pid = 0, k = 0;
    if (std::sscanf(name.c_str(), "record-%d-%d", &pid, &k) != 2 || pid <= 0) continue;
    if (pid == getpid() || kill(pid, 0) == 0 || errno == EPERM) continue;
    fs::remove_all(e.path(), ec);
  }
}

}  // namespace

std::string DefaultRecordRoot() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && xdg[0] == '/') return (fs::path(xdg) / "snakesim").string();
  const char* home = std::getenv("HOME");
  if (home && *home) return (fs::path(home) / ".cache" / "snakesim").string();
  return "";
}

Record::Record(int width, std::string root, double cap_bytes)
    : width_(width), root_(std::move(root)), cap_(cap_bytes), buf_(static_cast<std::size_t>(width) + 1) {
  if (root_.empty()) root_ = DefaultRecordRoot();
  if (root_.empty()) {
    error_ = "no folder for the record: set XDG_CACHE_HOME or HOME";
    return;
  }
  std::error_code ec;
  fs::create_directories(root_, ec);
  if (!ec) RemoveStale(root_);
  dir_ = (fs::path(root_) / fmt::format("record-{}-{}", getpid(), g_records++)).string();
  fs::create_directories(dir_, ec);
  if (ec) error_ = fmt::format("{}: cannot create the record's folder ({})", dir_, ec.message());
}

Record::~Record() {
  if (out_) std::fclose(out_);
  if (in_) std::fclose(in_);
  std::error_code ec;
  if (!dir_.empty()) fs::remove_all(dir_, ec);
}

std::string Record::segment_path(long segment) const {
  return (fs::path(dir_) / fmt::format("seg-{:06d}.bin", segment)).string();
}

std::FILE* Record::open_segment(long segment, const char* mode) const {
  return std::fopen(segment_path(segment).c_str(), mode);
}

double Record::bytes() const {
  const long kept = rows_ - first_;
  return static_cast<double>(kept) * static_cast<double>(sizeof(double) * buf_.size());
}

void Record::set_cap_bytes(double cap) {
  cap_ = cap;
  enforce_cap();
}

void Record::append(long step, const double* values) {
  if (!ok()) return;
  const long segment = rows_ / kSegmentRows;
  if (segment != out_segment_) {
    if (out_) std::fclose(out_);
    out_ = open_segment(segment, "ab");
    out_segment_ = segment;
    if (!out_) {
      error_ = fmt::format("{}: cannot write the record ({})", segment_path(segment), std::strerror(errno));
      return;
    }
  }
  buf_[0] = static_cast<double>(step);
  std::memcpy(buf_.data() + 1, values, sizeof(double) * static_cast<std::size_t>(width_));
  if (std::fwrite(buf_.data(), sizeof(double), buf_.size(), out_) != buf_.size()) {
    error_ = fmt::format("{}: cannot write the record ({})", segment_path(segment), std::strerror(errno));
    return;
  }
  ++rows_;
  if (rows_ % kSegmentRows == 0) enforce_cap();
}

bool Record::read(long k, long* step, double* values) const {
  if (k < first_ || k >= rows_ || dir_.empty()) return false;
  const long segment = k / kSegmentRows;
  if (segment == out_segment_ && out_) std::fflush(out_);
  if (segment != in_segment_ || !in_) {
    if (in_) std::fclose(in_);
    in_ = open_segment(segment, "rb");
    in_segment_ = segment;
    if (!in_) return false;
  }
  const long offset = (k % kSegmentRows) * static_cast<long>(sizeof(double) * buf_.size());
  if (std::fseek(in_, offset, SEEK_SET) != 0 || std::fread(buf_.data(), sizeof(double), buf_.size(), in_) != buf_.size()) {
    std::clearerr(in_);
    return false;
  }
  if (step) *step = static_cast<long>(buf_[0]);
  std::memcpy(values, buf_.data() + 1, sizeof(double) * static_cast<std::size_t>(width_));
  return true;
}

void Record::truncate(long k) {
  if (k >= rows_) return;
  if (k < first_) k = first_;
  if (out_) std::fclose(out_);
  out_ = nullptr;
  out_segment_ = -1;
  if (in_) std::fclose(in_);
  in_ = nullptr;
  in_segment_ = -1;
  std::error_code ec;
  const long keep_segment = k / kSegmentRows;
  for (long s = keep_segment + 1; s <= (rows_ - 1) / kSegmentRows; ++s) fs::remove(segment_path(s), ec);
  const auto size = static_cast<std::uintmax_t>((k % kSegmentRows) * static_cast<long>(sizeof(double) * buf_.size()));
  if (k % kSegmentRows == 0)
    fs::remove(segment_path(keep_segment), ec);
  else
    fs::resize_file(segment_path(keep_segment), size, ec);
  rows_ = k;
}

void Record::clear(int width) {
  truncate(first_);
  for (long s = 0; s <= first_ / kSegmentRows; ++s) {
    std::error_code ec;
    fs::remove(segment_path(s), ec);
  }
  width_ = width;
  buf_.assign(static_cast<std::size_t>(width) + 1, 0.);
  rows_ = first_ = 0;
}

void Record::enforce_cap() {
  if (cap_ <= 0.) return;
  const double segment_bytes = static_cast<double>(kSegmentRows) * static_cast<double>(sizeof(double) * buf_.size());
  // Whole segments only, and never the one being written.
  while (bytes() > cap_ && first_ + kSegmentRows <= (rows_ / kSegmentRows) * kSegmentRows &&
         bytes() - segment_bytes >= 0.) {
    const long segment = first_ / kSegmentRows;
    if (in_segment_ == segment && in_) {
      std::fclose(in_);
      in_ = nullptr;
      in_segment_ = -1;
    }
    std::error_code ec;
    fs::remove(segment_path(segment), ec);
    first_ = (segment + 1) * kSegmentRows;
  }
}

}  // namespace snakesim

#pragma once
// The session's record on disk: rows of numbers (the trace row of a control step, TraceWidth(n) doubles,
// preceded by that step's number), appended as the run goes, read back at random by the timeline, the
// plots and the export. It lives in visible files, never an unlinked temporary:
//   $XDG_CACHE_HOME/snakesim/record-PID-K/seg-000000.bin …   (~/.cache/snakesim when XDG_CACHE_HOME is
//   not an absolute path, as the XDG base directory specification asks)
// in segments of kSegmentRows rows, so that a cap on its size drops whole segments, oldest first: row k
// then stays row k (first_row() says where the record starts now). The folder is removed with the record;
// a folder left by a process that no longer runs (a crash) is removed by the next record's start.
#include <cstdio>
#include <string>
#include <vector>

namespace snakesim {

// The folder records go in, absolute ($XDG_CACHE_HOME/snakesim or ~/.cache/snakesim); "" if neither says.
std::string DefaultRecordRoot();

class Record {
 public:
  static constexpr long kSegmentRows = 8192;
  // width: numbers per row besides the step. root "" = DefaultRecordRoot(); cap_bytes ≤ 0: no cap.
  Record(int width, std::string root, double cap_bytes);
  ~Record();
  Record(const Record&) = delete;
  Record& operator=(const Record&) = delete;

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }  // why rows cannot be written (then they are not)
  const std::string& dir() const { return dir_; }
  int width() const { return width_; }

  long rows() const { return rows_; }             // rows appended since the start (or the last clear)
  long first_row() const { return first_; }       // the oldest row still kept
  double bytes() const;                           // on disk now
  double cap_bytes() const { return cap_; }       // ≤ 0: none
  void set_cap_bytes(double cap);                 // applied at once (oldest segments dropped)
  long dropped_rows() const { return first_; }    // rows dropped by the cap

  void append(long step, const double* values);
  // Row k (first_row() ≤ k < rows()): its step and values; false if out of range or unreadable.
  bool read(long k, long* step, double* values) const;
  // Keeps rows [0, k) (k ≥ first_row(); a resume drops the future).
  void truncate(long k);
  // Back to no rows, the width may change (a rebuild with another n).
  void clear(int width);

 private:
  std::string segment_path(long segment) const;
  std::FILE* open_segment(long segment, const char* mode) const;
  void enforce_cap();

  int width_;
  std::string root_, dir_, error_;
  double cap_;
  long rows_ = 0, first_ = 0;
  std::FILE* out_ = nullptr;  // the segment being appended to
  long out_segment_ = -1;
  mutable std::FILE* in_ = nullptr;  // the segment last read
  mutable long in_segment_ = -1;
  mutable std::vector<double> buf_;
};

}  // namespace snakesim

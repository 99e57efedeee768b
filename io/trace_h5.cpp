#include "io/trace_h5.h"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "io/atomic_file.h"
#include "io/json_reader.h"
#include "io/version.h"

namespace snakesim {

namespace {

constexpr hsize_t kChunkRows = 4096;  // rows per chunk (32 KB per column), also the write block
// zlib level, 0: no compression. A 100 s case1_right_turn_truth run (n = 10, 100000 rows), `snakesim run …
// --trace-format h5` against `--trace none`, user + sys CPU seconds (/usr/bin/time, load average ~8 on 2
// cores): with shuffle + deflate 1 the trace is 25.5 MB and the run takes 2.61 s against 1.49 s without a
// trace (1.75x); uncompressed it is 66.6 MB (trace.csv: 142 MB) and takes 1.24 s against 1.05 s (1.18x; wall
// 2.71 / 2.14 s). The target is <= 1.3x, so the datasets are stored uncompressed (still chunked:
// `h5repack -f GZIP=6` compresses a file afterwards).
constexpr unsigned kDeflateLevel = 0;

// HDF5 prints its error stack to stderr by default; snakesim reports errors itself.
void QuietHdf5() {
  static const bool once = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)once;
}

bool StartsWith(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

void StringAttribute(hid_t obj, const char* name, const std::string& value, const std::string& path) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, std::max<size_t>(1, value.size()));
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t rc = a < 0 ? -1 : H5Awrite(a, type, value.empty() ? "" : value.data());
  if (a >= 0) H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
  if (rc < 0) throw InputError(path + ": cannot write the HDF5 attribute '" + name + "'");
}

template <typename T>
void NumberAttribute(hid_t obj, const char* name, T value, hid_t type, const std::string& path) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t rc = a < 0 ? -1 : H5Awrite(a, type, &value);
  if (a >= 0) H5Aclose(a);
  H5Sclose(space);
  if (rc < 0) throw InputError(path + ": cannot write the HDF5 attribute '" + name + "'");
}

class H5TraceWriter final : public TraceWriter {
 public:
  H5TraceWriter(const std::string& path, const TraceMeta& meta)
      : TraceWriter(path), meta_(meta), columns_(TraceColumns(meta.n)) {
    QuietHdf5();
    tmp_ = path + ".tmp." + std::to_string(::getpid());
    slot_ = RegisterTemporary(tmp_);
    const hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
    // Datasets listed in creation order (trace.csv's), not by name, where the reader asks for it.
    H5Pset_link_creation_order(fcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
    // The root group's attributes in dense storage: the scenario JSON may be longer than the 64 KB of an
    // attribute in the object header. Both need the HDF5 1.8 file format (read by h5py and MATLAB R2011+).
    H5Pset_attr_phase_change(fcpl, 0, 0);
    const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_V18);
    file_ = H5Fcreate(tmp_.c_str(), H5F_ACC_TRUNC, fcpl, fapl);
    H5Pclose(fapl);
    H5Pclose(fcpl);
    if (file_ < 0) {
      UnregisterTemporary(slot_);
      throw InputError(path + ": cannot write (" + std::strerror(errno) + ")");
    }
    try {
      const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
      H5Pset_chunk(dcpl, 1, &kChunkRows);
      if (kDeflateLevel > 0) {
        H5Pset_shuffle(dcpl);
        H5Pset_deflate(dcpl, kDeflateLevel);
      }
      const hsize_t zero = 0, unlimited = H5S_UNLIMITED;
      const hid_t space = H5Screate_simple(1, &zero, &unlimited);
      for (const std::string& c : columns_) {
        const hid_t d = H5Dcreate2(file_, c.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
        if (d < 0) break;
        datasets_.push_back(d);
        StringAttribute(d, "units", TraceUnit(c), path);
      }
      H5Sclose(space);
      H5Pclose(dcpl);
      if (datasets_.size() != columns_.size()) throw InputError(path + ": cannot create the HDF5 datasets");
    } catch (...) {
      close();
      std::remove(tmp_.c_str());
      UnregisterTemporary(slot_);
      throw;
    }
    buffer_.resize(columns_.size());
    for (auto& b : buffer_) b.reserve(kChunkRows);
  }

  ~H5TraceWriter() override {
    if (file_ >= 0) {
      close();
      std::remove(tmp_.c_str());
    }
    UnregisterTemporary(slot_);
  }

  void row(const double* v) override {
    for (size_t k = 0; k < buffer_.size(); ++k) buffer_[k].push_back(v[k]);
    if (buffer_[0].size() >= kChunkRows) flush();
  }

  void commit() override {
    const std::string& p = path();
    try {
      flush();
      std::string cols;
      for (const std::string& c : columns_) cols += (cols.empty() ? "" : ",") + c;
      StringAttribute(file_, "format", "snakesim trace 1", p);
      StringAttribute(file_, "columns", cols, p);
      StringAttribute(file_, "scenario", meta_.scenario_json, p);
      StringAttribute(file_, "scenario_name", meta_.scenario_name, p);
      StringAttribute(file_, "scenario_source", meta_.scenario_source, p);
      NumberAttribute(file_, "n", static_cast<int>(meta_.n), H5T_NATIVE_INT, p);
      NumberAttribute(file_, "trace_every", static_cast<int>(meta_.trace_every), H5T_NATIVE_INT, p);
      NumberAttribute(file_, "control_dt", meta_.control_dt, H5T_NATIVE_DOUBLE, p);
      StringAttribute(file_, "snakesim_version", SnakesimVersion(), p);
    } catch (...) {
      close();
      std::remove(tmp_.c_str());
      throw;
    }
    bool ok = close();
    // On disk before the rename, as AtomicFile does: a crash leaves the old file or the whole new one.
    if (const int fd = ::open(tmp_.c_str(), O_RDONLY); fd >= 0) {
      ok = ::fsync(fd) == 0 && ok;
      ::close(fd);
    }
    if (!ok || std::rename(tmp_.c_str(), p.c_str()) != 0) {
      std::remove(tmp_.c_str());
      throw InputError(p + ": write failed (" + std::strerror(errno) + ")");
    }
  }

 private:
  void flush() {
    const hsize_t count = buffer_[0].size();
    if (count == 0) return;
    const hsize_t start = rows_, total = rows_ + count;
    const hid_t mem = H5Screate_simple(1, &count, nullptr);
    for (size_t k = 0; k < datasets_.size(); ++k) {
      herr_t rc = H5Dset_extent(datasets_[k], &total);
      const hid_t fs = H5Dget_space(datasets_[k]);
      if (rc >= 0) rc = H5Sselect_hyperslab(fs, H5S_SELECT_SET, &start, nullptr, &count, nullptr);
      if (rc >= 0) rc = H5Dwrite(datasets_[k], H5T_NATIVE_DOUBLE, mem, fs, H5P_DEFAULT, buffer_[k].data());
      H5Sclose(fs);
      if (rc < 0) {
        H5Sclose(mem);
        throw InputError(path() + ": cannot write the HDF5 dataset '" + columns_[k] + "' (disk full?)");
      }
      buffer_[k].clear();
    }
    H5Sclose(mem);
    rows_ = total;
  }

  bool close() {
    bool ok = true;
    for (hid_t d : datasets_) ok = H5Dclose(d) >= 0 && ok;
    datasets_.clear();
    if (file_ >= 0) ok = H5Fclose(file_) >= 0 && ok;
    file_ = -1;
    return ok;
  }

  TraceMeta meta_;
  std::vector<std::string> columns_;
  std::string tmp_;
  int slot_ = -1;  // RegisterTemporary
  hid_t file_ = -1;
  std::vector<hid_t> datasets_;
  std::vector<std::vector<double>> buffer_;
  hsize_t rows_ = 0;
};

std::string ReadStringAttribute(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return "";
  const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  const hid_t type = H5Aget_type(a);
  std::string s;
  if (H5Tget_class(type) == H5T_STRING && !H5Tis_variable_str(type)) {
    s.resize(H5Tget_size(type));
    const hid_t mt = H5Tcopy(type);
    if (H5Aread(a, mt, s.data()) < 0) s.clear();
    H5Tclose(mt);
    s.resize(std::strlen(s.c_str()));
  }
  H5Tclose(type);
  H5Aclose(a);
  return s;
}

}  // namespace

std::string TraceUnit(const std::string& c) {
  if (c == "t") return "s";
  if (c == "V" || StartsWith(c, "failed_")) return "1";
  if (StartsWith(c, "tau")) return "N m";  // tau_i, tau_norm, tau_cmd_i
  if (c == "x_h" || c == "y_h" || c == "xr_h" || c == "yr_h" || c == "xhat_h" || c == "yhat_h") return "m";
  if (c == "dx_h" || c == "dy_h" || c == "dxhat_h" || c == "dyhat_h") return "m/s";
  if (StartsWith(c, "dtheta") || StartsWith(c, "dphi")) return "rad/s";
  if (StartsWith(c, "theta") || StartsWith(c, "phi")) return "rad";
  if (StartsWith(c, "contact_force_")) return "N";
  return "1";
}

std::unique_ptr<TraceWriter> OpenTraceH5(const std::string& path, const TraceMeta& meta) {
  return std::make_unique<H5TraceWriter>(path, meta);
}

TraceH5Info ReadTraceH5Info(const std::string& path) {
  QuietHdf5();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec) || H5Fis_hdf5(path.c_str()) <= 0)
    throw InputError(path + ": not an HDF5 file");
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw InputError(path + ": cannot open the HDF5 file");
  TraceH5Info info;
  info.scenario_json = ReadStringAttribute(f, "scenario");
  info.scenario_name = ReadStringAttribute(f, "scenario_name");
  H5Fclose(f);
  return info;
}

TraceData LoadTraceH5(const std::string& path) {
  QuietHdf5();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": cannot read the trace");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw InputError(path + ": not an HDF5 file");
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw InputError(path + ": cannot open the HDF5 file");
  TraceData d;
  d.source = path;
  std::string error;
  const std::string cols = ReadStringAttribute(f, "columns");
  for (size_t a = 0; !cols.empty() && a <= cols.size();) {
    const size_t b = std::min(cols.find(',', a), cols.size());
    d.columns.push_back(cols.substr(a, b - a));
    a = b + 1;
  }
  if (d.columns.empty()) {  // not written by snakesim: every dataset of the root group, by name
    H5G_info_t info;
    H5Gget_info(f, &info);
    for (hsize_t k = 0; k < info.nlinks; ++k) {
      char name[256] = {};
      if (H5Lget_name_by_idx(f, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT) < 0)
        continue;
      H5O_info_t oi;
      if (H5Oget_info_by_name(f, name, &oi, H5P_DEFAULT) >= 0 && oi.type == H5O_TYPE_DATASET)
        d.columns.push_back(name);
    }
  }
  bool first = true;
  for (const std::string& c : d.columns) {
    const hid_t ds = H5Dopen2(f, c.c_str(), H5P_DEFAULT);
    if (ds < 0) {
      error = path + ": no dataset '" + c + "'";
      break;
    }
    const hid_t space = H5Dget_space(ds);
    const int rank = H5Sget_simple_extent_ndims(space);
    const hssize_t count = H5Sget_simple_extent_npoints(space);
    std::vector<double>& v = d.values[c];
    v.resize(static_cast<size_t>(std::max<hssize_t>(0, count)));
    herr_t rc = rank == 1 && count >= 0 ? 0 : -1;
    if (rc == 0 && count > 0)  // none: a run that diverged at once
      rc = H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(space);
    H5Dclose(ds);
    if (rc < 0) {
      error = path + ": dataset '" + c + "' is not a 1-D array of numbers";
      break;
    }
    if (!first && v.size() != d.rows) {
      error = path + ": dataset '" + c + "' has " + std::to_string(v.size()) + " rows, 't' has " +
              std::to_string(d.rows);
      break;
    }
    if (first) d.rows = v.size();
    first = false;
  }
  H5Fclose(f);
  if (!error.empty()) throw InputError(error);
  if (!d.column("t")) throw InputError(path + ": no 't' dataset (is it a snakesim trace.h5?)");
  // rows counts the first column's values; make it t's.
  d.rows = d.column("t")->size();
  return d;
}

}  // namespace snakesim

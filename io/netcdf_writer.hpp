#pragma once
/// NetCDF-4 (CF-1.10 style) writer for time series: an unlimited `time` dimension (units
/// "s"), one variable per output channel with `units` and `long_name`, a string coordinate
/// variable for every labelled dimension, explicit chunking along time (chunk = write buffer
/// length), light deflate + shuffle, buffered hyperslab writes, nc_sync on a wall-clock timer.
/// `run_status` is "running" until close() sets the final status; a writer destroyed without
/// close() marks the file "failed: writer not closed". A process killed between syncs leaves
/// a file readable up to the last sync.
/// Write failures: HDF5 leaves a file unreadable when a write fails half-way (disk full), so
/// before each block of records the writer checks that the file system and the file-size limit
/// leave room for it plus a reserve for the closing metadata; when they do not, it stops
/// writing (OutputError "No space left on device" / "File too large") and the file stays
/// readable up to the last record written, closed with the failed run_status. A write that
/// fails anyway (another process filled the disk) abandons the file, then reopens it to mark
/// it failed when that is still possible.
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/system/simulation_model.hpp"

namespace wtsim::io {

struct ScalarVariable {
  std::string name, long_name, units;
  double value;
};

struct NetcdfWriterOptions {
  std::size_t chunk_records = 4096;
  int deflate_level = 1;
  double sync_interval = 10.0;  ///< s of wall-clock time between syncs
  bool overwrite = false;
  std::vector<std::string> inputs;  ///< files the output must not replace (the case file)
};

class NetcdfTimeSeriesWriter {
 public:
  NetcdfTimeSeriesWriter(const std::string& path, const std::vector<system::OutputChannel>& channels,
                         const std::vector<ScalarVariable>& scalars, const NetcdfWriterOptions& options);
  ~NetcdfTimeSeriesWriter();
  NetcdfTimeSeriesWriter(const NetcdfTimeSeriesWriter&) = delete;
  NetcdfTimeSeriesWriter& operator=(const NetcdfTimeSeriesWriter&) = delete;

  /// Global text attribute (may be called at any time).
  void set_attribute(const std::string& name, const std::string& value);
  /// One record: time t (s) and the values of all channels in order (sum of their counts).
  void append(double t, const double* values);
  /// Writes the buffered records and syncs the file to disk.
  void flush_and_sync();
  /// Flushes, sets run_status and closes the file. After a failed write: marks the file failed
  /// if it can be reopened (OutputError if not, or if run_status was not a failure).
  void close(const std::string& run_status);
  [[nodiscard]] std::size_t records_written() const { return written_ + buffered_; }
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  void flush_buffer();
  void check(int status, const std::string& what);
  void require_space(std::uint64_t bytes, const std::string& what);
  void mark_failed_after_abandon(const std::string& run_status);

  std::string path_;
  int ncid_ = -1;
  int time_var_ = -1;
  std::vector<int> var_ids_;
  std::vector<std::size_t> counts_;  ///< values per record of each channel
  std::size_t record_width_ = 0;
  NetcdfWriterOptions options_;
  std::vector<double> time_buffer_, value_buffer_;
  std::size_t buffered_ = 0, written_ = 0;
  std::chrono::steady_clock::time_point last_sync_;
  std::uint64_t unsynced_bytes_ = 0;  ///< handed to NetCDF since the last sync (maybe not on disk yet)
  std::uint64_t synced_file_size_ = 0;  ///< file size at the last sync
  std::uint64_t reserve_bytes_ = 0;   ///< kept free for the closing attributes and metadata
  std::string stopped_;  ///< why writing stopped (space check); the file is still open and valid
  std::string broken_;   ///< why the file was abandoned (a NetCDF call failed)
  bool closed_ = false;
};

/// Error writing or reading an output file.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace wtsim::io

#include "io/netcdf_writer.hpp"

#include <netcdf.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>

#include "io/netcdf_status.hpp"
#include "io/output_file.hpp"

namespace wtsim::io {
namespace {
std::uint64_t file_size(const std::string& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  return ec ? 0 : std::uint64_t(size);
}
}  // namespace

void NetcdfTimeSeriesWriter::check(int status, const std::string& what) {
  const int saved_errno = errno;
  if (status == NC_NOERR) return;
  broken_ = what + ": " + netcdf_error_text(status, saved_errno);
  close_after_failure(ncid_);
  ncid_ = -1;
  throw OutputError(path_ + ": " + broken_);
}

void NetcdfTimeSeriesWriter::require_space(std::uint64_t bytes, const std::string& what) {
  const auto space = writable_space(path_);
  // records handed to NetCDF since the last sync that HDF5 may still hold in its chunk cache:
  // those not yet seen as growth of the file
  const std::uint64_t grown = file_size(path_) > synced_file_size_ ? file_size(path_) - synced_file_size_ : 0;
  const std::uint64_t pending = unsynced_bytes_ > grown ? unsynced_bytes_ - grown : 0;
  const std::uint64_t needed = bytes + pending + reserve_bytes_;
  if (space.bytes >= needed) return;
  stopped_ = std::string(std::strerror(space.limit_errno)) + ": " + what + " needs about " +
             std::to_string(needed / 1024) + " KiB, " + std::to_string(space.bytes / 1024) + " KiB can be written" +
             (space.limit_errno == EFBIG ? " (file-size limit, ulimit -f)" : "");
  throw OutputError(path_ + ": " + stopped_);
}

NetcdfTimeSeriesWriter::NetcdfTimeSeriesWriter(const std::string& path,
                                               const std::vector<system::OutputChannel>& channels,
                                               const std::vector<ScalarVariable>& scalars,
                                               const NetcdfWriterOptions& options)
    : path_(path), options_(options) {
  check_output_path(path, options.overwrite, options.inputs);
  // Closing writes the final attributes (case text, event log ≤ 64 kB, statistics) and the
  // HDF5 metadata of every variable: keep room for them whatever happens to the records.
  reserve_bytes_ = (std::uint64_t(1) << 20) + std::uint64_t(channels.size()) * 16384;
  require_space(0, "creating the file");
  stopped_.clear();
  errno = 0;
  check(nc_create(path.c_str(), NC_NETCDF4 | NC_CLOBBER, &ncid_), "cannot create the output file");
  check(nc_set_fill(ncid_, NC_NOFILL, nullptr), "nc_set_fill");

  int time_dim = -1;
  check(nc_def_dim(ncid_, "time", NC_UNLIMITED, &time_dim), "define dimension time");
  check(nc_def_var(ncid_, "time", NC_DOUBLE, 1, &time_dim, &time_var_), "define variable time");
  const size_t time_chunk = options.chunk_records;
  check(nc_def_var_chunking(ncid_, time_var_, NC_CHUNKED, &time_chunk), "chunking of time");
  check(nc_put_att_text(ncid_, time_var_, "units", 1, "s"), "time units");
  const char* tl = "simulation time";
  check(nc_put_att_text(ncid_, time_var_, "long_name", std::strlen(tl), tl), "time long_name");

  // Labelled dimensions with NC_STRING coordinate variables (xarray: ds.x.sel(wheel="left")).
  std::map<std::string, int> dims;
  for (const auto& ch : channels) {
    if (ch.dimension.empty() || dims.count(ch.dimension)) continue;
    int d = -1, v = -1;
    check(nc_def_dim(ncid_, ch.dimension.c_str(), ch.labels.size(), &d), "define dimension " + ch.dimension);
    check(nc_def_var(ncid_, ch.dimension.c_str(), NC_STRING, 1, &d, &v), "define coordinate " + ch.dimension);
    std::vector<const char*> labels;
    for (const auto& l : ch.labels) labels.push_back(l.c_str());
    check(nc_put_var_string(ncid_, v, labels.data()), "write coordinate " + ch.dimension);
    dims[ch.dimension] = d;
  }

  for (const auto& ch : channels) {
    int dimids[2] = {time_dim, 0};
    int ndims = 1;
    if (!ch.dimension.empty()) dimids[ndims++] = dims.at(ch.dimension);
    int v = -1;
    check(nc_def_var(ncid_, ch.name.c_str(), NC_DOUBLE, ndims, dimids, &v), "define variable " + ch.name);
    const size_t chunk[2] = {options.chunk_records, ch.count()};
    check(nc_def_var_chunking(ncid_, v, NC_CHUNKED, chunk), "chunking of " + ch.name);
    if (options.deflate_level > 0)
      check(nc_def_var_deflate(ncid_, v, 1, 1, options.deflate_level), "deflate of " + ch.name);
    check(nc_put_att_text(ncid_, v, "units", ch.units.size(), ch.units.c_str()), "units of " + ch.name);
    check(nc_put_att_text(ncid_, v, "long_name", ch.long_name.size(), ch.long_name.c_str()),
          "long_name of " + ch.name);
    var_ids_.push_back(v);
    counts_.push_back(ch.count());
    record_width_ += ch.count();
  }
  for (const auto& s : scalars) {
    int v = -1;
    check(nc_def_var(ncid_, s.name.c_str(), NC_DOUBLE, 0, nullptr, &v), "define scalar " + s.name);
    check(nc_put_att_text(ncid_, v, "units", s.units.size(), s.units.c_str()), "units of " + s.name);
    check(nc_put_att_text(ncid_, v, "long_name", s.long_name.size(), s.long_name.c_str()), "long_name of " + s.name);
    check(nc_put_var_double(ncid_, v, &s.value), "write scalar " + s.name);
  }
  set_attribute("Conventions", "CF-1.10");
  set_attribute("run_status", "running");
  check(nc_enddef(ncid_), "nc_enddef");
  time_buffer_.resize(options.chunk_records);
  value_buffer_.resize(options.chunk_records * record_width_);
  last_sync_ = std::chrono::steady_clock::now();
}

NetcdfTimeSeriesWriter::~NetcdfTimeSeriesWriter() {
  if (closed_) return;
  try {
    close("failed: writer not closed (the run stopped unexpectedly)");
  } catch (...) {
  }
}

void NetcdfTimeSeriesWriter::set_attribute(const std::string& name, const std::string& value) {
  if (!broken_.empty()) return;  // abandoned file: close() marks it if it can
  errno = 0;
  check(nc_put_att_text(ncid_, NC_GLOBAL, name.c_str(), value.size(), value.c_str()), "attribute " + name);
}

void NetcdfTimeSeriesWriter::append(double t, const double* values) {
  if (!stopped_.empty() || !broken_.empty())
    throw OutputError(path_ + ": writing stopped: " + (stopped_.empty() ? broken_ : stopped_));
  time_buffer_[buffered_] = t;
  std::memcpy(value_buffer_.data() + buffered_ * record_width_, values, record_width_ * sizeof(double));
  if (++buffered_ == options_.chunk_records) flush_buffer();
  // The clock is read every 64 records only: cheap at 100 kHz output rates.
  if ((records_written() & 63) == 0 &&
      std::chrono::duration<double>(std::chrono::steady_clock::now() - last_sync_).count() > options_.sync_interval)
    flush_and_sync();
}

void NetcdfTimeSeriesWriter::flush_buffer() {
  if (buffered_ == 0 || !stopped_.empty() || !broken_.empty()) return;
  // uncompressed size (deflate never grows a chunk by more than a few bytes per 16 kB)
  const std::uint64_t bytes = std::uint64_t(buffered_) * (record_width_ + 1) * sizeof(double);
  try {
    require_space(bytes + bytes / 64, "writing records from t = " + std::to_string(time_buffer_[0]) + " s");
  } catch (const OutputError&) {
    buffered_ = 0;  // dropped: they do not fit; the file keeps the records written so far
    throw;
  }
  errno = 0;
  const size_t start1 = written_, count1 = buffered_;
  check(nc_put_vara_double(ncid_, time_var_, &start1, &count1, time_buffer_.data()), "write time");
  // The buffer is record-major (all channels of one record together); each variable gets its
  // own contiguous block for one hyperslab write.
  std::vector<double> block;
  std::size_t offset = 0;
  for (std::size_t c = 0; c < var_ids_.size(); ++c) {
    block.resize(buffered_ * counts_[c]);
    for (std::size_t r = 0; r < buffered_; ++r)
      std::memcpy(block.data() + r * counts_[c], value_buffer_.data() + r * record_width_ + offset,
                  counts_[c] * sizeof(double));
    const size_t start[2] = {written_, 0}, count[2] = {buffered_, counts_[c]};
    check(nc_put_vara_double(ncid_, var_ids_[c], start, count, block.data()), "write data");
    offset += counts_[c];
  }
  written_ += buffered_;
  unsynced_bytes_ += bytes;
  buffered_ = 0;
}

void NetcdfTimeSeriesWriter::flush_and_sync() {
  flush_buffer();
  if (!broken_.empty()) return;
  errno = 0;
  check(nc_sync(ncid_), "sync to disk");
  unsynced_bytes_ = 0;
  synced_file_size_ = file_size(path_);
  last_sync_ = std::chrono::steady_clock::now();
}

void NetcdfTimeSeriesWriter::mark_failed_after_abandon(const std::string& run_status) {
  // Best effort: HDF5 may have left the file unreadable; if it opens, say that it failed.
  int id = -1;
  if (nc_open(path_.c_str(), NC_WRITE, &id) != NC_NOERR)
    throw OutputError(path_ + ": " + broken_ + "; the file could not be reopened to mark it failed and may be unreadable");
  const std::string status = run_status.rfind("failed", 0) == 0 ? run_status : "failed: " + broken_;
  const int put = nc_put_att_text(id, NC_GLOBAL, "run_status", status.size(), status.c_str());
  const int closed = nc_close(id);
  if (put != NC_NOERR || closed != NC_NOERR) {
    if (closed != NC_NOERR) close_after_failure(id);
    throw OutputError(path_ + ": " + broken_ + "; the file could not be marked failed and may be unreadable");
  }
}

void NetcdfTimeSeriesWriter::close(const std::string& run_status) {
  if (closed_) return;
  closed_ = true;
  if (broken_.empty()) {
    try {
      flush_buffer();
      set_attribute("run_status", run_status);
      errno = 0;
      check(nc_close(ncid_), "close");  // HDF5 writes cached chunks and metadata here
      ncid_ = -1;
      return;
    } catch (const OutputError&) {
      if (broken_.empty()) throw;  // not a NetCDF failure (cannot happen today)
    }
  }
  mark_failed_after_abandon(run_status);
  if (run_status.rfind("failed", 0) != 0)  // the caller believed the run had succeeded
    throw OutputError(path_ + ": " + broken_ + " (the file is marked failed)");
}

}  // namespace wtsim::io

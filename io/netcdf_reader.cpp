#include "io/netcdf_reader.hpp"

#include <netcdf.h>
#include <sys/mman.h>

#include <cstdint>

#include "io/input_error.hpp"
#include "io/netcdf_writer.hpp"

namespace wtsim::io {
namespace {
void check(int status, const std::string& path, const std::string& what) {
  if (status != NC_NOERR) throw OutputError(path + ": " + what + ": " + nc_strerror(status));
}

/// Asks for transparent huge pages on the 2 MB-aligned interior of a large destination that has
/// not been touched yet (a fresh matrix of a modal-cache basis): each first touch of a 4 kB page
/// costs a page fault, ≈ 10 µs on the virtual machines we measured, so reading the 35 MB rail
/// basis into 4 kB pages took 0.13 s of system time and into 2 MB pages 0.01–0.06 s
/// (docs/performance.md). Only advice: without THP support (or already touched pages) nothing
/// changes, and the read is the same.
void advise_huge_pages(std::span<double> out) {
  constexpr std::uintptr_t huge = std::uintptr_t(2) << 20;
  const auto begin = reinterpret_cast<std::uintptr_t>(out.data());
  const auto end = begin + out.size_bytes();
  const std::uintptr_t first = (begin + huge - 1) & ~(huge - 1), last = end & ~(huge - 1);
#ifdef MADV_HUGEPAGE
  if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)first, (void)last;
#endif
}
}  // namespace

NetcdfReader::NetcdfReader(const std::string& path) : path_(path) {
  // the file is the user's input: a missing, unreadable or non-NetCDF file is an input error
  if (const int status = nc_open(path.c_str(), NC_NOWRITE, &ncid_); status != NC_NOERR)
    throw InputError(path + ": error: cannot open as a NetCDF file: " + nc_strerror(status));
}

NetcdfReader::~NetcdfReader() {
  if (ncid_ >= 0) nc_close(ncid_);
}

int NetcdfReader::var_id(const std::string& name) const {
  int id = -1;
  check(nc_inq_varid(ncid_, name.c_str(), &id), path_, "no variable '" + name + "'");
  return id;
}

bool NetcdfReader::has_variable(const std::string& name) const {
  int id = -1;
  return nc_inq_varid(ncid_, name.c_str(), &id) == NC_NOERR;
}

std::vector<std::string> NetcdfReader::variable_names() const {
  int count = 0;
  check(nc_inq_nvars(ncid_, &count), path_, "number of variables");
  std::vector<std::string> out;
  for (int id = 0; id < count; ++id) {
    char buf[NC_MAX_NAME + 1] = {};
    check(nc_inq_varname(ncid_, id, buf), path_, "variable name");
    out.emplace_back(buf);
  }
  return out;
}

std::vector<std::size_t> NetcdfReader::shape(const std::string& name) const {
  const int id = var_id(name);
  int ndims = 0;
  check(nc_inq_varndims(ncid_, id, &ndims), path_, "dimensions of " + name);
  std::vector<int> dims(ndims);
  check(nc_inq_vardimid(ncid_, id, dims.data()), path_, "dimensions of " + name);
  std::vector<std::size_t> out;
  for (int d : dims) out.push_back(length_of_dimension(d));
  return out;
}

std::size_t NetcdfReader::length_of_dimension(int dimension_id) const {
  const auto known = dimension_lengths_.find(dimension_id);
  if (known != dimension_lengths_.end()) return known->second;
  size_t len = 0;
  check(nc_inq_dimlen(ncid_, dimension_id, &len), path_, "dimension length");
  dimension_lengths_.emplace(dimension_id, len);
  return len;
}

std::vector<std::string> NetcdfReader::dimension_names(const std::string& name) const {
  const int id = var_id(name);
  int ndims = 0;
  check(nc_inq_varndims(ncid_, id, &ndims), path_, "dimensions of " + name);
  std::vector<int> dims(ndims);
  check(nc_inq_vardimid(ncid_, id, dims.data()), path_, "dimensions of " + name);
  std::vector<std::string> out;
  for (int d : dims) {
    char buf[NC_MAX_NAME + 1] = {};
    check(nc_inq_dimname(ncid_, d, buf), path_, "dimension name");
    out.emplace_back(buf);
  }
  return out;
}

std::vector<double> NetcdfReader::read(const std::string& name) const {
  const auto count = shape(name);
  std::size_t n = 1;
  for (auto len : count) n *= len;
  std::vector<double> v(n);
  // the whole variable with an explicit count (nc_get_var_double would query the unlimited
  // dimension's length again: a scan over every variable of the file)
  const std::vector<std::size_t> start(count.size(), 0);
  if (n > 0) check(nc_get_vara_double(ncid_, var_id(name), start.data(), count.data(), v.data()), path_, "read " + name);
  return v;
}

void NetcdfReader::read_into(const std::string& name, std::span<double> out) const {
  std::size_t n = 1;
  for (auto len : shape(name)) n *= len;
  if (n != out.size())
    throw OutputError(path_ + ": variable " + name + " has " + std::to_string(n) + " values, expected " +
                             std::to_string(out.size()));
  if (out.size_bytes() >= (std::size_t(4) << 20)) advise_huge_pages(out);
  if (n > 0) check(nc_get_var_double(ncid_, var_id(name), out.data()), path_, "read " + name);
}

bool NetcdfReader::deflated(const std::string& name) const {
  int shuffle = 0, deflate = 0, level = 0;
  check(nc_inq_var_deflate(ncid_, var_id(name), &shuffle, &deflate, &level), path_, "filters of " + name);
  return deflate != 0;
}

std::string NetcdfReader::attribute(const std::string& variable, const std::string& name) const {
  const int id = variable.empty() ? NC_GLOBAL : var_id(variable);
  size_t len = 0;
  check(nc_inq_attlen(ncid_, id, name.c_str(), &len), path_, "no attribute '" + name + "'");
  std::string s(len, '\0');
  check(nc_get_att_text(ncid_, id, name.c_str(), s.data()), path_, "read attribute " + name);
  return s;
}

std::size_t NetcdfReader::dimension_length(const std::string& name) const {
  int d = -1;
  check(nc_inq_dimid(ncid_, name.c_str(), &d), path_, "no dimension '" + name + "'");
  return length_of_dimension(d);
}

std::vector<std::string> NetcdfReader::read_strings(const std::string& name) const {
  const auto n = shape(name).at(0);
  std::vector<char*> raw(n, nullptr);
  check(nc_get_var_string(ncid_, var_id(name), raw.data()), path_, "read strings " + name);
  std::vector<std::string> out(raw.begin(), raw.end());
  nc_free_string(n, raw.data());
  return out;
}

}  // namespace wtsim::io

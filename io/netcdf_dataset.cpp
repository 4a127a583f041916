#include "io/netcdf_dataset.hpp"

#include <netcdf.h>

#include <cerrno>
#include <cstdio>

#include "io/build_info.hpp"
#include "io/netcdf_status.hpp"
#include "io/netcdf_writer.hpp"
#include "io/output_file.hpp"

namespace wtsim::io {

void NetcdfDataset::check(int status, const std::string& what) {
  const int saved_errno = errno;
  if (status == NC_NOERR) return;
  // A half-written dataset is of no use to anyone: close what can be closed and remove it.
  close_after_failure(ncid_);
  ncid_ = -1;
  std::remove(path_.c_str());
  throw OutputError(path_ + ": " + what + ": " + netcdf_error_text(status, saved_errno) +
                    " (the incomplete file was removed)");
}

NetcdfDataset::NetcdfDataset(const std::string& path, bool overwrite, const std::string& title,
                             const std::vector<std::string>& inputs)
    : path_(path) {
  check_output_path(path, overwrite, inputs);
  errno = 0;
  check(nc_create(path.c_str(), NC_NETCDF4 | NC_CLOBBER, &ncid_), "cannot create the output file");
  set_attribute("Conventions", "CF-1.10");
  set_attribute("title", title);
  set_attribute("source", build_info().source_attribute());
}

NetcdfDataset::~NetcdfDataset() {
  if (ncid_ < 0) return;
  // destroyed without close(): an exception interrupted the filling, the file is incomplete
  close_after_failure(ncid_);
  std::remove(path_.c_str());
}

int NetcdfDataset::dimension_id(const std::string& name, std::size_t* length) {
  int d = -1;
  check(nc_inq_dimid(ncid_, name.c_str(), &d), "no dimension '" + name + "'");
  size_t len = 0;
  check(nc_inq_dimlen(ncid_, d, &len), "dimension length");
  *length = len;
  return d;
}

void NetcdfDataset::add_dimension(const std::string& name, std::size_t length) {
  int d = -1;
  check(nc_def_dim(ncid_, name.c_str(), length, &d), "define dimension " + name);
}

void NetcdfDataset::add_coordinate(const std::string& name, const std::vector<double>& values,
                                   const std::string& units, const std::string& long_name) {
  add_dimension(name, values.size());
  add_variable(name, {name}, values, units, long_name);
}

void NetcdfDataset::add_labels(const std::string& name, const std::vector<std::string>& labels,
                               const std::string& long_name) {
  int d = -1, v = -1;
  check(nc_def_dim(ncid_, name.c_str(), labels.size(), &d), "define dimension " + name);
  check(nc_def_var(ncid_, name.c_str(), NC_STRING, 1, &d, &v), "define coordinate " + name);
  check(nc_put_att_text(ncid_, v, "long_name", long_name.size(), long_name.c_str()), "long_name");
  std::vector<const char*> p;
  for (const auto& l : labels) p.push_back(l.c_str());
  check(nc_put_var_string(ncid_, v, p.data()), "write " + name);
}

std::vector<int> NetcdfDataset::dimension_ids(const std::string& variable, const std::vector<std::string>& dimensions,
                                              std::size_t expected_size) {
  std::vector<int> ids;
  std::size_t total = 1;
  for (const auto& d : dimensions) {
    std::size_t len = 0;
    ids.push_back(dimension_id(d, &len));
    total *= len;
  }
  if (total != expected_size)
    throw OutputError(path_ + ": variable " + variable + " has " + std::to_string(expected_size) +
                      " values, its dimensions " + std::to_string(total));
  return ids;
}

void NetcdfDataset::add_string_variable(const std::string& name, const std::vector<std::string>& dimensions,
                                        const std::vector<std::string>& data, const std::string& long_name) {
  const auto ids = dimension_ids(name, dimensions, data.size());
  int v = -1;
  check(nc_def_var(ncid_, name.c_str(), NC_STRING, int(ids.size()), ids.data(), &v), "define " + name);
  check(nc_put_att_text(ncid_, v, "long_name", long_name.size(), long_name.c_str()), "long_name of " + name);
  std::vector<const char*> p;
  for (const auto& s : data) p.push_back(s.c_str());
  if (!p.empty()) check(nc_put_var_string(ncid_, v, p.data()), "write " + name);
}

void NetcdfDataset::set_variable_attribute(const std::string& variable, const std::string& name,
                                           const std::string& value) {
  int v = -1;
  check(nc_inq_varid(ncid_, variable.c_str(), &v), "no variable '" + variable + "'");
  check(nc_put_att_text(ncid_, v, name.c_str(), value.size(), value.c_str()), name + " of " + variable);
}

void NetcdfDataset::add_variable(const std::string& name, const std::vector<std::string>& dimensions,
                                 const std::vector<double>& data, const std::string& units,
                                 const std::string& long_name, bool deflate) {
  const auto ids = dimension_ids(name, dimensions, data.size());
  const std::size_t total = data.size();
  int v = -1;
  check(nc_def_var(ncid_, name.c_str(), NC_DOUBLE, int(ids.size()), ids.data(), &v), "define " + name);
  if (!dimensions.empty() && deflate) check(nc_def_var_deflate(ncid_, v, 1, 1, 1), "deflate " + name);
  if (!dimensions.empty() && !deflate) check(nc_def_var_chunking(ncid_, v, NC_CONTIGUOUS, nullptr), "contiguous " + name);
  check(nc_put_att_text(ncid_, v, "units", units.size(), units.c_str()), "units of " + name);
  check(nc_put_att_text(ncid_, v, "long_name", long_name.size(), long_name.c_str()), "long_name of " + name);
  if (total > 0) check(nc_put_var_double(ncid_, v, data.data()), "write " + name);
}

void NetcdfDataset::set_attribute(const std::string& name, const std::string& value) {
  check(nc_put_att_text(ncid_, NC_GLOBAL, name.c_str(), value.size(), value.c_str()), "attribute " + name);
}

void NetcdfDataset::set_attribute(const std::string& name, double value) {
  check(nc_put_att_double(ncid_, NC_GLOBAL, name.c_str(), NC_DOUBLE, 1, &value), "attribute " + name);
}

void NetcdfDataset::close() {
  if (ncid_ < 0) return;
  errno = 0;
  check(nc_close(ncid_), "close");  // HDF5 writes most of the data here
  ncid_ = -1;
}

}  // namespace wtsim::io

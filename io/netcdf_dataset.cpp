#include "io/netcdf_dataset.hpp"

#include <netcdf.h>

#include <filesystem>

#include "io/build_info.hpp"
#include "io/netcdf_writer.hpp"

namespace wtsim::io {
namespace {
void check(int status, const std::string& path, const std::string& what) {
  if (status != NC_NOERR) throw OutputError(path + ": " + what + ": " + nc_strerror(status));
}
}  // namespace

NetcdfDataset::NetcdfDataset(const std::string& path, bool overwrite, const std::string& title) : path_(path) {
  if (!overwrite && std::filesystem::exists(path))
    throw OutputError(path + ": output file exists (use --overwrite to replace it)");
  check(nc_create(path.c_str(), NC_NETCDF4 | NC_CLOBBER, &ncid_), path, "cannot create the output file");
  set_attribute("Conventions", "CF-1.10");
  set_attribute("title", title);
  set_attribute("source", build_info().source_attribute());
}

NetcdfDataset::~NetcdfDataset() {
  if (ncid_ >= 0) nc_close(ncid_);
}

int NetcdfDataset::dimension_id(const std::string& name, std::size_t* length) const {
  int d = -1;
  check(nc_inq_dimid(ncid_, name.c_str(), &d), path_, "no dimension '" + name + "'");
  size_t len = 0;
  check(nc_inq_dimlen(ncid_, d, &len), path_, "dimension length");
  *length = len;
  return d;
}

void NetcdfDataset::add_dimension(const std::string& name, std::size_t length) {
  int d = -1;
  check(nc_def_dim(ncid_, name.c_str(), length, &d), path_, "define dimension " + name);
}

void NetcdfDataset::add_coordinate(const std::string& name, const std::vector<double>& values,
                                   const std::string& units, const std::string& long_name) {
  add_dimension(name, values.size());
  add_variable(name, {name}, values, units, long_name);
}

void NetcdfDataset::add_labels(const std::string& name, const std::vector<std::string>& labels,
                               const std::string& long_name) {
  int d = -1, v = -1;
  check(nc_def_dim(ncid_, name.c_str(), labels.size(), &d), path_, "define dimension " + name);
  check(nc_def_var(ncid_, name.c_str(), NC_STRING, 1, &d, &v), path_, "define coordinate " + name);
  check(nc_put_att_text(ncid_, v, "long_name", long_name.size(), long_name.c_str()), path_, "long_name");
  std::vector<const char*> p;
  for (const auto& l : labels) p.push_back(l.c_str());
  check(nc_put_var_string(ncid_, v, p.data()), path_, "write " + name);
}

std::vector<int> NetcdfDataset::dimension_ids(const std::string& variable, const std::vector<std::string>& dimensions,
                                              std::size_t expected_size) const {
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
  check(nc_def_var(ncid_, name.c_str(), NC_STRING, int(ids.size()), ids.data(), &v), path_, "define " + name);
  check(nc_put_att_text(ncid_, v, "long_name", long_name.size(), long_name.c_str()), path_, "long_name of " + name);
  std::vector<const char*> p;
  for (const auto& s : data) p.push_back(s.c_str());
  if (!p.empty()) check(nc_put_var_string(ncid_, v, p.data()), path_, "write " + name);
}

void NetcdfDataset::set_variable_attribute(const std::string& variable, const std::string& name,
                                           const std::string& value) {
  int v = -1;
  check(nc_inq_varid(ncid_, variable.c_str(), &v), path_, "no variable '" + variable + "'");
  check(nc_put_att_text(ncid_, v, name.c_str(), value.size(), value.c_str()), path_, name + " of " + variable);
}

void NetcdfDataset::add_variable(const std::string& name, const std::vector<std::string>& dimensions,
                                 const std::vector<double>& data, const std::string& units,
                                 const std::string& long_name) {
  const auto ids = dimension_ids(name, dimensions, data.size());
  const std::size_t total = data.size();
  int v = -1;
  check(nc_def_var(ncid_, name.c_str(), NC_DOUBLE, int(ids.size()), ids.data(), &v), path_, "define " + name);
  if (!dimensions.empty()) check(nc_def_var_deflate(ncid_, v, 1, 1, 1), path_, "deflate " + name);
  check(nc_put_att_text(ncid_, v, "units", units.size(), units.c_str()), path_, "units of " + name);
  check(nc_put_att_text(ncid_, v, "long_name", long_name.size(), long_name.c_str()), path_, "long_name of " + name);
  if (total > 0) check(nc_put_var_double(ncid_, v, data.data()), path_, "write " + name);
}

void NetcdfDataset::set_attribute(const std::string& name, const std::string& value) {
  check(nc_put_att_text(ncid_, NC_GLOBAL, name.c_str(), value.size(), value.c_str()), path_, "attribute " + name);
}

void NetcdfDataset::set_attribute(const std::string& name, double value) {
  check(nc_put_att_double(ncid_, NC_GLOBAL, name.c_str(), NC_DOUBLE, 1, &value), path_, "attribute " + name);
}

void NetcdfDataset::close() {
  if (ncid_ < 0) return;
  const int id = ncid_;
  ncid_ = -1;
  check(nc_close(id), path_, "nc_close");
}

}  // namespace wtsim::io

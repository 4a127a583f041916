#include "io/growth_output.hpp"

#include <netcdf.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "io/netcdf_writer.hpp"

namespace wtsim::io {
namespace {
constexpr const char* complete_name = "generation_complete";
}

void GrowthOutput::check(int status, const std::string& what) const {
  if (status != NC_NOERR) throw OutputError(path_ + ": " + what + ": " + nc_strerror(status));
}

std::vector<std::size_t> GrowthOutput::shape(const GrowthVariable& v) const {
  std::vector<std::size_t> out;
  for (const auto& d : v.dimensions) {
    std::size_t len = 0;
    check(nc_inq_dimlen(ncid_, dims_.at(d), &len), "length of " + d);
    out.push_back(len);
  }
  return out;
}

GrowthOutput::GrowthOutput(const std::string& path, const GrowthFileLayout& layout, bool overwrite)
    : path_(path), layout_(layout) {
  if (!overwrite && std::filesystem::exists(path))
    throw OutputError(path + ": output file exists (use --overwrite to replace it, or --resume to continue it)");
  // created as the update copy and renamed into place (modify), so the file never exists half-made
  const std::string partial = path + ".partial";
  check(nc_create(partial.c_str(), NC_NETCDF4 | NC_CLOBBER, &ncid_), "cannot create the growth output file");
  int gdim = -1;
  check(nc_def_dim(ncid_, "generation", NC_UNLIMITED, &gdim), "define dimension generation");
  dims_["generation"] = gdim;
  const auto coordinate = [&](const std::string& name, const std::vector<double>& values, const char* units,
                              const char* long_name) {
    int d = -1, v = -1;
    check(nc_def_dim(ncid_, name.c_str(), values.size(), &d), "define dimension " + name);
    check(nc_def_var(ncid_, name.c_str(), NC_DOUBLE, 1, &d, &v), "define coordinate " + name);
    check(nc_put_att_text(ncid_, v, "units", std::strlen(units), units), "units of " + name);
    check(nc_put_att_text(ncid_, v, "long_name", std::strlen(long_name), long_name), "long_name of " + name);
    check(nc_put_var_double(ncid_, v, values.data()), "write " + name);
    dims_[name] = d;
  };
  coordinate("x", layout.x, "m", "material track coordinate X of the grid cell centre");
  coordinate("s", layout.s, "m", "rail profile coordinate of the grid cell centre (crown = 0, + field side)");
  coordinate("wavelength", layout.wavelength, "m", "one-third-octave band (nominal centre wavelength)");
  {
    int d = -1, v = -1;
    check(nc_def_dim(ncid_, "passage", layout.passage_labels.size(), &d), "define dimension passage");
    check(nc_def_var(ncid_, "passage", NC_STRING, 1, &d, &v), "define coordinate passage");
    std::vector<const char*> labels;
    for (const auto& l : layout.passage_labels) labels.push_back(l.c_str());
    check(nc_put_var_string(ncid_, v, labels.data()), "write coordinate passage");
    dims_["passage"] = d;
  }
  dims_["band"] = dims_["wavelength"];
  {
    int v = -1;
    const int d = dims_["wavelength"];
    check(nc_def_var(ncid_, "iso3095_limit", NC_DOUBLE, 1, &d, &v), "define iso3095_limit");
    const double fill = growth_output_fill;
    check(nc_def_var_fill(ncid_, v, 0, &fill), "fill value of iso3095_limit");
    const char* u = "dB";
    const char* ln = "ISO 3095 limit spectrum level of the band, dB re 1 um";
    check(nc_put_att_text(ncid_, v, "units", std::strlen(u), u), "units of iso3095_limit");
    check(nc_put_att_text(ncid_, v, "long_name", std::strlen(ln), ln), "long_name of iso3095_limit");
    check(nc_put_var_double(ncid_, v, layout.iso3095_limit.data()), "write iso3095_limit");
  }
  auto vars = layout.variables;
  vars.push_back({complete_name, "1", "1 once every variable of the generation is written", {}});
  for (const auto& var : vars) {
    std::vector<int> ids = {gdim};
    std::vector<std::size_t> chunk = {1};
    for (const auto& d : var.dimensions) {
      ids.push_back(dims_.at(d));
      std::size_t len = 0;
      check(nc_inq_dimlen(ncid_, dims_.at(d), &len), "length of " + d);
      chunk.push_back(std::max<std::size_t>(len, 1));
    }
    int v = -1;
    check(nc_def_var(ncid_, var.name.c_str(), NC_DOUBLE, int(ids.size()), ids.data(), &v), "define " + var.name);
    check(nc_def_var_chunking(ncid_, v, NC_CHUNKED, chunk.data()), "chunking of " + var.name);
    if (var.dimensions.size() >= 2) check(nc_def_var_deflate(ncid_, v, 1, 1, 1), "deflate of " + var.name);
    check(nc_put_att_text(ncid_, v, "units", var.units.size(), var.units.c_str()), "units of " + var.name);
    check(nc_put_att_text(ncid_, v, "long_name", var.long_name.size(), var.long_name.c_str()),
          "long_name of " + var.name);
  }
  check(nc_enddef(ncid_), "end of definitions");
  publish(partial, nullptr);
}

GrowthOutput::GrowthOutput(const std::string& path, const GrowthFileLayout& layout) : path_(path), layout_(layout) {
  check(nc_open(path.c_str(), NC_NOWRITE, &ncid_), "cannot open the growth file to resume");
  for (const char* d : {"generation", "x", "s", "wavelength", "passage"}) {
    int id = -1;
    check(nc_inq_dimid(ncid_, d, &id), std::string("dimension ") + d + " (not a wtsim growth file?)");
    dims_[d] = id;
  }
  dims_["band"] = dims_["wavelength"];
  for (const auto& v : layout.variables) {
    int id = -1;
    check(nc_inq_varid(ncid_, v.name.c_str(), &id), "variable " + v.name);
  }
}

void GrowthOutput::ensure_open() const {
  if (ncid_ < 0) check(nc_open(path_.c_str(), NC_NOWRITE, &ncid_), "cannot reopen the growth file");
}

void GrowthOutput::modify(const std::function<void()>& change) {
  // A kill inside an HDF5 write can leave the file unreadable, so the file itself is never
  // written: the change goes to the shadow copy, which is made durable and renamed over the file
  // (atomic), so the file is always the old or the new version. The replaced version becomes the
  // next shadow (a hard link keeps it), one change behind: the next update first repeats the
  // lagging change on it and then makes its own — two records written instead of the whole file
  // copied (docs/performance.md: the copy grew to most of the loop's time on a 6 m section).
  // Only a shadow this process made is trusted: after a restart the first update copies the file.
  close();
  const std::string shadow = path_ + ".partial";
  // until the shadow is again the replaced version, no shadow is trusted (an exception below
  // leaves it half-changed)
  const auto lagging = std::move(lagging_change_);
  lagging_change_ = nullptr;
  if (lagging && nc_open(shadow.c_str(), NC_WRITE, &ncid_) == NC_NOERR) {
    lagging();
  } else {
    std::error_code ec;
    std::filesystem::copy_file(path_, shadow, std::filesystem::copy_options::overwrite_existing, ec);
    if (ec) throw OutputError(shadow + ": cannot copy the growth file for the update: " + ec.message());
    check(nc_open(shadow.c_str(), NC_WRITE, &ncid_), "cannot open the update copy " + shadow);
  }
  change();
  publish(shadow, &change);
}

void GrowthOutput::publish(const std::string& partial, const std::function<void()>* change) {
  close();
  std::error_code ec;
  const int fd = ::open(partial.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    if (fd >= 0) ::close(fd);
    throw OutputError(partial + ": cannot sync the update copy: " + std::strerror(errno));
  }
  ::close(fd);
  // keep the version about to be replaced (no hard links on this file system: copy next time)
  const std::string previous = path_ + ".previous";
  std::filesystem::remove(previous, ec);
  const bool kept = change != nullptr && std::filesystem::exists(path_) &&
                    (std::filesystem::create_hard_link(path_, previous, ec), !ec);
  std::filesystem::rename(partial, path_, ec);
  if (ec) throw OutputError(path_ + ": cannot replace the growth file by its update: " + ec.message());
  if (kept && (std::filesystem::rename(previous, partial, ec), !ec)) lagging_change_ = *change;
}

GrowthOutput::~GrowthOutput() {
  if (ncid_ >= 0) nc_close(ncid_);
  if (lagging_change_) {  // the shadow is a whole second copy: not left behind by a clean end
    std::error_code ec;
    std::filesystem::remove(path_ + ".partial", ec);
  }
}

void GrowthOutput::write(std::size_t g, const GenerationRecord& record) {
  modify([this, g, record] { write_record(g, record); });  // by value: repeated on the next shadow
}

void GrowthOutput::write_record(std::size_t g, const GenerationRecord& record) {
  auto vars = layout_.variables;
  for (const auto& var : vars) {
    const auto it = record.find(var.name);
    if (it == record.end()) throw std::logic_error("growth record lacks " + var.name);
    int v = -1;
    check(nc_inq_varid(ncid_, var.name.c_str(), &v), "variable " + var.name);
    std::vector<std::size_t> start = {g}, count = {1};
    std::size_t n = 1;
    for (std::size_t len : shape(var)) start.push_back(0), count.push_back(len), n *= len;
    if (it->second.size() != n) throw std::logic_error("growth record " + var.name + ": wrong size");
    check(nc_put_vara_double(ncid_, v, start.data(), count.data(), it->second.data()), "write " + var.name);
  }
  check(nc_sync(ncid_), "sync");  // every variable on disk before the generation counts as complete
  int v = -1;
  check(nc_inq_varid(ncid_, complete_name, &v), "variable generation_complete");
  const double one = 1.0;
  const std::size_t start = g;
  check(nc_put_var1_double(ncid_, v, &start, &one), "write generation_complete");
}

std::size_t GrowthOutput::completed_generations() const {
  ensure_open();
  int v = -1;
  check(nc_inq_varid(ncid_, complete_name, &v), "variable generation_complete");
  std::size_t n = 0;
  check(nc_inq_dimlen(ncid_, dims_.at("generation"), &n), "length of generation");
  std::vector<double> flags(n);
  if (n > 0) check(nc_get_var_double(ncid_, v, flags.data()), "read generation_complete");
  std::size_t k = 0;
  while (k < n && flags[k] == 1.0) ++k;
  return k;
}

GenerationRecord GrowthOutput::read(std::size_t g) const {
  ensure_open();
  GenerationRecord r;
  for (const auto& var : layout_.variables) {
    int v = -1;
    check(nc_inq_varid(ncid_, var.name.c_str(), &v), "variable " + var.name);
    std::vector<std::size_t> start = {g}, count = {1};
    std::size_t n = 1;
    for (std::size_t len : shape(var)) start.push_back(0), count.push_back(len), n *= len;
    std::vector<double> data(n);
    check(nc_get_vara_double(ncid_, v, start.data(), count.data(), data.data()), "read " + var.name);
    r[var.name] = std::move(data);
  }
  return r;
}

void GrowthOutput::set_attribute(const std::string& name, const std::string& value) {
  set_attributes({{name, value}});
}

void GrowthOutput::set_attributes(const std::vector<std::pair<std::string, std::string>>& attributes) {
  modify([this, attributes] {
    for (const auto& [name, value] : attributes)
      check(nc_put_att_text(ncid_, NC_GLOBAL, name.c_str(), value.size(), value.c_str()), "attribute " + name);
  });
}

std::string GrowthOutput::attribute(const std::string& name) const {
  ensure_open();
  std::size_t len = 0;
  if (nc_inq_attlen(ncid_, NC_GLOBAL, name.c_str(), &len) != NC_NOERR) return "";
  std::string value(len, '\0');
  check(nc_get_att_text(ncid_, NC_GLOBAL, name.c_str(), value.data()), "attribute " + name);
  return value;
}

void GrowthOutput::close() {
  if (ncid_ < 0) return;
  check(nc_sync(ncid_), "sync");
  const int id = ncid_;
  ncid_ = -1;
  check(nc_close(id), "close");
}

}  // namespace wtsim::io

#pragma once
/// Read access to NetCDF files written by wtsim (and any netCDF-4 file): variables as doubles,
/// text attributes, dimension lengths. Used by post-processing commands and the tests.
#include <map>
#include <span>
#include <string>
#include <vector>

namespace wtsim::io {

class NetcdfReader {
 public:
  explicit NetcdfReader(const std::string& path);
  ~NetcdfReader();
  NetcdfReader(const NetcdfReader&) = delete;
  NetcdfReader& operator=(const NetcdfReader&) = delete;

  [[nodiscard]] bool has_variable(const std::string& name) const;
  /// Names of all variables of the root group, in definition order.
  [[nodiscard]] std::vector<std::string> variable_names() const;
  /// All values of a numeric variable, row-major, as double.
  [[nodiscard]] std::vector<double> read(const std::string& name) const;
  /// The same into `out`, which must hold exactly the variable's values (no copy: the modal
  /// cache reads its bases straight into their matrices).
  void read_into(const std::string& name, std::span<double> out) const;
  /// true if the variable is stored through the deflate filter
  [[nodiscard]] bool deflated(const std::string& name) const;
  /// Lengths of the variable's dimensions, in order.
  [[nodiscard]] std::vector<std::size_t> shape(const std::string& name) const;
  [[nodiscard]] std::vector<std::string> dimension_names(const std::string& name) const;
  /// Text attribute of a variable ("" for a global attribute); throws if missing.
  [[nodiscard]] std::string attribute(const std::string& variable, const std::string& name) const;
  [[nodiscard]] std::size_t dimension_length(const std::string& name) const;
  /// Values of a string coordinate variable (e.g. wheel = "left", "right").
  [[nodiscard]] std::vector<std::string> read_strings(const std::string& name) const;

 private:
  int var_id(const std::string& name) const;
  std::size_t length_of_dimension(int dimension_id) const;
  std::string path_;
  int ncid_ = -1;
  /// Dimension lengths asked so far: for an unlimited dimension netCDF-4 scans the extent of
  /// every variable on each query (a member file has ~120), which dominated `sweep collect`;
  /// the file is open read-only, so a length does not change while the reader lives.
  mutable std::map<int, std::size_t> dimension_lengths_;
};

}  // namespace wtsim::io

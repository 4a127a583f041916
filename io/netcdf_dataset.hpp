#pragma once
/// Writer for small, non-time-series NetCDF-4 files (contact geometry tables, contact patch
/// maps, strip studies, spectra): coordinate dimensions, labelled string dimensions, variables
/// given whole, with `units` and `long_name` on every variable and CF global attributes.
#include <string>
#include <vector>

namespace wtsim::io {

class NetcdfDataset {
 public:
  /// Creates the file (netCDF-4); refuses to replace an existing file unless overwrite, and
  /// any of `inputs` (io/output_file.hpp). Any failed write throws OutputError with the real
  /// cause (errno text) and removes the incomplete file.
  NetcdfDataset(const std::string& path, bool overwrite, const std::string& title,
                const std::vector<std::string>& inputs = {});
  ~NetcdfDataset();
  NetcdfDataset(const NetcdfDataset&) = delete;
  NetcdfDataset& operator=(const NetcdfDataset&) = delete;

  /// A dimension with a numeric coordinate variable of the same name.
  void add_coordinate(const std::string& name, const std::vector<double>& values, const std::string& units,
                      const std::string& long_name);
  /// A dimension with a string coordinate variable (e.g. wheel = "left", "right").
  void add_labels(const std::string& name, const std::vector<std::string>& labels, const std::string& long_name);
  /// A dimension without coordinate values (e.g. an index of cells).
  void add_dimension(const std::string& name, std::size_t length);
  /// A double variable over existing dimensions (row-major data, size = product of lengths).
  /// `deflate` = false stores it plain (contiguous): for large arrays that are read back often
  /// and hardly compress (modal shapes: inflating them was a fifth of a cached run's set-up).
  void add_variable(const std::string& name, const std::vector<std::string>& dimensions,
                    const std::vector<double>& data, const std::string& units, const std::string& long_name,
                    bool deflate = true);
  /// A string variable over existing dimensions (row-major), e.g. a status per sweep member.
  void add_string_variable(const std::string& name, const std::vector<std::string>& dimensions,
                           const std::vector<std::string>& data, const std::string& long_name);
  /// Text attribute of an existing variable (e.g. CF `coordinates`).
  void set_variable_attribute(const std::string& variable, const std::string& name, const std::string& value);
  void set_attribute(const std::string& name, const std::string& value);
  void set_attribute(const std::string& name, double value);
  void close();
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  int dimension_id(const std::string& name, std::size_t* length);
  std::vector<int> dimension_ids(const std::string& variable, const std::vector<std::string>& dimensions,
                                 std::size_t expected_size);
  void check(int status, const std::string& what);
  std::string path_;
  int ncid_ = -1;
};

}  // namespace wtsim::io

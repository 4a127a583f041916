#pragma once
/// The NetCDF-4 (CF) file of `wtsim grow` (docs/growth.md "Output"): dimension `generation`
/// unlimited, fixed dimensions x, s, band, passage; one record per generation written whole,
/// with `generation_complete` set last. Every change after the creation is made on a shadow copy
/// (`<file>.partial`) that is synced and renamed over the file, so a run killed at any point
/// (also inside a write) leaves the file as it was before or after the change: every completed
/// generation readable, and `--resume` restarts after the last complete one. The replaced
/// version is kept as the next shadow and brought up to date by repeating the one change it
/// lacks, so an update costs two records, not a copy of the file (GrowthOutput::modify). The
/// replaced version is reused, so a reader that holds the file open across an update sees its
/// file change: readers reopen the file after each generation.
#include <functional>
#include <map>
#include <utility>
#include <string>
#include <vector>

namespace wtsim::io {

/// A per-generation variable: its dimensions after `generation` (subset of x, s, band, passage).
struct GrowthVariable {
  std::string name, units, long_name;
  std::vector<std::string> dimensions;
};

struct GrowthFileLayout {
  std::vector<double> x;           ///< m, grid cell centres along the section
  std::vector<double> s;           ///< m, lateral cell centres
  std::vector<double> wavelength;  ///< m, one-third-octave band centres
  /// ISO 3095 limit level per band, dB re 1 µm (growth_output_fill where ISO 3095 gives none)
  std::vector<double> iso3095_limit;
  std::vector<std::string> passage_labels;
  std::vector<GrowthVariable> variables;
};

constexpr double growth_output_fill = -999.0;  ///< _FillValue of iso3095_limit

/// Values of one generation: variable name → data (row-major over its dimensions).
using GenerationRecord = std::map<std::string, std::vector<double>>;

class GrowthOutput {
 public:
  /// New file (refuses to replace an existing one unless overwrite).
  GrowthOutput(const std::string& path, const GrowthFileLayout& layout, bool overwrite);
  /// Existing file, opened for appending (resume); the layout's variables must all exist.
  GrowthOutput(const std::string& path, const GrowthFileLayout& layout);
  ~GrowthOutput();
  GrowthOutput(const GrowthOutput&) = delete;
  GrowthOutput& operator=(const GrowthOutput&) = delete;

  /// Writes generation g (every layout variable must be in the record), then marks it complete
  /// (on a copy, renamed over the file).
  void write(std::size_t g, const GenerationRecord& record);
  /// Number of leading generations marked complete.
  [[nodiscard]] std::size_t completed_generations() const;
  [[nodiscard]] GenerationRecord read(std::size_t g) const;
  void set_attribute(const std::string& name, const std::string& value);
  /// Several attributes in one update of the file.
  void set_attributes(const std::vector<std::pair<std::string, std::string>>& attributes);
  [[nodiscard]] std::string attribute(const std::string& name) const;  ///< "" if missing
  void close();
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  void check(int status, const std::string& what) const;
  void modify(const std::function<void()>& change);
  /// Closes the update copy, syncs it and renames it over the file; with the change just made
  /// (nullptr at creation) the replaced version is kept as the next shadow.
  void publish(const std::string& partial, const std::function<void()>* change);
  void write_record(std::size_t g, const GenerationRecord& record);
  std::vector<std::size_t> shape(const GrowthVariable& v) const;
  std::string path_;
  GrowthFileLayout layout_;
  /// open for writing only on the update copy (modify); read-only otherwise, reopened on demand
  mutable int ncid_ = -1;
  /// the last change, which the shadow (the replaced version of the file) lacks; empty: no
  /// trusted shadow (the next update copies the file)
  std::function<void()> lagging_change_;
  void ensure_open() const;
  std::map<std::string, int> dims_;
};

}  // namespace wtsim::io

#pragma once
/// Case files (TOML): parsing against the schema (io/parameter_schema.hpp), validation with
/// errors that point at the user's file, `--set key=value` overrides, the resolved case with
/// every default filled in, its canonical text and SHA-256.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "io/parameter_schema.hpp"

namespace wtsim::io {

struct SourceLocation {
  std::string file;  ///< case file path, "--set" for an override, "" for a default
  int line = 0;
  int column = 0;
  [[nodiscard]] std::string str() const;  ///< "file:line:column"
};

/// One entry of a table array ([[growth.traffic]]): every key of the section with its value
/// (schema default when not given). Keys are the leaf names ("speed").
struct TableEntry {
  std::string section;  ///< e.g. "growth.traffic"
  int index = 0;        ///< 0-based position in the file
  std::map<std::string, ParameterValue> values;
  std::map<std::string, SourceLocation> locations;
  [[nodiscard]] double real(const std::string& leaf) const;
  [[nodiscard]] long long integer(const std::string& leaf) const;
  [[nodiscard]] bool is_set(const std::string& leaf) const { return locations.count(leaf) != 0; }
};

class CaseParameters {
 public:
  [[nodiscard]] const ParameterValue& value(const std::string& key) const;
  [[nodiscard]] double real(const std::string& key) const;
  [[nodiscard]] long long integer(const std::string& key) const;
  [[nodiscard]] bool boolean(const std::string& key) const;
  [[nodiscard]] const std::string& text(const std::string& key) const;
  /// True if the key was given in the case file or by an override (not a default).
  [[nodiscard]] bool is_set(const std::string& key) const;
  [[nodiscard]] SourceLocation location(const std::string& key) const;

  /// Throws InputError for a constraint between parameters, pointing at where `key` was set.
  [[noreturn]] void reject(const std::string& key, const std::string& problem) const;

  /// Entries of a table-array section, in file order (empty when none was given).
  [[nodiscard]] const std::vector<TableEntry>& table_array(const std::string& section) const;
  /// Throws InputError for a problem of one entry's key, pointing at where it was set.
  [[noreturn]] void reject_entry(const TableEntry& entry, const std::string& leaf, const std::string& problem) const;

  /// Resolved case as TOML: sections and keys sorted, numbers with round-trip precision, no
  /// comments; the same text for the same parameters whatever the input file looked like.
  [[nodiscard]] std::string canonical_toml() const;
  [[nodiscard]] std::string sha256() const;

  std::string source_file;            ///< path of the case file ("" for the built-in default)
  std::string source_text;            ///< raw text of the case file
  std::vector<std::string> overrides; ///< the --set arguments, in order

 private:
  friend class CaseBuilder;
  std::map<std::string, ParameterValue> values_;
  std::map<std::string, SourceLocation> locations_;
  std::map<std::string, std::vector<TableEntry>> table_arrays_;
};

/// Loads and validates a case file, then applies `--set key=value` overrides (values in TOML
/// syntax; bare words accepted for text parameters). All problems are reported at once in one
/// InputError.
CaseParameters load_case(const std::string& path, const std::vector<std::string>& overrides = {});
/// Same for TOML text (name is used in messages in place of a file path).
CaseParameters parse_case_text(std::string_view text, const std::string& name,
                               const std::vector<std::string>& overrides = {});
/// The files a case reads: the case file itself and every existing file a text parameter names
/// (profiles, roughness, sleeper variations). Outputs must never replace them.
std::vector<std::string> case_input_files(const CaseParameters& c);
/// The first-run case: cases/quickstart.toml as compiled into the program, with overrides
/// (what `wtsim run` and `config --show` use without a CASE argument).
CaseParameters quickstart_case(const std::vector<std::string>& overrides = {});
/// The name quickstart_case() carries in messages and in the output's case_file attribute.
inline constexpr const char* quickstart_case_name = "(built-in cases/quickstart.toml)";
/// The built-in default case (all defaults) with overrides.
CaseParameters default_case(const std::vector<std::string>& overrides = {});

/// A complete, commented case file: every key with its description, unit, range and default.
std::string case_template();
/// The case-file reference as Markdown tables (docs/case-files.md is this text).
std::string case_reference_markdown();

}  // namespace wtsim::io

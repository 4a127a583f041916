#pragma once
// The small growth case of the CLI tests (tests/data/growth_small.toml), as text, with optional
// edits: each (after, insert) pair inserts `insert` on a new line after the first line `after`.
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace wtsim::test {

inline std::string small_growth_case(const std::vector<std::pair<std::string, std::string>>& inserts = {}) {
  std::ifstream f(WTSIM_SOURCE_DIR "/tests/data/growth_small.toml");
  std::stringstream ss;
  ss << f.rdbuf();
  std::string text = ss.str();
  if (text.empty()) throw std::runtime_error("tests/data/growth_small.toml missing");
  for (const auto& [after, insert] : inserts) {
    const auto at = text.find(after + "\n");
    if (at == std::string::npos) throw std::runtime_error("small growth case: no line " + after);
    text.insert(at + after.size() + 1, insert + "\n");
  }
  return text;
}

}  // namespace wtsim::test

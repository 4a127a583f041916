#include "io/roughness_file.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "io/input_error.hpp"
#include "io/input_file.hpp"

namespace wtsim::io {

RoughnessSamples read_roughness_file(const std::string& path, double height_scale) {
  std::ifstream in = open_input_file(path, "roughness file (excitation.measured.file)");
  RoughnessSamples s;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    for (char& c : line)
      if (c == ',' || c == ';' || c == '\t') c = ' ';
    std::istringstream ls(line);
    std::string a, b, extra;
    if (!(ls >> a)) continue;
    const std::string where = path + ":" + std::to_string(number) + ": error: ";
    if (!(ls >> b) || (ls >> extra)) throw InputError(where + "expected two columns (X in m, r)");
    char *ea = nullptr, *eb = nullptr;
    const double x = std::strtod(a.c_str(), &ea), r = std::strtod(b.c_str(), &eb);
    if (*ea || *eb || !std::isfinite(x) || !std::isfinite(r)) throw InputError(where + "not two finite numbers");
    if (!s.x.empty() && !(x > s.x.back()))
      throw InputError(where + "X must increase strictly (X = " + a + " after " + std::to_string(s.x.back()) + ")");
    s.x.push_back(x);
    s.r.push_back(r * height_scale);
  }
  if (s.x.size() < 4) throw InputError(path + ": error: a roughness file needs at least 4 points");
  return s;
}

}  // namespace wtsim::io

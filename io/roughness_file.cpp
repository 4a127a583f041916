#include "io/roughness_file.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "io/input_error.hpp"
#include "io/parameter_schema.hpp"

namespace wtsim::io {

RoughnessSamples read_roughness_file(const std::string& path, double height_scale) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": error: cannot open the roughness file");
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
  // Rail roughness is micrometres to a millimetre or two: a peak beyond the largest amplitude a
  // case may give a sinusoid is a file in µm or mm read as metres.
  const double limit = find_parameter("excitation.sinusoid.amplitude")->max->value;
  std::size_t peak = 0;
  for (std::size_t i = 0; i < s.r.size(); ++i)
    if (std::abs(s.r[i]) > std::abs(s.r[peak])) peak = i;
  if (std::abs(s.r[peak]) > limit) {
    std::ostringstream msg;
    msg << path << ": error: implausible roughness: |r| = " << std::abs(s.r[peak]) << " m at X = " << s.x[peak]
        << " m (after excitation.measured.height_scale = " << height_scale << ") exceeds " << limit
        << " m; r must be in metres: for a file in micrometres set excitation.measured.height_scale = 1e-6 "
           "(mm: 1e-3)";
    throw InputError(msg.str());
  }
  return s;
}

}  // namespace wtsim::io

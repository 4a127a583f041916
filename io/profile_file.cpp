#include "io/profile_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "io/input_error.hpp"
#include "io/input_file.hpp"

namespace wtsim::io {
namespace {

struct RawPoint {
  double y, z;
  int line;
};

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  std::ostringstream os;
  os << path;
  if (line > 0) os << ":" << line;
  os << ": " << what;
  throw InputError(os.str());
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

double parse_number(const std::string& path, int line, const std::string& text, const std::string& what) {
  std::size_t pos = 0;
  double v = 0;
  try {
    v = std::stod(text, &pos);
  } catch (const std::exception&) {
    fail(path, line, what + ": '" + text + "' is not a number");
  }
  if (trim(text.substr(pos)).size() != 0) fail(path, line, what + ": '" + text + "' is not a number");
  if (!std::isfinite(v)) fail(path, line, what + " is not finite ('" + text + "')");
  return v;
}

/// Parse "y z [weight]" from a data line; returns false for an empty line.
bool parse_point(const std::string& path, int line, const std::string& text, RawPoint& p) {
  std::istringstream is(text);
  std::vector<std::string> tok;
  std::string t;
  while (is >> t) tok.push_back(t);
  if (tok.empty()) return false;
  if (tok.size() < 2 || tok.size() > 3) {
    fail(path, line, "expected 2 columns 'y z' (optionally a weight), found " + std::to_string(tok.size()));
  }
  p.y = parse_number(path, line, tok[0], "y");
  p.z = parse_number(path, line, tok[1], "z");
  p.line = line;
  return true;
}

/// Strictly monotonic in y (either direction); descending profiles are reversed to ascending.
void check_points(const std::string& path, std::vector<RawPoint>& pts, double to_mm) {
  if (pts.size() < 4) {
    fail(path, pts.empty() ? 0 : pts.back().line,
         "profile has " + std::to_string(pts.size()) + " points after processing, at least 4 are needed");
  }
  const bool ascending = pts[1].y > pts[0].y;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (pts[i].y == pts[i - 1].y) {
      std::ostringstream os;
      os << "duplicated lateral coordinate y = " << pts[i].y * to_mm << " mm (also on line " << pts[i - 1].line << ")";
      fail(path, pts[i].line, os.str());
    }
    if ((pts[i].y > pts[i - 1].y) != ascending) {
      std::ostringstream os;
      os << "lateral coordinate not monotonic: y = " << pts[i].y * to_mm << " mm follows y = " << pts[i - 1].y * to_mm
         << " mm (line " << pts[i - 1].line << ") in a profile that is " << (ascending ? "increasing" : "decreasing")
         << " in y (after mirroring/inversion); the profile must be single-valued in y";
      fail(path, pts[i].line, os.str());
    }
  }
  if (!ascending) std::reverse(pts.begin(), pts.end());
}

ProfilePoints finish(std::vector<RawPoint>& pts, double scale_to_m, int type, std::string comment) {
  ProfilePoints out;
  out.type = type;
  out.comment = std::move(comment);
  for (const RawPoint& p : pts) {
    out.y.push_back(p.y * scale_to_m);
    out.z.push_back(p.z * scale_to_m);
  }
  return out;
}

ProfilePoints read_plain(const std::string& path, std::ifstream& in) {
  std::vector<RawPoint> pts;
  std::string line;
  int ln = 0;
  while (std::getline(in, line)) {
    ++ln;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line = line.substr(0, hash);
    RawPoint p{};
    if (parse_point(path, ln, line, p)) pts.push_back(p);
  }
  check_points(path, pts, 1.0);
  return finish(pts, 1e-3, -1, "");
}

struct Key {
  std::string value;
  int line;
};

ProfilePoints read_simpack(const std::string& path, std::ifstream& in) {
  static const char* spline_keys[] = {"approx.smooth", "file",      "file.mtime",  "comment",     "type",
                                      "point.dist.min", "shift.y",  "shift.z",     "rotate",      "bound.y.min",
                                      "bound.y.max",   "bound.z.min", "bound.z.max", "mirror.y",  "mirror.z",
                                      "inversion",     "units.len", "units.ang",   "units.len.f", "units.ang.f"};
  std::map<std::string, Key> header, spline;
  std::vector<RawPoint> pts;
  std::string section;  // "", header, spline, point
  bool saw_point = false;
  std::string line;
  int ln = 0;
  while (std::getline(in, line)) {
    ++ln;
    // '!' starts a comment, except inside a quoted string value
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (line[i] == '\'') quoted = !quoted;
      if (line[i] == '!' && !quoted) {
        line = line.substr(0, i);
        break;
      }
    }
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (t.size() > 6 && t.compare(t.size() - 6, 6, ".begin") == 0) {
      const std::string name = t.substr(0, t.size() - 6);
      if (name == "header" && section.empty()) section = "header";
      else if (name == "spline" && section.empty()) section = "spline";
      else if (name == "point" && section == "spline") { section = "point"; saw_point = true; }
      else fail(path, ln, "unexpected block '" + t + "'");
      continue;
    }
    if (t.size() > 4 && t.compare(t.size() - 4, 4, ".end") == 0) {
      const std::string name = t.substr(0, t.size() - 4);
      if (name == section) section = (name == "point") ? "spline" : "";
      else fail(path, ln, "'" + t + "' does not close the open block '" + section + "'");
      continue;
    }
    const auto eq = t.find('=');
    if (section == "point") {
      if (eq != std::string::npos) fail(path, ln, "key assignment inside point.begin ... point.end");
      RawPoint p{};
      if (parse_point(path, ln, t, p)) pts.push_back(p);
      continue;
    }
    if (eq == std::string::npos) fail(path, ln, "expected 'key = value' or a block marker, found '" + t + "'");
    const std::string k = trim(t.substr(0, eq)), v = trim(t.substr(eq + 1));
    if (section == "header") {
      if (k != "version" && k != "type") fail(path, ln, "unknown header key '" + k + "'");
      header[k] = {v, ln};
    } else if (section == "spline") {
      if (std::find_if(std::begin(spline_keys), std::end(spline_keys), [&](const char* s) { return k == s; }) ==
          std::end(spline_keys))
        fail(path, ln, "unknown spline key '" + k + "'");
      spline[k] = {v, ln};
    } else {
      fail(path, ln, "key '" + k + "' outside header/spline blocks");
    }
  }
  if (!section.empty()) fail(path, ln, "block '" + section + "' is not closed at the end of the file");
  if (!saw_point) fail(path, 0, "no point.begin ... point.end block");

  auto num = [&](const char* k, double def) {
    auto it = spline.find(k);
    return it == spline.end() ? def : parse_number(path, it->second.line, it->second.value, k);
  };
  auto flag = [&](const char* k) {
    auto it = spline.find(k);
    if (it == spline.end()) return false;
    const double v = parse_number(path, it->second.line, it->second.value, k);
    if (v != 0.0 && v != 1.0) fail(path, it->second.line, std::string(k) + " = " + it->second.value + ", expected 0 or 1");
    return v == 1.0;
  };
  int type = -1;
  if (auto it = header.find("type"); it != header.end()) {
    const double v = parse_number(path, it->second.line, it->second.value, "type");
    if (v != 0.0 && v != 1.0) fail(path, it->second.line, "header type = " + it->second.value + ", expected 0 (rail) or 1 (wheel)");
    type = static_cast<int>(v);
  }
  // Units: units.len.f = l[user]/l[m]; a named unit must agree with it.
  const double len_f = num("units.len.f", 1000.0);
  const double ang_f = num("units.ang.f", 1.0);
  if (!(len_f > 0.0)) fail(path, spline["units.len.f"].line, "units.len.f must be > 0 (user length units per metre)");
  if (!(ang_f > 0.0)) fail(path, spline["units.ang.f"].line, "units.ang.f must be > 0 (user angle units per radian)");
  if (auto it = spline.find("units.len"); it != spline.end()) {
    static const std::map<std::string, double> known = {{"'m'", 1.0}, {"'cm'", 100.0}, {"'mm'", 1000.0}, {"'in'", 1.0 / 0.0254}};
    auto u = known.find(it->second.value);
    if (u == known.end()) fail(path, it->second.line, "unknown length unit " + it->second.value + " (known: 'm', 'cm', 'mm', 'in')");
    if (std::abs(u->second / len_f - 1.0) > 1e-9) {
      std::ostringstream os;
      os << "units.len = " << it->second.value << " contradicts units.len.f = " << len_f;
      fail(path, it->second.line, os.str());
    }
  }
  if (auto it = spline.find("units.ang"); it != spline.end()) {
    const std::string& v = it->second.value;
    if (v != "'rad'" && v != "'deg'") fail(path, it->second.line, "unknown angle unit " + v + " (known: 'rad', 'deg')");
    const double expect = v == "'rad'" ? 1.0 : 180.0 / M_PI;
    if (std::abs(expect / ang_f - 1.0) > 1e-6) {
      std::ostringstream os;
      os << "units.ang = " << v << " contradicts units.ang.f = " << ang_f;
      fail(path, it->second.line, os.str());
    }
  }
  std::string comment;
  if (auto it = spline.find("comment"); it != spline.end()) {
    comment = it->second.value;
    if (comment.size() >= 2 && comment.front() == '\'' && comment.back() == '\'') comment = comment.substr(1, comment.size() - 2);
  }

  // Processing in SIMPACK order (all still in user length units).
  const double dmin = num("point.dist.min", 0.0);
  if (dmin > 1e-12 && !pts.empty()) {
    std::vector<RawPoint> kept{pts.front()};
    for (std::size_t i = 1; i < pts.size(); ++i)
      if (std::abs(pts[i].y - kept.back().y) > dmin) kept.push_back(pts[i]);
    pts.swap(kept);
  }
  const double sy = num("shift.y", 0.0), sz = num("shift.z", 0.0);
  const double rot = num("rotate", 0.0) / ang_f;
  const double c = std::cos(rot), s = std::sin(rot);
  for (RawPoint& p : pts) {
    const double y = p.y + sy, z = p.z + sz;
    p.y = c * y - s * z;
    p.z = s * y + c * z;
  }
  const double ymin = num("bound.y.min", 1.0), ymax = num("bound.y.max", 0.0);
  if (ymin < ymax) {
    pts.erase(std::remove_if(pts.begin(), pts.end(), [&](const RawPoint& p) { return p.y < ymin || p.y > ymax; }), pts.end());
  }
  const double zmin = num("bound.z.min", 1.0), zmax = num("bound.z.max", 0.0);
  if (zmin < zmax) {
    for (RawPoint& p : pts) p.z = std::clamp(p.z, zmin, zmax);
  }
  if (flag("mirror.y")) for (RawPoint& p : pts) p.y = -p.y;
  if (flag("mirror.z")) for (RawPoint& p : pts) p.z = -p.z;
  if (flag("inversion")) std::reverse(pts.begin(), pts.end());
  check_points(path, pts, 1000.0 / len_f);
  return finish(pts, 1.0 / len_f, type, comment);
}

}  // namespace

ProfilePoints read_profile_file(const std::string& path, const std::string& role) {
  std::ifstream in = open_input_file(path, role);
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  if (ext == "prw" || ext == "prr") return read_simpack(path, in);
  return read_plain(path, in);
}

}  // namespace wtsim::io

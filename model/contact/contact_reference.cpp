#include "model/contact/contact_reference.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace wtsim::contact {
namespace {

// Linear interpolation of the interface slope at s (the table's s-grid is uniform).
double slope_at(const ContactGapView& gap, double s) {
  const auto& g = gap.s;
  const std::size_t n = g.size();
  const double step = (g[n - 1] - g[0]) / double(n - 1);
  const double x = std::clamp((s - g[0]) / step, 0.0, double(n - 1));
  const std::size_t i = std::min(std::size_t(x), n - 2);
  const double w = x - double(i);
  return (1.0 - w) * gap.surface_slope[i] + w * gap.surface_slope[i + 1];
}

}  // namespace

ContactReference parse_contact_reference(std::string_view text) {
  if (text == "point") return ContactReference::point;
  if (text == "patch") return ContactReference::patch;
  throw std::invalid_argument("contact reference '" + std::string(text) + "': expected \"point\" or \"patch\"");
}

const char* to_string(ContactReference r) { return r == ContactReference::patch ? "patch" : "point"; }

ContactReferencePoint contact_reference(ContactReference kind, const ContactGapView& gap,
                                        const ContactPatchField& field) {
  ContactReferencePoint ref;
  ref.contact_angle = gap.contact_angle;
  if (kind == ContactReference::point) return ref;
  if (field.n_patches == 0 || gap.surface_slope.size() != gap.s.size() || gap.s.size() < 2) return ref;
  const int nc = field.cells_per_strip();
  double load = 0.0, moment_s = 0.0, sum_sin = 0.0, sum_cos = 0.0;
  for (int j = 0; j < field.n_strips(); ++j) {
    double strip_load = 0.0;
    for (int k = 0; k < nc; ++k) {
      const int c = j * nc + k;
      strip_load += field.pressure[std::size_t(c)] * field.cell_dx[std::size_t(c)];
    }
    strip_load *= field.strip_width[std::size_t(j)];
    if (!(strip_load > 0.0)) continue;
    const double s = field.strip_s[std::size_t(j)];
    const double theta = std::atan(slope_at(gap, s));
    load += strip_load;
    moment_s += strip_load * s;
    sum_sin += strip_load * std::sin(theta);
    sum_cos += strip_load * std::cos(theta);
  }
  if (!(load > 0.0)) return ref;
  ref.angle_offset = std::atan2(sum_sin, sum_cos);
  ref.contact_angle = gap.contact_angle + ref.angle_offset;
  ref.s = moment_s / load;
  return ref;
}

}  // namespace wtsim::contact

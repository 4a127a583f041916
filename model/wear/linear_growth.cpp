#include "model/wear/linear_growth.hpp"

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace wtsim::wear {
namespace {
constexpr double axles_per_rate_unit = 1e5;                 // growth rates in dB per 1e5 axles
const double db_per_neper = 20.0 / std::numbers::ln10;      // 20 log10(e)
}  // namespace

std::vector<double> lateral_weights(const PatchWearSensitivity& p) {
  std::vector<double> w(p.ns, 0.0);
  double total = 0.0;
  for (std::size_t i = 0; i < p.x.size(); ++i)
    for (std::size_t j = 0; j < p.ns; ++j) w[j] += p.rate[i * p.ns + j], total += p.rate[i * p.ns + j];
  if (!(total > 0.0)) throw std::runtime_error("linear growth model: the patch does not wear at the operating point");
  for (double& v : w) v /= total;
  return w;
}

std::complex<double> line_filter(const PatchWearSensitivity& p, const std::vector<double>& weights,
                                 const std::vector<double>& field, double k) {
  std::complex<double> sum = 0.0;
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    double column_sum = 0.0;
    for (std::size_t j = 0; j < p.ns; ++j) column_sum += weights[j] * field[i * p.ns + j];
    sum += column_sum * std::exp(std::complex<double>(0.0, -k * p.x[i]));
  }
  return sum * p.dx;
}

LinearGrowthPoint linear_growth_point(const LinearContact& c, const PatchWearSensitivity& wear,
                                      const std::vector<double>& weights, const Eigen::Matrix3cd& wheel_receptance,
                                      const Eigen::Matrix3cd& rail_receptance, double wavelength) {
  if (!(wavelength > 0.0) || !(c.speed > 0.0))
    throw std::invalid_argument("linear growth model: wavelength and speed must be > 0");
  using cd = std::complex<double>;
  LinearGrowthPoint out;
  out.wavelength = wavelength;
  const double k = 2.0 * std::numbers::pi / wavelength;
  out.frequency = c.speed / wavelength;
  const double w = k * c.speed;
  const Eigen::Matrix3cd G = wheel_receptance + rail_receptance;  // u = u_w − u_r = (G_w + G_r) F
  const Eigen::Matrix3cd tangent = c.stiffness.cast<cd>() + cd(0.0, w) * c.damping.cast<cd>();
  const Eigen::Vector3cd forcing = (-(c.stiffness * c.normal) * c.normal.z()).cast<cd>();  // (∂F/∂δ) n_z per unit r
  const Eigen::Vector3cd F = (Eigen::Matrix3cd::Identity() - tangent * G).partialPivLu().solve(forcing);
  const Eigen::Vector3cd u = G * F, v = cd(0.0, w) * u;
  const Eigen::Vector3cd n = c.normal.cast<cd>();
  out.normal_force = n.dot(F);  // conjugate-linear in the first argument: n is real
  out.approach = -n.dot(u) + c.normal.z();
  out.longitudinal_creepage = c.longitudinal.cast<cd>().dot(v) / c.speed;
  out.lateral_creepage = c.lateral.cast<cd>().dot(v) / c.speed;
  out.wear_from_approach = line_filter(wear, weights, wear.d_approach, k) * out.approach;
  out.wear_from_longitudinal = line_filter(wear, weights, wear.d_longitudinal, k) * out.longitudinal_creepage;
  out.wear_from_lateral = line_filter(wear, weights, wear.d_lateral, k) * out.lateral_creepage;
  out.transfer = out.wear_from_approach + out.wear_from_longitudinal + out.wear_from_lateral;
  out.growth_rate = growth_rate_db(out.transfer);
  return out;
}

double growth_rate_db(std::complex<double> transfer, double axles) {
  if (axles > 0.0) return 20.0 * std::log10(std::abs(1.0 - axles * transfer)) * axles_per_rate_unit / axles;
  return -db_per_neper * axles_per_rate_unit * transfer.real();
}

LinearGrowthPoint mean_point(const std::vector<LinearGrowthPoint>& points) {
  if (points.empty()) throw std::invalid_argument("linear growth model: no points to average");
  LinearGrowthPoint m = points.front();
  const auto avg = [&](std::complex<double> LinearGrowthPoint::*f) {
    std::complex<double> s = 0.0;
    for (const auto& p : points) s += p.*f;
    m.*f = s / double(points.size());
  };
  for (auto f : {&LinearGrowthPoint::normal_force, &LinearGrowthPoint::approach, &LinearGrowthPoint::longitudinal_creepage,
                 &LinearGrowthPoint::lateral_creepage, &LinearGrowthPoint::wear_from_approach,
                 &LinearGrowthPoint::wear_from_longitudinal, &LinearGrowthPoint::wear_from_lateral,
                 &LinearGrowthPoint::transfer})
    avg(f);
  m.growth_rate = growth_rate_db(m.transfer);
  return m;
}

}  // namespace wtsim::wear

#include "model/support/static_decay.hpp"

#include <cmath>
#include <stdexcept>

namespace wtsim::support {

double static_decay_wavenumber(double pad_stiffness, double ballast_stiffness, double bay, double youngs_modulus,
                               double second_moment) {
  if (!(pad_stiffness > 0 && ballast_stiffness > 0 && bay > 0 && youngs_modulus > 0 && second_moment > 0))
    throw std::invalid_argument("static_decay_wavenumber: stiffnesses, bay, E and I must be > 0");
  const double seat = pad_stiffness * ballast_stiffness / (pad_stiffness + ballast_stiffness);  // N/m, in series
  const double foundation = seat / bay;                                                           // N/m²
  return std::pow(foundation / (4.0 * youngs_modulus * second_moment), 0.25);
}

double periodic_image_error(double beta, double window_length) {
  return 2.0 * std::sqrt(2.0) / std::expm1(beta * window_length);
}

double minimum_window_length(double beta, double tolerance) {
  return std::log1p(2.0 * std::sqrt(2.0) / tolerance) / beta;
}

}  // namespace wtsim::support

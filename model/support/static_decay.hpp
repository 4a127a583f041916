#pragma once
/// How fast the static rail deflection under a wheel load decays along the track, and the
/// shortest cyclic window (DESIGN.md §3.1) whose periodic images of the load leave it unchanged.
/// The rail on its supports smeared over the bay is an Euler beam on a Winkler foundation:
///   w(x) ∝ e^{−β|x|} (cos βx + sin β|x|),   β = (s / (4 E I))^{1/4},
/// s = pad and ballast in series per rail seat / sleeper spacing (N/m²). In a window of length L
/// the load acts again at ±L, ±2L, …; the two nearest images add at most 2 √2 e^{−βL} of the
/// deflection under the load (|cos + sin| ≤ √2), the farther ones a geometric tail of that.
#include "model/support/support_parameters.hpp"

namespace wtsim::support {

/// β (1/m) for vertical (pad/ballast vertical, I = I_vertical) or lateral bending.
double static_decay_wavenumber(double pad_stiffness, double ballast_stiffness, double bay, double youngs_modulus,
                               double second_moment);
/// Bound on the relative change of the static deflection under the load by its periodic
/// images in a window of length L: Σ_{n≥1} 2 √2 e^{−nβL} = 2 √2 / (e^{βL} − 1).
double periodic_image_error(double beta, double window_length);
/// Shortest window with periodic_image_error ≤ tolerance: L = ln(1 + 2 √2 / tolerance) / β.
double minimum_window_length(double beta, double tolerance);

}  // namespace wtsim::support

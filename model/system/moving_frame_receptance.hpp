#pragma once
/// Point receptance of a time-invariant track in the moving frame (continuous support): the
/// frequency response of the track's constant operator, ẏ = J y + B F e^{iωt} ⇒
/// ŷ = (iω I − J)⁻¹ B F̂, for a force fixed in the moving frame (as the wheel's) at the probe's
/// point and x, and the displacement of that point, û = Φ(x) q̂. J carries the moving frame's
/// convective terms at the track's speed V (rail, layer), so this is the receptance of a load
/// moving at V — exact where TrackReceptance (V = 0, discrete supports) neglects the motion.
/// Discrete supports are time-varying in the moving frame (their forces are explicit, outside
/// J): this operator is then the unsupported rail and must not be used (the caller checks).
#include <vector>

#include <Eigen/Core>

#include "model/rail/rail_point_probe.hpp"
#include "model/system/track_system.hpp"

namespace wtsim::system {

/// 3 × 3 receptance matrices u/F (m N-1, the probe's axes) of rail `rail` at moving-frame x, one
/// per frequency (Hz, > 0). Throws std::invalid_argument for a discretely supported rail.
std::vector<Eigen::Matrix3cd> moving_frame_point_receptance(const TrackSystem& track, int rail,
                                                            const rail::RailPointProbe& probe, double x,
                                                            const std::vector<double>& frequencies);

}  // namespace wtsim::system

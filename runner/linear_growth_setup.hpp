#pragma once
/// The linear growth model (model/wear/linear_growth.hpp) of a growth case, evaluated from the
/// case's own model at the operating point of its first traffic entry (docs/growth.md "Linear
/// growth model"): the coupled model is built and brought to static equilibrium exactly as a
/// passage starts (runner/run_driver), then
///   * the contact tangent K = ∂F/∂u, C = ∂F/∂v of the recorded wheel (WheelRailCoupling::
///     linearise_force: the Hertz/EKP normal stiffness at the static load, FASTSIM's creep
///     coefficients of that patch);
///   * the patch's wear-rate field and its central differences in δ, ξ, η (the case's wear law on
///     the FASTSIM cells, deposited with the loop's own WearGrid on a fine local grid);
///   * the wheel receptance of the rigid wheelset (mass, inertias, primary suspension, gyroscopic
///     terms, both wheels loaded alike as under equal roughness on the two rails);
///   * the rail point receptance at the contact point, in track axes through the contact probe:
///     discrete supports — TrackReceptance (the case's rail basis and pads at V = 0) at
///     `bay_positions` positions across the sleeper bay; continuous support — the moving-frame
///     receptance of the track operator at V (model/system/moving_frame_receptance.hpp), one position;
/// and the chain is evaluated per wavelength and position, plus the bay mean.
#include <vector>

#include "io/case_file.hpp"
#include "model/contact/fastsim.hpp"
#include "model/wear/linear_growth.hpp"

namespace wtsim::runner {

struct LinearGrowthOptions {
  std::vector<double> wavelengths;  ///< m (> 0)
  int bay_positions = 8;            ///< positions across the sleeper bay, uniformly from the sleeper
  double approach_step = 2e-7;      ///< m, central-difference step of δ (of the order of the small-amplitude fluctuation)
  double creepage_step = 2e-6;      ///< 1, central-difference step of ξ and η
  double map_dx = 5e-5;             ///< m, local grid step along x of the wear-rate field
};

struct LinearGrowthResult {
  // operating point (recorded wheel, static equilibrium of the first traffic entry)
  double speed = 0.0;              ///< m s-1
  double normal_force = 0.0;       ///< N
  double approach = 0.0;           ///< m
  double contact_angle = 0.0;      ///< rad
  double contact_stiffness = 0.0;  ///< dN/dδ, N m-1
  double semi_axis_x = 0.0, semi_axis_y = 0.0;  ///< m, equivalent ellipse
  double adhesion_fraction = 0.0;  ///< 1
  contact::Creepages creepages;
  double depth_per_axle = 0.0;     ///< mean worn depth of the contact line per axle, m
  double wear_length = 0.0;        ///< m, extent along x of the wearing cells
  double wheel_mass = 0.0;         ///< kg, rigid wheelset
  double sleeper_spacing = 0.0;    ///< m
  std::vector<double> bay_position;                        ///< m from the sleeper
  std::vector<double> wavelengths;                         ///< m
  std::vector<std::vector<wear::LinearGrowthPoint>> local; ///< [position][wavelength]
  std::vector<wear::LinearGrowthPoint> bay_mean;           ///< [wavelength], mean over positions
};

/// Throws io::InputError for cases the model does not cover (flexible wheelset, no traffic) and std::runtime_error if the contact is lost at the operating point.
LinearGrowthResult linear_growth(const io::CaseParameters& c, const LinearGrowthOptions& options);

}  // namespace wtsim::runner

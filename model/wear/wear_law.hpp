#pragma once
/// Rail wear laws evaluated per FASTSIM cell (docs/growth.md). Each law maps the local state of
/// a contact cell to the worn depth per unit rolling distance of the wheel (m per m rolled), so
/// that a rail material point crossing the patch loses ∫ d'(x) dx over its path through it.
///
///   usfd            USFD / Braghin wear function of the frictional power density Tγ/A
///                   (Lewis & Olofsson 2004, Braghin et al. 2006), three regimes in
///                   µg per metre rolled per mm²: K1·Tγ/A below b1, K2 between b1 and b2,
///                   K3·Tγ/A − K3_offset above b2; mass → depth by the rail steel density.
///   archard         Archard: depth per sliding distance = k p / H, with the wear coefficient k
///                   from a Jendel-type map over sliding velocity and p/H (Jendel 2002).
///   frictional_work depth per rolling distance = k_E · (frictional work per area and distance) / ρ.
/// Every law is multiplied by `calibration` (matching a measured mean wear rate).
#include <string>

namespace wtsim::wear {

enum class WearModel { usfd, archard, frictional_work };

/// "usfd" | "archard" | "frictional_work"; throws std::invalid_argument otherwise.
WearModel parse_wear_model(const std::string& name);
const char* wear_model_name(WearModel m);

struct UsfdCoefficients {
  double k1 = 5.3;        ///< µg m-1 mm-2 per N mm-2, mild regime slope
  double k2 = 55.0;       ///< µg m-1 mm-2, severe regime plateau
  double k3 = 61.9;       ///< µg m-1 mm-2 per N mm-2, catastrophic regime slope
  double k3_offset = 4778.7;  ///< µg m-1 mm-2, subtracted in the catastrophic regime
  double bound_mild = 10.4;   ///< N mm-2, mild/severe boundary of Tγ/A
  double bound_severe = 77.2; ///< N mm-2, severe/catastrophic boundary of Tγ/A
};

struct ArchardCoefficients {
  double hardness = 2.6e9;          ///< H, Pa (≈ 265 HB rail steel)
  double k_low_speed = 5e-4;        ///< 1, sliding below velocity_low (Jendel: 1–10e-4)
  double k_mid_speed = 35e-4;       ///< 1, sliding between the bounds (Jendel: 30–40e-4)
  double k_high_speed = 5e-4;       ///< 1, sliding above velocity_high (Jendel: 1–10e-4)
  double k_seizure = 350e-4;        ///< 1, where p > pressure_fraction · H (Jendel: 300–400e-4)
  double velocity_low = 0.2;        ///< m s-1
  double velocity_high = 0.7;       ///< m s-1
  double pressure_fraction = 0.8;   ///< 1, seizure region p/H above this
};

struct WearLawParameters {
  WearModel model = WearModel::usfd;
  double density = 7800.0;         ///< rail steel, kg m-3
  double calibration = 1.0;        ///< 1, scale factor on every law
  UsfdCoefficients usfd;
  ArchardCoefficients archard;
  double energy_coefficient = 5.3e-9;  ///< k_E, kg J-1 (frictional_work)
};

/// Throws std::invalid_argument naming the first coefficient that is negative, NaN or
/// inconsistent (bounds not ascending, zero density or hardness).
void validate(const WearLawParameters& p);

/// State of one contact cell.
struct CellWearInput {
  double work_density = 0.0;  ///< frictional work per unit area and rolling distance (local Tγ/A), Pa
  double pressure = 0.0;      ///< normal pressure p, Pa
  double traction = 0.0;      ///< magnitude of the tangential traction |τ|, Pa
  double rolling_speed = 0.0; ///< V, m s-1
};

/// USFD wear rate in µg per metre rolled per mm² at Tγ/A in N/mm² (the function itself).
double usfd_rate(const UsfdCoefficients& c, double work_density_n_per_mm2);
/// Jendel-map coefficient k (1) for a sliding velocity (m/s) and pressure (Pa).
double archard_coefficient(const ArchardCoefficients& c, double sliding_velocity, double pressure);

/// Worn depth per unit rolling distance, m m-1 (≥ 0), calibration included.
double depth_per_distance(const WearLawParameters& p, const CellWearInput& cell);

}  // namespace wtsim::wear

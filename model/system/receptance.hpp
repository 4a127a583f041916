#pragma once
/// Point and transfer receptances of the stationary (V = 0) discretely supported track from the
/// modal model, and the track decay rate (EN 15461) with the ISO 3095 lower limits.
///
/// With uniform pads the support couples only rail harmonics n ≡ ±r (mod S) and the sleeper
/// patterns cos/sin(2πrs/S): the frequency-domain system splits into S/2 + 1 independent dense
/// classes (≈ modes/(S/2) + 6 unknowns each) instead of one dense solve over all modes. The
/// class matrices are taken once from the time-domain support operator (DiscretePadForce at V = 0,
/// probed one unit input per class at a time), so both share every coefficient. docs/support.md §5.
#include <complex>
#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "model/rail/cyclic_rail_basis.hpp"
#include "model/rail/rail_point_probe.hpp"
#include "model/support/support_parameters.hpp"

namespace wtsim::system {

enum class ReceptanceDirection { vertical = 2, lateral = 1 };

/// Section point and direction of a force or a response.
struct ReceptancePoint {
  double y = 0.0;  ///< m, lateral section coordinate
  double z = 0.0;  ///< m, vertical section coordinate (rail frame: 0 at the crown)
  ReceptanceDirection direction = ReceptanceDirection::vertical;
};

struct ReceptanceResult {
  std::vector<double> frequency;                ///< Hz
  std::vector<double> response_x;               ///< m, moving-frame (= track, V = 0) positions of the responses
  std::vector<std::complex<double>> values;     ///< m/N, frequency-major: values[f · response_x.size() + i]
};

/// Adds the rail's own stiffness, damping and mass for the listed basis modes (one class) into
/// the top-left block of the class matrices. The default (empty function) is the modal rail:
/// ω², 2ζω, 1 on the diagonal. A "direct" model passes a basis whose pairs are unit section DOFs
/// and adds the section's K(k_n), C, M here (see tests/support/test_receptance_direct.cpp).
using RailMatrices = std::function<void(const std::vector<int>& modes, Eigen::MatrixXd& stiffness, Eigen::MatrixXd& damping,
                                        Eigen::MatrixXd& mass)>;

class TrackReceptance {
 public:
  /// Throws std::invalid_argument on invalid parameters. Sleeper s at x = first_sleeper_x + s·d.
  TrackReceptance(std::shared_ptr<const rail::CyclicRailBasis> basis, const support::SupportParameters& parameters,
                  double first_sleeper_x = 0.0, const RailMatrices& rail_matrices = {});

  /// Receptance u_dir(x_i) / F for a harmonic unit force at force_x (m) in the force point's
  /// direction, responses in the response point's direction. frequencies in Hz (> 0).
  [[nodiscard]] ReceptanceResult compute(const std::vector<double>& frequencies, double force_x, const ReceptancePoint& force,
                                         const std::vector<double>& response_x, const ReceptancePoint& response) const;

  /// 3 × 3 point receptance matrices u/F (m/N), one per frequency (Hz, > 0), of a harmonic force at
  /// the probe's point at x and the response there, in the probe's axes (track axes for a probe
  /// built with the rail's cant, as the contact's). The probe must be of this basis.
  [[nodiscard]] std::vector<Eigen::Matrix3cd> point_matrices(const std::vector<double>& frequencies, double x,
                                                             const rail::RailPointProbe& probe) const;

  [[nodiscard]] int class_count() const { return static_cast<int>(classes_.size()); }
  [[nodiscard]] int largest_class() const;  ///< unknowns of the largest class
  [[nodiscard]] const rail::CyclicRailBasis& basis() const { return *basis_; }

 private:
  /// Modal responses (modes × columns) to modal force columns at one frequency, Hz, class by class.
  [[nodiscard]] Eigen::MatrixXcd modal_response(double frequency, const Eigen::MatrixXd& modal_forces) const;
  struct Class {
    std::vector<int> modes;       // rail modes in the class
    Eigen::MatrixXd sleeper_patterns;  // sleepers × patterns (orthonormal columns, one component each)
    std::vector<int> pattern_component;
    Eigen::MatrixXd stiffness, damping;  // (modes + patterns)², N/m-like in modal units
    Eigen::MatrixXd mass;
  };
  std::shared_ptr<const rail::CyclicRailBasis> basis_;
  support::SupportParameters parameters_;
  std::vector<Class> classes_;
};

/// 1/3-octave decay rates, dB/m, EN 15461: DR = 4.343 / Σ_n (|A(x_n)|²/|A(x_0)|²) Δx_n, with
/// |A|² averaged over `points_per_band` log-spaced frequencies inside each band and Δx_n the
/// half distance between neighbouring positions (positions measured from the force, ascending,
/// first = 0). Force and response at the same section point/direction.
struct DecayRateResult {
  std::vector<double> band_centre;  ///< Hz (nominal: 10^(n/10) rounded as in IEC 61260)
  std::vector<double> decay_rate;   ///< dB/m
  std::vector<double> iso3095_limit;  ///< dB/m, ISO 3095:2013 Fig. 3 lower limit (NaN outside 250 … 5000 Hz)
};
DecayRateResult decay_rate(const TrackReceptance& track, double force_x, const ReceptancePoint& point,
                           const std::vector<double>& band_centres, const std::vector<double>& distances, int points_per_band = 5);

/// EN 15461 measurement distances from the force (m) for bay d, truncated to ≤ max_distance:
/// 0, d/2, d, 3d/2, 2d, 5d/2, 3d, 4d, 5d, 6d, 8d, 10d, 12d, 16d, 20d, 24d, 30d, 36d, 42d, 48d, 54d, 66d.
std::vector<double> en15461_distances(double bay, double max_distance);

/// ISO 3095:2013 Fig. 3 lower limit of the track decay rate, dB/m, at a 1/3-octave band centre
/// (250 … 5000 Hz, nominal centres); throws std::invalid_argument outside that range.
double iso3095_decay_rate_limit(ReceptanceDirection direction, double band_centre_hz);

}  // namespace wtsim::system

#include "model/system/receptance.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "model/rail/rail_point_probe.hpp"
#include "model/support/discrete_pad_force.hpp"

namespace wtsim::system {

TrackReceptance::TrackReceptance(std::shared_ptr<const rail::CyclicRailBasis> basis, const support::SupportParameters& parameters,
                                 double first_sleeper_x, const RailMatrices& rail_matrices)
    : basis_(std::move(basis)), parameters_(parameters) {
  if (!basis_) throw std::invalid_argument("track receptance: no rail basis");
  support::DiscretePadForce pads(*basis_, parameters, {}, support::PadEvaluation::fast, first_sleeper_x);
  const int S = pads.sleeper_count(), nm = basis_->mode_count();
  const int nclass = S / 2 + 1;
  classes_.assign(static_cast<std::size_t>(nclass), {});
  for (int m = 0; m < nm; ++m) {
    const int n = basis_->modes()[static_cast<std::size_t>(m)].n % S;
    classes_[static_cast<std::size_t>(std::min(n, S - n))].modes.push_back(m);
  }
  // orthonormal sleeper patterns per class: cos/sin(2πrs/S) per component (one for r = 0, S/2)
  for (int r = 0; r < nclass; ++r) {
    Class& cl = classes_[static_cast<std::size_t>(r)];
    const bool single = r == 0 || 2 * r == S;
    const int np = single ? 3 : 6;
    cl.sleeper_patterns = Eigen::MatrixXd::Zero(S, np);
    for (int f = 0; f < (single ? 1 : 2); ++f)
      for (int c = 0; c < 3; ++c) {
        const int col = 3 * f + c;
        cl.pattern_component.push_back(c);
        for (int s = 0; s < S; ++s) {
          const double ph = 2.0 * std::numbers::pi * r * s / S;
          cl.sleeper_patterns(s, col) = single ? std::cos(ph) / std::sqrt(S) : std::sqrt(2.0 / S) * (f == 0 ? std::cos(ph) : std::sin(ph));
        }
      }
    const auto size = static_cast<Eigen::Index>(cl.modes.size()) + np;
    cl.stiffness = Eigen::MatrixXd::Zero(size, size);
    cl.damping = Eigen::MatrixXd::Zero(size, size);
    cl.mass = Eigen::MatrixXd::Zero(size, size);
  }
  // probe the support operator (V = 0): one unit input per class at a time
  std::vector<double> q(static_cast<std::size_t>(nm)), qd(q.size()), Q(q.size()), d(static_cast<std::size_t>(3 * S)), v(d.size()), R(d.size());
  const int largest = largest_class();
  for (int t = 0; t < largest; ++t) {
    for (int part = 0; part < 2; ++part) {
      std::fill(q.begin(), q.end(), 0.0);
      std::fill(qd.begin(), qd.end(), 0.0);
      std::fill(d.begin(), d.end(), 0.0);
      std::fill(v.begin(), v.end(), 0.0);
      std::fill(Q.begin(), Q.end(), 0.0);
      std::fill(R.begin(), R.end(), 0.0);
      for (const Class& cl : classes_) {
        const int nmc = static_cast<int>(cl.modes.size());
        if (t >= cl.stiffness.rows()) continue;
        if (t < nmc) {
          (part == 0 ? q : qd)[static_cast<std::size_t>(cl.modes[static_cast<std::size_t>(t)])] = 1.0;
        } else {
          const int j = t - nmc, c = cl.pattern_component[static_cast<std::size_t>(j)];
          for (int s = 0; s < S; ++s) (part == 0 ? d : v)[static_cast<std::size_t>(3 * s + c)] += cl.sleeper_patterns(s, j);
        }
      }
      pads.add_forces(0.0, 0.0, q, qd, d, v, Q, R);
      for (Class& cl : classes_) {
        if (t >= cl.stiffness.rows()) continue;
        Eigen::MatrixXd& target = part == 0 ? cl.stiffness : cl.damping;
        const int nmc = static_cast<int>(cl.modes.size());
        for (int i = 0; i < nmc; ++i) target(i, t) = -Q[static_cast<std::size_t>(cl.modes[static_cast<std::size_t>(i)])];
        for (int j = 0; j < static_cast<int>(cl.pattern_component.size()); ++j) {
          const int c = cl.pattern_component[static_cast<std::size_t>(j)];
          double proj = 0.0;
          for (int s = 0; s < S; ++s) proj += R[static_cast<std::size_t>(3 * s + c)] * cl.sleeper_patterns(s, j);
          target(nmc + j, t) = -proj;
        }
      }
    }
  }
  const support::SpringDamper ballast[3] = {parameters.ballast_longitudinal, parameters.ballast_lateral, parameters.ballast_vertical};
  for (Class& cl : classes_) {
    const int nmc = static_cast<int>(cl.modes.size());
    if (rail_matrices) {
      Eigen::MatrixXd k = Eigen::MatrixXd::Zero(nmc, nmc), c = k, m = k;
      rail_matrices(cl.modes, k, c, m);
      cl.stiffness.topLeftCorner(nmc, nmc) += k;
      cl.damping.topLeftCorner(nmc, nmc) += c;
      cl.mass.topLeftCorner(nmc, nmc) += m;
    } else {
      for (int i = 0; i < nmc; ++i) {
        const int m = cl.modes[static_cast<std::size_t>(i)];
        const double w = basis_->modes()[static_cast<std::size_t>(m)].omega;
        cl.stiffness(i, i) += w * w;
        cl.damping(i, i) += basis_->modal_damping(m);
        cl.mass(i, i) = 1.0;
      }
    }
    for (int j = 0; j < static_cast<int>(cl.pattern_component.size()); ++j) {
      const int c = cl.pattern_component[static_cast<std::size_t>(j)];
      cl.stiffness(nmc + j, nmc + j) += ballast[c].stiffness;
      cl.damping(nmc + j, nmc + j) += ballast[c].damping;
      cl.mass(nmc + j, nmc + j) = parameters.sleeper_mass;
    }
  }
}

int TrackReceptance::largest_class() const {
  Eigen::Index m = 0;
  for (const Class& cl : classes_) m = std::max(m, cl.stiffness.rows());
  return static_cast<int>(m);
}

Eigen::MatrixXcd TrackReceptance::modal_response(double frequency, const Eigen::MatrixXd& modal_forces) const {
  if (!(frequency > 0.0) || !std::isfinite(frequency))
    throw std::invalid_argument("track receptance: frequency " + std::to_string(frequency) + " Hz, expected > 0");
  const double w = 2.0 * std::numbers::pi * frequency;
  const Eigen::Index cols = modal_forces.cols();
  Eigen::MatrixXcd out = Eigen::MatrixXcd::Zero(modal_forces.rows(), cols);
  for (const Class& cl : classes_) {
    const auto n = cl.stiffness.rows();
    const int nmc = static_cast<int>(cl.modes.size());
    Eigen::MatrixXcd rhs = Eigen::MatrixXcd::Zero(n, cols);
    bool loaded = false;
    for (int i = 0; i < nmc; ++i)
      for (Eigen::Index c = 0; c < cols; ++c) {
        rhs(i, c) = modal_forces(cl.modes[static_cast<std::size_t>(i)], c);
        loaded = loaded || rhs(i, c) != 0.0;
      }
    if (!loaded) continue;
    const Eigen::MatrixXcd dyn = (cl.stiffness - w * w * cl.mass).cast<std::complex<double>>() +
                                 std::complex<double>(0.0, w) * cl.damping.cast<std::complex<double>>();
    const Eigen::MatrixXcd x = dyn.partialPivLu().solve(rhs);
    for (int i = 0; i < nmc; ++i) out.row(cl.modes[static_cast<std::size_t>(i)]) = x.row(i);
  }
  return out;
}

ReceptanceResult TrackReceptance::compute(const std::vector<double>& frequencies, double force_x, const ReceptancePoint& force,
                                          const std::vector<double>& response_x, const ReceptancePoint& response) const {
  const int nm = basis_->mode_count();
  const rail::RailPointProbe pf = basis_->probe(force.y, force.z), pr = basis_->probe(response.y, response.z);
  Eigen::Vector3d unit = Eigen::Vector3d::Zero();
  unit(static_cast<int>(force.direction)) = 1.0;
  std::vector<double> fm(static_cast<std::size_t>(nm), 0.0);
  pf.add_modal_forces(force_x, unit, fm);
  const Eigen::MatrixXd modal_forces = Eigen::Map<const Eigen::VectorXd>(fm.data(), nm);
  Eigen::MatrixXd phi(Eigen::Index(response_x.size()), nm);
  std::vector<double> vals(static_cast<std::size_t>(3 * nm));
  for (std::size_t i = 0; i < response_x.size(); ++i) {
    pr.mode_values(response_x[i], vals);
    for (int m = 0; m < nm; ++m) phi(Eigen::Index(i), m) = vals[static_cast<std::size_t>(3 * m + static_cast<int>(response.direction))];
  }
  ReceptanceResult out;
  out.frequency = frequencies;
  out.response_x = response_x;
  out.values.assign(frequencies.size() * response_x.size(), 0.0);
  for (std::size_t k = 0; k < frequencies.size(); ++k) {
    const Eigen::VectorXcd u = phi.cast<std::complex<double>>() * modal_response(frequencies[k], modal_forces);
    for (std::size_t i = 0; i < response_x.size(); ++i) out.values[k * response_x.size() + i] = u(Eigen::Index(i));
  }
  return out;
}

std::vector<Eigen::Matrix3cd> TrackReceptance::point_matrices(const std::vector<double>& frequencies, double x,
                                                              const rail::RailPointProbe& probe) const {
  const int nm = basis_->mode_count();
  if (probe.mode_count() != nm) throw std::invalid_argument("track receptance: probe of another rail basis");
  Eigen::MatrixXd modal_forces = Eigen::MatrixXd::Zero(nm, 3);
  std::vector<double> fm(static_cast<std::size_t>(nm));
  for (int d = 0; d < 3; ++d) {
    std::fill(fm.begin(), fm.end(), 0.0);
    probe.add_modal_forces(x, Eigen::Vector3d::Unit(d), fm);
    modal_forces.col(d) = Eigen::Map<const Eigen::VectorXd>(fm.data(), nm);
  }
  // Φ(x)ᵀ is the modal-force map, so the response map is its transpose (reciprocity of the probe)
  const Eigen::MatrixXcd phi = modal_forces.transpose().cast<std::complex<double>>();
  std::vector<Eigen::Matrix3cd> out;
  out.reserve(frequencies.size());
  for (double f : frequencies) out.emplace_back(phi * modal_response(f, modal_forces));
  return out;
}

std::vector<double> en15461_distances(double bay, double max_distance) {
  const double multiples[] = {0, 0.5, 1, 1.5, 2, 2.5, 3, 4, 5, 6, 8, 10, 12, 16, 20, 24, 30, 36, 42, 48, 54, 66};
  std::vector<double> x;
  for (double m : multiples)
    if (m * bay <= max_distance) x.push_back(m * bay);
  return x;
}

DecayRateResult decay_rate(const TrackReceptance& track, double force_x, const ReceptancePoint& point,
                           const std::vector<double>& band_centres, const std::vector<double>& distances, int points_per_band) {
  if (distances.size() < 2 || distances.front() != 0.0)
    throw std::invalid_argument("decay rate: need at least two distances, the first 0 m (the force position)");
  for (std::size_t i = 1; i < distances.size(); ++i)
    if (!(distances[i] > distances[i - 1])) throw std::invalid_argument("decay rate: distances must ascend");
  if (points_per_band < 1) throw std::invalid_argument("decay rate: points_per_band must be >= 1");
  const double L = track.basis().window().length;
  if (distances.back() > 0.5 * L)
    throw std::invalid_argument("decay rate: largest distance " + std::to_string(distances.back()) + " m exceeds half the cyclic window (" +
                                std::to_string(0.5 * L) + " m)");
  std::vector<double> xs;
  for (double dx : distances) xs.push_back(force_x + dx);
  DecayRateResult out;
  const std::size_t nx = distances.size();
  for (double fc : band_centres) {
    std::vector<double> freqs;
    for (int j = 0; j < points_per_band; ++j) freqs.push_back(fc * std::pow(2.0, ((j + 0.5) / points_per_band - 0.5) / 3.0));
    const ReceptanceResult r = track.compute(freqs, force_x, point, xs, point);
    std::vector<double> a2(nx, 0.0);
    for (std::size_t k = 0; k < freqs.size(); ++k)
      for (std::size_t i = 0; i < nx; ++i) a2[i] += std::norm(r.values[k * nx + i]);
    double sum = 0.0;
    for (std::size_t i = 0; i < nx; ++i) {
      const double lo = i == 0 ? distances[0] : 0.5 * (distances[i - 1] + distances[i]);
      const double hi = i + 1 == nx ? distances[i] : 0.5 * (distances[i] + distances[i + 1]);
      sum += a2[i] / a2[0] * (hi - lo);
    }
    out.band_centre.push_back(fc);
    out.decay_rate.push_back(4.343 / sum);
    double lim = std::numeric_limits<double>::quiet_NaN();
    if (fc >= 0.97 * 250.0 && fc <= 1.03 * 5000.0) lim = iso3095_decay_rate_limit(point.direction, fc);
    out.iso3095_limit.push_back(lim);
  }
  return out;
}

double iso3095_decay_rate_limit(ReceptanceDirection direction, double band_centre_hz) {
  // ISO 3095:2013 Fig. 3 (facts_profiles_standards.md §3), 250 … 5000 Hz
  static const double centres[] = {250, 315, 400, 500, 630, 800, 1000, 1250, 1600, 2000, 2500, 3150, 4000, 5000};
  static const double vertical[] = {2.00, 2.00, 6.00, 6.00, 6.00, 2.19, 0.80, 0.80, 0.80, 0.80, 0.80, 0.80, 0.80, 0.80};
  static const double lateral[] = {2.04, 1.38, 0.94, 0.64, 0.43, 0.29, 0.20, 0.20, 0.32, 0.50, 0.50, 0.50, 0.50, 0.50};
  for (int i = 0; i < 14; ++i)
    if (std::abs(band_centre_hz / centres[i] - 1.0) < 0.03)
      return direction == ReceptanceDirection::vertical ? vertical[i] : lateral[i];
  throw std::invalid_argument("ISO 3095 decay-rate limit: band centre " + std::to_string(band_centre_hz) +
                              " Hz is not a nominal 1/3-octave centre in 250 ... 5000 Hz");
}

}  // namespace wtsim::system

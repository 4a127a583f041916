#include "model/support/discrete_pad_force.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "model/core/simd_clones.hpp"

namespace wtsim::support {

namespace {
using Complex = std::complex<double>;
// plain complex product (std::complex's operator* handles inf/NaN cases through a slow call)
inline Complex mul(Complex a, Complex b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}
inline Complex expi(double phase) { return {std::cos(phase), std::sin(phase)}; }
double sinc(double x) { return std::abs(x) < 1e-8 ? 1.0 - x * x / 6.0 : std::sin(x) / x; }
void check_span(std::size_t got, int expected, const char* what) {
  if (static_cast<int>(got) != expected)
    throw std::invalid_argument(std::string("discrete pad force: ") + what + " has " + std::to_string(got) +
                                " entries, expected " + std::to_string(expected));
}
}  // namespace

DiscretePadForce::DiscretePadForce(const rail::CyclicRailBasis& basis, const SupportParameters& parameters,
                                   const SleeperVariations& variations, PadEvaluation evaluation, double first_sleeper_x) {
  const rail::CyclicWindow& win = basis.window();
  parameters.validate(win.bay);
  sleepers_ = win.bays;
  variations.validate(sleepers_, win.bay, parameters.footprint_length);
  const bool uniform = variations.uniform();
  if ((evaluation == PadEvaluation::fast || evaluation == PadEvaluation::congruent_convolution) && !uniform)
    throw std::invalid_argument("discrete pad force: the fast path needs a uniform track (no per-sleeper factors or offsets)");
  blocks_ = evaluation == PadEvaluation::fast || (evaluation == PadEvaluation::automatic && uniform);
  fast_ = blocks_ || evaluation == PadEvaluation::congruent_convolution;

  modes_ = basis.mode_count();
  pairs_ = basis.pair_count();
  length_ = win.length;
  bay_ = win.bay;
  footprint_ = parameters.footprint_length;
  k1_ = 2.0 * std::numbers::pi / length_;
  foot_ = make_foot_line(basis.section(), parameters);
  nf_ = foot_.size();
  channels_ = 3 * nf_;
  width_ = foot_.width();
  foot_weight_.resize(static_cast<std::size_t>(nf_));
  for (int i = 0; i < nf_; ++i) foot_weight_[static_cast<std::size_t>(i)] = foot_.gram.row(i).sum();

  const double area = footprint_ * width_;
  const SpringDamper pads[3] = {parameters.pad_longitudinal, parameters.pad_lateral, parameters.pad_vertical};
  for (int c = 0; c < 3; ++c) {
    beta_[c] = pads[c].stiffness / area;
    eta_[c] = pads[c].damping / area;
  }

  // section-shape values of every pair at the foot points, and B times them (projection)
  std::vector<rail::PointInterpolation> interp;
  for (const auto& p : foot_.points) interp.push_back(basis.section().interpolate(p.x(), p.y()));
  const Eigen::MatrixXd& shapes = basis.pair_shapes();
  shape_.assign(static_cast<std::size_t>(pairs_ * channels_), 0.0);
  shape_b_.assign(shape_.size(), 0.0);
  pair_n_.resize(static_cast<std::size_t>(pairs_));
  pair_mode_.resize(static_cast<std::size_t>(pairs_));
  Eigen::VectorXd vals(nf_);
  for (int p = 0; p < pairs_; ++p) {
    pair_mode_[static_cast<std::size_t>(p)] = basis.pair_first_mode(p);
    pair_n_[static_cast<std::size_t>(p)] = basis.modes()[static_cast<std::size_t>(basis.pair_first_mode(p))].n;
    for (int c = 0; c < 3; ++c) {
      for (int i = 0; i < nf_; ++i) {
        double v = 0.0;
        for (const auto& [dof, w] : interp[static_cast<std::size_t>(i)].terms[static_cast<std::size_t>(c)]) v += w * shapes(dof, p);
        vals(i) = v;
      }
      const Eigen::VectorXd bv = foot_.gram * vals;
      for (int i = 0; i < nf_; ++i) {
        shape_[static_cast<std::size_t>(p * channels_ + c * nf_ + i)] = vals(i);
        shape_b_[static_cast<std::size_t>(p * channels_ + c * nf_ + i)] = bv(i);
      }
    }
  }
  n_max_ = pair_n_.empty() ? 0 : pair_n_.back();
  // the basis orders its pairs by non-decreasing harmonic: pairs of n are [first(n), first(n + 1))
  if (!std::is_sorted(pair_n_.begin(), pair_n_.end())) throw std::logic_error("discrete pad force: basis pairs not ordered by harmonic");
  harmonic_first_pair_.assign(static_cast<std::size_t>(n_max_ + 2), 0);
  for (int p = 0; p < pairs_; ++p) ++harmonic_first_pair_[static_cast<std::size_t>(pair_n_[static_cast<std::size_t>(p)] + 1)];
  for (int n = 0; n <= n_max_; ++n) harmonic_first_pair_[static_cast<std::size_t>(n + 1)] += harmonic_first_pair_[static_cast<std::size_t>(n)];

  sinc_.resize(static_cast<std::size_t>(2 * n_max_ + 1));
  for (int d = 0; d <= 2 * n_max_; ++d) sinc_[static_cast<std::size_t>(d)] = sinc(d * k1_ * footprint_ / 2.0);

  sleeper_x_.resize(static_cast<std::size_t>(sleepers_));
  kappa_k_.assign(static_cast<std::size_t>(sleepers_), 1.0);
  kappa_c_.assign(static_cast<std::size_t>(sleepers_), 1.0);
  for (int s = 0; s < sleepers_; ++s) {
    const auto us = static_cast<std::size_t>(s);
    sleeper_x_[us] = first_sleeper_x + s * bay_ + (variations.position_offset.empty() ? 0.0 : variations.position_offset[us]);
    if (!variations.pad_stiffness_factor.empty()) kappa_k_[us] = variations.pad_stiffness_factor[us];
    if (!variations.pad_damping_factor.empty()) kappa_c_[us] = variations.pad_damping_factor[us];
  }

  const auto nc = static_cast<std::size_t>(channels_);
  g_k_.assign(static_cast<std::size_t>(2 * n_max_ + 1) * nc, 0.0);
  if (!fast_) g_c_.assign(g_k_.size(), 0.0);
  f_.assign(static_cast<std::size_t>(n_max_ + 1) * nc, 0.0);
  hs_.assign(static_cast<std::size_t>(n_max_ + 1) * 3, 0.0);
  e_.assign(static_cast<std::size_t>(n_max_ + 1) * 3, 0.0);
  pair_foot_sum_.assign(static_cast<std::size_t>(pairs_ * 3), 0.0);
  for (int p = 0; p < pairs_; ++p)
    for (int c = 0; c < 3; ++c)
      for (int i = 0; i < nf_; ++i) pair_foot_sum_[static_cast<std::size_t>(p * 3 + c)] += shape_b_[static_cast<std::size_t>(p * channels_ + c * nf_ + i)];
  if (fast_) {
    dft_ = SleeperDft(sleepers_, 3);
    const auto nr = static_cast<std::size_t>(3 * dft_.residues());
    h_re_.assign(nr, 0.0);
    h_im_.assign(nr, 0.0);
    a_re_.assign(nr, 0.0);
    a_im_.assign(nr, 0.0);
    h_work_.assign(static_cast<std::size_t>(sleepers_ * 3), 0.0);
    reaction_work_.assign(h_work_.size(), 0.0);
    cos_.assign(static_cast<std::size_t>(n_max_ + 1), 1.0);
    sin_.assign(static_cast<std::size_t>(n_max_ + 1), 0.0);
  } else {
    kernel_k_.assign(static_cast<std::size_t>(2 * n_max_ + 1), 0.0);
    kernel_c_.assign(kernel_k_.size(), 0.0);
  }
  if (blocks_) build_blocks();
}

long DiscretePadForce::block_entries() const {
  return rotated_blocks_ ? static_cast<long>(rotated_blocks_->stored_coefficients()) : 0;  // stored doubles
}

// Class r = min(n mod S, S − n mod S). Block columns: the congruent convolution at x_0 = 0,
// V = 0 (synthesise → convolve_fast → project) for one unit modal displacement (β part) or rate
// (η part) at a time. The unit input of a mode at harmonic n fills the field at ±n only, and the
// convolution carries it only to the harmonics of its class, so each entry is a kernel value
// times a foot-channel Gram product of the two pairs' shapes (computed per class as a matrix
// product; probing the whole operator cost 4e9 instructions for two rails at 7 kHz, the scalar
// loop over the channels per entry 1e9).
void DiscretePadForce::build_blocks() {
  const int nclass = sleepers_ / 2 + 1;
  const auto class_of = [&](int n) {
    const int r0 = n % sleepers_;
    return std::min(r0, sleepers_ - r0);
  };
  std::vector<std::array<std::vector<int>, 2>> members(static_cast<std::size_t>(nclass));
  std::vector<int> pair_of_mode(static_cast<std::size_t>(modes_), 0);
  // Harmonic by harmonic, family by family, pair by pair: the cos (and the sin) modes of one
  // harmonic are then one run of consecutive slots in the rotated vectors (rotate_into_blocks).
  for (int n = 0; n <= n_max_; ++n) {
    const int r = class_of(n);
    for (int f = 0; f < (n == 0 ? 1 : 2); ++f)
      for (int p = harmonic_first_pair_[static_cast<std::size_t>(n)]; p < harmonic_first_pair_[static_cast<std::size_t>(n + 1)]; ++p) {
        // class 0 holds n = 0, whose modes may mix an (odd) constant u_x with (even) transverse
        // parts (degenerate rigid-body modes): one unsplit block there
        members[static_cast<std::size_t>(r)][static_cast<std::size_t>(r == 0 ? 0 : f)].push_back(pair_mode_[static_cast<std::size_t>(p)] + f);
        pair_of_mode[static_cast<std::size_t>(pair_mode_[static_cast<std::size_t>(p)] + f)] = p;
      }
  }
  // The probe of mode t (harmonic n, pair p) seen by mode o (harmonic n_o, pair p_o) reduces to
  // foot-channel Gram products: the congruent convolution at x_0 = 0 carries the unit field
  // g = ½ s_p ζ_c (ζ_c = β_c z + η_c z_v, σ_x applied; ½ only for n > 0) to harmonic n_o with the
  // kernel a = K_j at n_o + jS = n and b = K_j at n_o + jS = −n (K_j = −S ℓ sinc(|j|S k_1 ℓ/2)),
  // so the projection Σ_i (B s)_{c,p_o,i} f_{c,i} is ½ G_c(p_o, p) (a ζ_c + b conj ζ_c) with
  // G_c = (B s)_c s_cᵀ over the pairs of the class. One matrix product per class and component
  // replaces the scalar loop over the ~100 foot channels per block entry (round-off equal to it).
  const int jmax = (2 * n_max_) / sleepers_;
  const auto kernel_to = [&](int n_o, int target) {  // K_j with n_o + jS = target, 0 if none
    const int d = target - n_o;
    if (d % sleepers_ != 0 || std::abs(d / sleepers_) > jmax) return 0.0;
    return -(sleepers_ * footprint_ * sinc_[static_cast<std::size_t>(std::abs(d))]);
  };
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const auto channels_of = [&](const std::vector<double>& shapes, int c) {  // pairs × nf view of component c
    return Eigen::Map<const RowMatrix, 0, Eigen::OuterStride<>>(shapes.data() + c * nf_, pairs_, nf_,
                                                               Eigen::OuterStride<>(channels_));
  };
  std::vector<int> local_pair(static_cast<std::size_t>(pairs_), -1);
  std::vector<double> out(static_cast<std::size_t>(modes_), 0.0);
  std::vector<std::array<Eigen::MatrixXd, 2>> probed(static_cast<std::size_t>(nclass));  // [K | C] per class and parity
  double leak = 0.0, scale = 0.0;
  for (int r = 0; r < nclass; ++r) {
    const auto& mem = members[static_cast<std::size_t>(r)];
    std::vector<int> class_pairs;
    for (const auto& family_list : mem)
      for (int o : family_list) {
        const int p = pair_of_mode[static_cast<std::size_t>(o)];
        if (local_pair[static_cast<std::size_t>(p)] < 0) {
          local_pair[static_cast<std::size_t>(p)] = static_cast<int>(class_pairs.size());
          class_pairs.push_back(p);
        }
      }
    const auto np = static_cast<Eigen::Index>(class_pairs.size());
    std::array<Eigen::MatrixXd, 3> gram;  // G_c(p_o, p), local pair indices
    for (int c = 0; c < 3; ++c) {
      const auto sh = channels_of(shape_, c), sb = channels_of(shape_b_, c);
      RowMatrix sh_class(np, nf_), sb_class(np, nf_);
      for (Eigen::Index k = 0; k < np; ++k) {
        sh_class.row(k) = sh.row(class_pairs[static_cast<std::size_t>(k)]);
        sb_class.row(k) = sb.row(class_pairs[static_cast<std::size_t>(k)]);
      }
      gram[static_cast<std::size_t>(c)].noalias() = sb_class * sh_class.transpose();
    }
    for (int f = 0; f < 2; ++f) {
      const auto& list = mem[static_cast<std::size_t>(f)];
      const auto sz = static_cast<Eigen::Index>(list.size());
      Eigen::MatrixXd& blk = probed[static_cast<std::size_t>(r)][static_cast<std::size_t>(f)];
      blk = Eigen::MatrixXd::Zero(sz, 2 * sz);
      for (Eigen::Index t = 0; t < sz; ++t) {
        const int mode = list[static_cast<std::size_t>(t)], p = pair_of_mode[static_cast<std::size_t>(mode)];
        const int n = pair_n_[static_cast<std::size_t>(p)], family = mode - pair_mode_[static_cast<std::size_t>(p)];
        const auto lp = static_cast<Eigen::Index>(local_pair[static_cast<std::size_t>(p)]);
        const double half = n > 0 ? 0.5 : 1.0;  // one-sided → two-sided series
        for (int part = 0; part < 2; ++part) {
          // synthesise: Z = q_c − i q_s (or the rate), β Z + η Z_v per component, σ_x = −i
          const Complex unit = n == 0 ? Complex(1.0) : (family == 0 ? Complex(1.0, 0.0) : Complex(0.0, -1.0));
          const Complex z = part == 0 ? unit : Complex(0.0), zv = part == 0 ? Complex(0.0) : unit;
          Complex zeta[3];
          for (int c = 0; c < 3; ++c) {
            Complex zk = beta_[c] * z, zc = eta_[c] * zv;
            if (c == 0 && n > 0) {
              zk = {zk.imag(), -zk.real()};
              zc = {zc.imag(), -zc.real()};
            }
            zeta[c] = zk + zc;
          }
          // project onto the modes of the class (both families: the other one must stay zero)
          for (const auto& family_list : mem)
            for (int o : family_list) {
              const int po = pair_of_mode[static_cast<std::size_t>(o)], no = pair_n_[static_cast<std::size_t>(po)];
              const double a = kernel_to(no, n), b = n > 0 ? kernel_to(no, -n) : 0.0;  // n = 0: ±n is one term
              const auto lo = static_cast<Eigen::Index>(local_pair[static_cast<std::size_t>(po)]);
              Complex y = 0.0;
              for (int c = 0; c < 3; ++c) {
                const double gc = half * gram[static_cast<std::size_t>(c)](lo, lp);
                Complex acc = gc * (a * zeta[c] + b * std::conj(zeta[c]));
                if (c == 0 && no > 0) acc = {-acc.imag(), acc.real()};  // conj(σ_x) = i
                y += acc;
              }
              out[static_cast<std::size_t>(o)] = o == pair_mode_[static_cast<std::size_t>(po)] ? y.real() : -y.imag();
            }
          const auto col = t + (part == 0 ? 0 : sz);
          for (Eigen::Index i = 0; i < sz; ++i) {
            const double v = out[static_cast<std::size_t>(list[static_cast<std::size_t>(i)])];
            blk(i, col) = v;
            scale = std::max(scale, std::abs(v));
          }
          if (r > 0)
            for (int m : mem[static_cast<std::size_t>(1 - f)]) leak = std::max(leak, std::abs(out[static_cast<std::size_t>(m)]));
        }
      }
    }
    for (int p : class_pairs) local_pair[static_cast<std::size_t>(p)] = -1;
  }
  // the parity split is exact (mirror symmetry of the uniform pads about a sleeper): check it
  if (leak > 1e-10 * scale)
    throw std::logic_error("discrete pad force: cos/sin families couple in a class block (" + std::to_string(leak / scale) + ")");

  // Store the blocks. For 0 < r < S/2 the harmonics of a class are n ≡ +r or −r (mod S), and
  // the pad sums couple (n, m) through n − m ≡ 0 (same sign) or n + m ≡ 0 (opposite signs),
  // never both; cos·cos and sin·sin differ only in the sign of the n + m term, so the sin block
  // is D K_cos D with D = ±1 for n ≡ ±r. The probe gives this to the last bit; it is checked,
  // and a class that does not satisfy it keeps its own sin block.
  auto blocks = std::make_shared<RotatedPadBlocks>();
  // per mode: its slot in the rotated vectors and the sign D of its family there
  std::vector<int> rotated_slot(static_cast<std::size_t>(modes_), 0);
  std::vector<double> rotated_sign(static_cast<std::size_t>(modes_), 1.0);
  std::vector<int> harmonic_of_mode(static_cast<std::size_t>(modes_), 0);
  for (int p = 0; p < pairs_; ++p)
    for (int f = 0; f < (pair_n_[static_cast<std::size_t>(p)] == 0 ? 1 : 2); ++f)
      harmonic_of_mode[static_cast<std::size_t>(pair_mode_[static_cast<std::size_t>(p)] + f)] = pair_n_[static_cast<std::size_t>(p)];
  for (int r = 0; r < nclass; ++r) {
    const auto& mem = members[static_cast<std::size_t>(r)];
    const auto& blk = probed[static_cast<std::size_t>(r)];
    const auto sz = static_cast<Eigen::Index>(mem[0].size());
    bool mirrored = r > 0 && 2 * r < sleepers_ && mem[1].size() == mem[0].size();
    Eigen::VectorXd sign = Eigen::VectorXd::Ones(sz);
    if (mirrored) {
      for (Eigen::Index i = 0; i < sz; ++i)
        sign(i) = harmonic_of_mode[static_cast<std::size_t>(mem[0][static_cast<std::size_t>(i)])] % sleepers_ == r ? 1.0 : -1.0;
      double mismatch = 0.0;
      for (Eigen::Index j = 0; j < 2 * sz; ++j)
        for (Eigen::Index i = 0; i < sz; ++i) mismatch = std::max(mismatch, std::abs(blk[1](i, j) - sign(i) * sign(j % sz) * blk[0](i, j)));
      mirrored = mismatch <= 1e-14 * scale;
    }
    for (int f = 0; f < (mirrored ? 1 : 2); ++f) {
      const auto& list = mem[static_cast<std::size_t>(f)];
      if (list.empty()) continue;
      const auto n = static_cast<Eigen::Index>(list.size());
      const std::size_t offset = blocks->add(blk[static_cast<std::size_t>(f)].leftCols(n), blk[static_cast<std::size_t>(f)].rightCols(n), mirrored ? 2 : 1);
      for (std::size_t i = 0; i < list.size(); ++i) {
        rotated_slot[static_cast<std::size_t>(list[i])] = static_cast<int>(offset + i);
        if (!mirrored) continue;
        const auto sin_mode = static_cast<std::size_t>(mem[1][i]);
        rotated_slot[sin_mode] = static_cast<int>(offset + list.size() + i);
        rotated_sign[sin_mode] = sign(static_cast<Eigen::Index>(i));
      }
    }
  }
  // Per harmonic: the slots of its cos and sin modes are runs of consecutive slots, one sign D
  // for the harmonic, and its modes are consecutive (cos, sin) pairs in the modal vector.
  runs_.assign(static_cast<std::size_t>(n_max_ + 1), HarmonicRun{});
  for (int n = 0; n <= n_max_; ++n) {
    const int p0 = harmonic_first_pair_[static_cast<std::size_t>(n)], p1 = harmonic_first_pair_[static_cast<std::size_t>(n + 1)];
    HarmonicRun& run = runs_[static_cast<std::size_t>(n)];
    run.pairs = p1 - p0;
    if (run.pairs == 0) continue;
    const int m0 = pair_mode_[static_cast<std::size_t>(p0)];
    run.first_mode = m0;
    run.cos_slot = rotated_slot[static_cast<std::size_t>(m0)];
    run.sin_slot = n > 0 ? rotated_slot[static_cast<std::size_t>(m0 + 1)] : 0;
    run.sign = n > 0 ? rotated_sign[static_cast<std::size_t>(m0 + 1)] : 1.0;
    for (int i = 0; i < run.pairs; ++i) {
      const int m = pair_mode_[static_cast<std::size_t>(p0 + i)];
      bool ok = m == m0 + (n > 0 ? 2 : 1) * i && rotated_slot[static_cast<std::size_t>(m)] == run.cos_slot + i;
      if (n > 0)
        ok = ok && rotated_slot[static_cast<std::size_t>(m + 1)] == run.sin_slot + i && rotated_sign[static_cast<std::size_t>(m + 1)] == run.sign;
      if (!ok) throw std::logic_error("discrete pad force: the modes of harmonic " + std::to_string(n) + " are not one run of class-block slots");
    }
  }
  rotated_q_.assign(blocks->vector_size(), 0.0);
  rotated_v_.assign(blocks->vector_size(), 0.0);
  rotated_force_.assign(blocks->vector_size(), 0.0);
  rotated_blocks_ = std::move(blocks);
}

// Rotated coordinates of a pair at harmonic n, φ = k_n x_0: Z̃ = e^{iφ} Z with Z = q_c − i q_s,
// i.e. q̃_c = q_c cos φ + q_s sin φ, q̃_s = q_s cos φ − q_c sin φ; material rate Ż − iVkZ
// (q̇_c − Vk q_s, q̇_s + Vk q_c) likewise. The sin family enters the blocks as D q̃_s
// (see build_blocks), D folded into the harmonic's cos/sin. Per harmonic the cos (sin) modes
// are one run of consecutive slots (HarmonicRun), so the stores are contiguous and the loop
// vectorises. Also forms the one-sided foot-integrated field e_ for the sleeper terms.
WTSIM_AVX2_CLONES
void DiscretePadForce::rotate_into_blocks(double speed, std::span<const double> q, std::span<const double> qdot) {
  // two doubles as one SSE2 register: (cos, sin) family of a pair
  using Family = double __attribute__((vector_size(16), aligned(8)));
  // local pointers: the stores through rq, rv would otherwise force reloads of the members
  double* __restrict rq = rotated_q_.data();
  double* __restrict rv = rotated_v_.data();
  const double* foot_sum = pair_foot_sum_.data();
  const double* qq = q.data();
  const double* dd = qdot.data();
  for (int n = 0; n <= n_max_; ++n) {
    const auto un = static_cast<std::size_t>(n);
    const HarmonicRun& run = runs_[un];
    const double vk = speed * n * k1_, co = cos_[un], si = sin_[un], dco = run.sign * co, dsi = run.sign * si;
    const double* bs = foot_sum + static_cast<std::size_t>(harmonic_first_pair_[un]) * 3;
    const double* qh = qq + run.first_mode;
    const double* dh = dd + run.first_mode;
    // Σ_p bs_{c,p} (q_c, q_s) and Σ_p bs_{c,p} (q̇_c, q̇_s) over the pairs of harmonic n, each lane
    // the serial sum over the pairs in their order; a loop of its own, so that its six
    // accumulators stay in registers (with the rotation in the same loop they were spilled)
    Family sq0{0, 0}, sq1{0, 0}, sq2{0, 0}, sd0{0, 0}, sd1{0, 0}, sd2{0, 0};
    if (n == 0) {
      for (int i = 0; i < run.pairs; ++i, bs += 3) {
        rq[run.cos_slot + i] = qh[i];
        rv[run.cos_slot + i] = dh[i];
        const Family x{qh[i], 0.0}, v{dh[i], 0.0};
        sq0 += bs[0] * x, sq1 += bs[1] * x, sq2 += bs[2] * x;
        sd0 += bs[0] * v, sd1 += bs[1] * v, sd2 += bs[2] * v;
      }
    } else {
      for (int i = 0; i < run.pairs; ++i, bs += 3) {
        Family x, v;
        __builtin_memcpy(&x, qh + 2 * i, sizeof x);
        __builtin_memcpy(&v, dh + 2 * i, sizeof v);
        sq0 += bs[0] * x, sq1 += bs[1] * x, sq2 += bs[2] * x;
        sd0 += bs[0] * v, sd1 += bs[1] * v, sd2 += bs[2] * v;
      }
      double* __restrict qc_out = rq + run.cos_slot;
      double* __restrict qs_out = rq + run.sin_slot;
      double* __restrict vc_out = rv + run.cos_slot;
      double* __restrict vs_out = rv + run.sin_slot;
      for (int i = 0; i < run.pairs; ++i) {
        const double qc = qh[2 * i], qs = qh[2 * i + 1];
        const double vc = dh[2 * i] - vk * qs, vs = dh[2 * i + 1] + vk * qc;
        qc_out[i] = qc * co + qs * si;
        qs_out[i] = qs * dco - qc * dsi;
        vc_out[i] = vc * co + vs * si;
        vs_out[i] = vs * dco - vc * dsi;
      }
    }
    // one-sided foot-integrated field for the sleeper reactions (unrotated): σ_c Σ_p bs (β Z + η Z_v),
    // Z = q_c − i q_s, Z_v = (q̇_c − Vk q_s) − i (q̇_s + Vk q_c)
    const Family sum_q[3] = {sq0, sq1, sq2}, sum_qdot[3] = {sd0, sd1, sd2};
    for (int c = 0; c < 3; ++c) {
      const double zr = sum_q[c][0], zi = -sum_q[c][1];
      const double vr = sum_qdot[c][0] - vk * sum_q[c][1], vi = -(sum_qdot[c][1] + vk * sum_q[c][0]);
      Complex zz{beta_[c] * zr + eta_[c] * vr, beta_[c] * zi + eta_[c] * vi};
      if (c == 0 && n > 0) zz = {zz.imag(), -zz.real()};  // σ_x = −i
      e_[un * 3 + static_cast<std::size_t>(c)] = zz;
    }
  }
}

// Block products, rotation back (Q_c = Q̃_c cos φ − Q̃_s sin φ, Q_s = Q̃_c sin φ + Q̃_s cos φ, with
// D Q̃_s read from the blocks: D folded into cos/sin as above) and the sleeper term into the rail:
// Y_p = Σ_c conj(σ_c) bs_{c,p} H_c(n); Q_c += Re Y, Q_s −= Im Y.
WTSIM_AVX2_CLONES
void DiscretePadForce::add_block_forces(std::span<double> modal_force) {
  rotated_blocks_->apply(rotated_q_.data(), rotated_v_.data(), rotated_force_.data());
  const double* rf = rotated_force_.data();
  const double* foot_sum = pair_foot_sum_.data();
  double* __restrict force = modal_force.data();
  for (int n = 0; n <= n_max_; ++n) {
    const auto un = static_cast<std::size_t>(n);
    const HarmonicRun& run = runs_[un];
    const double co = cos_[un], si = sin_[un], dco = run.sign * co, dsi = run.sign * si;
    const Complex* hs = hs_.data() + un * 3;
    const double* bs = foot_sum + static_cast<std::size_t>(harmonic_first_pair_[un]) * 3;
    double* fh = force + run.first_mode;
    const double* a = rf + run.cos_slot;
    if (n == 0) {
      for (int i = 0; i < run.pairs; ++i, bs += 3) fh[i] += a[i] + (bs[0] * hs[0].real() + bs[1] * hs[1].real() + bs[2] * hs[2].real());
      continue;
    }
    const double* b = rf + run.sin_slot;
    // conj(σ_x) = i for n > 0
    const double hx_re = -hs[0].imag(), hx_im = hs[0].real();
    for (int i = 0; i < run.pairs; ++i, bs += 3) {
      const double y_re = bs[0] * hx_re + bs[1] * hs[1].real() + bs[2] * hs[2].real();
      const double y_im = bs[0] * hx_im + bs[1] * hs[1].imag() + bs[2] * hs[2].imag();
      fh[2 * i] += a[i] * co - b[i] * dsi + y_re;
      fh[2 * i + 1] += a[i] * si + b[i] * dco - y_im;
    }
  }
}

// Sleeper terms, fast path (x_s = x_0 + s d):
//   into the rail:  F(n) += ℓ sinc(k_nℓ/2) e^{−ik_n x_0} Ĥ(n mod S),   Ĥ(r) = Σ_s h_s e^{−2πi rs/S}
//   on sleeper s:   R_s = Re Σ_r A(r) e^{2πi rs/S} − width ℓ h_s,  A(r) = Σ_{m ≡ r} e(m) ℓ sinc e^{ik_m x_0}
// with h_s = β d_s + η ḋ_s and e(m) = Σ_i b_i W_i(m) (one-sided foot-integrated field).
// Fields at the foot points as two-sided harmonic series, G(m) for m = −N … N (index N + m):
// with Z = q_c − i q_s, u_{y,z} = Re Σ s Z e^{ikx} and u_x = Re Σ s (−iZ) e^{ikx} (n ≥ 1);
// the material velocity has Ż − iVkZ. The fast path stores β u + η w_mat in g_k_; the general
// path keeps β u (g_k_) and η w_mat (g_c_) apart because the per-sleeper factors differ.
void DiscretePadForce::synthesise(double speed, std::span<const double> q, std::span<const double> qdot) {
  const std::size_t nc = static_cast<std::size_t>(channels_);
  const std::size_t mid = static_cast<std::size_t>(n_max_) * nc;
  std::fill(g_k_.begin() + static_cast<std::ptrdiff_t>(mid), g_k_.end(), Complex(0.0));
  if (!fast_) std::fill(g_c_.begin() + static_cast<std::ptrdiff_t>(mid), g_c_.end(), Complex(0.0));
  for (int p = 0; p < pairs_; ++p) {
    const int n = pair_n_[static_cast<std::size_t>(p)], m0 = pair_mode_[static_cast<std::size_t>(p)];
    const double k = n * k1_;
    Complex z, zv;
    if (n == 0) {
      z = q[static_cast<std::size_t>(m0)];
      zv = qdot[static_cast<std::size_t>(m0)];
    } else {
      z = {q[static_cast<std::size_t>(m0)], -q[static_cast<std::size_t>(m0 + 1)]};
      const Complex zd{qdot[static_cast<std::size_t>(m0)], -qdot[static_cast<std::size_t>(m0 + 1)]};
      zv = zd + Complex(speed * k * z.imag(), -speed * k * z.real());  // Ż − iVkZ
    }
    const double* sh = shape_.data() + static_cast<std::size_t>(p) * nc;
    Complex* gk = g_k_.data() + mid + static_cast<std::size_t>(n) * nc;
    Complex* gc = fast_ ? nullptr : g_c_.data() + mid + static_cast<std::size_t>(n) * nc;
    for (int c = 0; c < 3; ++c) {
      Complex zk = beta_[c] * z, zc = eta_[c] * zv;
      if (c == 0 && n > 0) {  // σ_x = −i
        zk = {zk.imag(), -zk.real()};
        zc = {zc.imag(), -zc.real()};
      }
      const double* s = sh + c * nf_;
      Complex* a = gk + c * nf_;
      if (fast_) {
        const Complex zz = zk + zc;
        for (int i = 0; i < nf_; ++i) a[i] += s[i] * zz;
      } else {
        Complex* b = gc + c * nf_;
        for (int i = 0; i < nf_; ++i) {
          a[i] += s[i] * zk;
          b[i] += s[i] * zc;
        }
      }
    }
  }
  // halve positive harmonics, mirror conjugates to the negative side
  for (std::vector<Complex>* g : {&g_k_, &g_c_}) {
    if (g->empty()) continue;
    for (int n = 1; n <= n_max_; ++n) {
      Complex* pos = g->data() + mid + static_cast<std::size_t>(n) * nc;
      Complex* neg = g->data() + mid - static_cast<std::size_t>(n) * nc;
      for (std::size_t ch = 0; ch < nc; ++ch) {
        pos[ch] *= 0.5;
        neg[ch] = std::conj(pos[ch]);
      }
    }
  }
}

// F(n) = −Σ_j K(jS) G(n + jS), K(jS) = S ℓ sinc(jπℓ/d) e^{ij 2π x_0/d}
void DiscretePadForce::convolve_fast(double x0) {
  const std::size_t nc = static_cast<std::size_t>(channels_);
  const double theta = 2.0 * std::numbers::pi * x0 / bay_;
  const int jmax = (2 * n_max_) / sleepers_;
  for (int n = 0; n <= n_max_; ++n) {
    Complex* f = f_.data() + static_cast<std::size_t>(n) * nc;
    for (std::size_t ch = 0; ch < nc; ++ch) f[ch] = 0.0;
    for (int j = -jmax; j <= jmax; ++j) {
      const int m = n + j * sleepers_;
      if (m < -n_max_ || m > n_max_) continue;
      const Complex kern = -(sleepers_ * footprint_ * sinc_[static_cast<std::size_t>(std::abs(j) * sleepers_)]) * expi(j * theta);
      const Complex* g = g_k_.data() + static_cast<std::size_t>(m + n_max_) * nc;
      for (std::size_t ch = 0; ch < nc; ++ch) f[ch] += mul(kern, g[ch]);
    }
  }
}

// K(Δ) = ℓ sinc(Δk_1ℓ/2) Σ_s κ_s e^{iΔk_1x_s} (Δ ≥ 0; K(−Δ) = conj K(Δ)), then the full convolution
void DiscretePadForce::convolve_general(double time, double speed) {
  const std::size_t nc = static_cast<std::size_t>(channels_);
  std::fill(kernel_k_.begin(), kernel_k_.end(), Complex(0.0));
  std::fill(kernel_c_.begin(), kernel_c_.end(), Complex(0.0));
  for (int s = 0; s < sleepers_; ++s) {
    const double xs = sleeper_x_[static_cast<std::size_t>(s)] - speed * time;
    const double kk = kappa_k_[static_cast<std::size_t>(s)], kc = kappa_c_[static_cast<std::size_t>(s)];
    const Complex step = expi(k1_ * xs);
    Complex e = 1.0;
    for (int d = 0; d <= 2 * n_max_; ++d) {
      // re-seed the rotation every 64 steps to keep its rounding at the 1e-15 level
      if (d % 64 == 0) e = expi(d * k1_ * xs);
      kernel_k_[static_cast<std::size_t>(d)] += kk * e;
      kernel_c_[static_cast<std::size_t>(d)] += kc * e;
      e = mul(e, step);
    }
  }
  for (int d = 0; d <= 2 * n_max_; ++d) {
    kernel_k_[static_cast<std::size_t>(d)] *= footprint_ * sinc_[static_cast<std::size_t>(d)];
    kernel_c_[static_cast<std::size_t>(d)] *= footprint_ * sinc_[static_cast<std::size_t>(d)];
  }
  for (int n = 0; n <= n_max_; ++n) {
    Complex* f = f_.data() + static_cast<std::size_t>(n) * nc;
    for (std::size_t ch = 0; ch < nc; ++ch) f[ch] = 0.0;
    for (int m = -n_max_; m <= n_max_; ++m) {
      const int d = m - n;
      const Complex kk = d >= 0 ? kernel_k_[static_cast<std::size_t>(d)] : std::conj(kernel_k_[static_cast<std::size_t>(-d)]);
      const Complex kc = d >= 0 ? kernel_c_[static_cast<std::size_t>(d)] : std::conj(kernel_c_[static_cast<std::size_t>(-d)]);
      const Complex* gk = g_k_.data() + static_cast<std::size_t>(m + n_max_) * nc;
      const Complex* gc = g_c_.data() + static_cast<std::size_t>(m + n_max_) * nc;
      for (std::size_t ch = 0; ch < nc; ++ch) f[ch] -= mul(kk, gk[ch]) + mul(kc, gc[ch]);
    }
  }
}

// Sleeper terms, fast path (x_s = x_0 + s d):
//   into the rail:  F(n) += ℓ sinc(k_nℓ/2) e^{−ik_n x_0} Ĥ(n mod S),   Ĥ(r) = Σ_s h_s e^{−2πi rs/S}
//   on sleeper s:   R_s = Re Σ_r A(r) e^{2πi rs/S} − width ℓ h_s,  A(r) = Σ_{m ≡ r} e(m) ℓ sinc e^{ik_m x_0}
// with h_s = β d_s + η ḋ_s and e(m) = Σ_i b_i W_i(m) (one-sided foot-integrated field).
void DiscretePadForce::foot_integrated_field_from_g() {
  const std::size_t nc = static_cast<std::size_t>(channels_);
  for (int n = 0; n <= n_max_; ++n) {
    const Complex* g = g_k_.data() + static_cast<std::size_t>(n + n_max_) * nc;
    for (int c = 0; c < 3; ++c) {
      Complex ec = 0.0;
      for (int i = 0; i < nf_; ++i) ec += foot_weight_[static_cast<std::size_t>(i)] * g[c * nf_ + i];
      e_[static_cast<std::size_t>(n) * 3 + static_cast<std::size_t>(c)] = n > 0 ? 2.0 * ec : ec;
    }
  }
}

void DiscretePadForce::sleeper_terms_fast(std::span<const double> d, std::span<const double> v, std::span<double> sleeper_force) {
  const auto S = static_cast<std::size_t>(sleepers_);
  const auto half = S / 2, nr = half + 1;  // h real: Ĥ(S − r) = conj Ĥ(r), so only r ≤ S/2 is formed
  for (std::size_t i = 0; i < S; ++i)
    for (std::size_t c = 0; c < 3; ++c) h_work_[c * S + i] = beta_[c] * d[i * 3 + c] + eta_[c] * v[i * 3 + c];
  dft_.forward(h_work_.data(), h_re_.data(), h_im_.data());
  std::fill(a_re_.begin(), a_re_.end(), 0.0);
  std::fill(a_im_.begin(), a_im_.end(), 0.0);
  for (std::size_t un = 0, r = 0; un <= static_cast<std::size_t>(n_max_); ++un, r = r + 1 == S ? 0 : r + 1) {  // r = n mod S
    const bool mirrored = r > half;
    const std::size_t rr = mirrored ? S - r : r;
    const double scale = footprint_ * sinc_[un];
    const Complex base{scale * cos_[un], -scale * sin_[un]};  // ℓ sinc e^{−ik_n x_0}
    for (std::size_t c = 0; c < 3; ++c) {
      const Complex hh{h_re_[c * nr + rr], mirrored ? -h_im_[c * nr + rr] : h_im_[c * nr + rr]};
      hs_[un * 3 + c] = mul(base, hh);
      // Re Σ_r A(r) e^{2πirs/S} = Re Σ_{r ≤ S/2} Â(r) e^{2πirs/S} with Â(r) = A(r) + conj A(S − r)
      const Complex a = mul(std::conj(base), e_[un * 3 + c]);
      a_re_[c * nr + rr] += a.real();
      a_im_[c * nr + rr] += mirrored ? -a.imag() : a.imag();
    }
  }
  // R_s = Re Σ_r Â(r) e^{2πirs/S} − width ℓ h_s
  dft_.synthesise(a_re_.data(), a_im_.data(), reaction_work_.data());
  for (std::size_t i = 0; i < S; ++i)
    for (std::size_t c = 0; c < 3; ++c) sleeper_force[i * 3 + c] += reaction_work_[c * S + i] - width_ * footprint_ * h_work_[c * S + i];
}

// cos/sin(k_n x_0), n = 0 … n_max, by angle addition (one sincos per 64 harmonics: each
// re-seed bounds the drift of the recurrence at the 1e-15 level)
void DiscretePadForce::rotation_table(double x0) {
  const double c1 = std::cos(k1_ * x0), s1 = std::sin(k1_ * x0);
  double c = 1.0, sn = 0.0;
  for (int n = 0; n <= n_max_; ++n) {
    if (n % 64 == 0) {
      c = std::cos(n * k1_ * x0);
      sn = std::sin(n * k1_ * x0);
    }
    cos_[static_cast<std::size_t>(n)] = c;
    sin_[static_cast<std::size_t>(n)] = sn;
    const double cn = c * c1 - sn * s1;
    sn = sn * c1 + c * s1;
    c = cn;
  }
}

// Same sums sleeper by sleeper, with the factors κ_s and arbitrary positions.
void DiscretePadForce::sleeper_terms_general(double time, double speed, std::span<const double> d, std::span<const double> v,
                                             std::span<double> sleeper_force) {
  const std::size_t nc = static_cast<std::size_t>(channels_);
  std::fill(hs_.begin(), hs_.end(), Complex(0.0));
  for (int s = 0; s < sleepers_; ++s) {
    const auto us = static_cast<std::size_t>(s);
    const double xs = sleeper_x_[us] - speed * time;
    const double kk = kappa_k_[us], kc = kappa_c_[us];
    double h[3];
    for (int c = 0; c < 3; ++c) h[c] = kk * beta_[c] * d[us * 3 + static_cast<std::size_t>(c)] + kc * eta_[c] * v[us * 3 + static_cast<std::size_t>(c)];
    double reaction[3] = {0, 0, 0};
    const Complex step = expi(-k1_ * xs);
    Complex e = 1.0;
    for (int n = 0; n <= n_max_; ++n) {
      if (n % 64 == 0) e = expi(-n * k1_ * xs);
      const Complex base = footprint_ * sinc_[static_cast<std::size_t>(n)] * e;
      const Complex* gk = g_k_.data() + static_cast<std::size_t>(n + n_max_) * nc;
      const Complex* gc = g_c_.data() + static_cast<std::size_t>(n + n_max_) * nc;
      for (int c = 0; c < 3; ++c) {
        hs_[static_cast<std::size_t>(n) * 3 + static_cast<std::size_t>(c)] += h[c] * base;
        Complex ek = 0.0, ecc = 0.0;
        for (int i = 0; i < nf_; ++i) {
          ek += foot_weight_[static_cast<std::size_t>(i)] * gk[c * nf_ + i];
          ecc += foot_weight_[static_cast<std::size_t>(i)] * gc[c * nf_ + i];
        }
        const Complex em = (n > 0 ? 2.0 : 1.0) * (kk * ek + kc * ecc);
        reaction[c] += mul(std::conj(base), em).real();
      }
      e = mul(e, step);
    }
    for (int c = 0; c < 3; ++c) sleeper_force[us * 3 + static_cast<std::size_t>(c)] += reaction[c] - width_ * footprint_ * h[c];
  }
}

// Q_c − i Q_s = Σ conj(σ) (B s) F(n), F including the sleeper term (same at every foot point)
void DiscretePadForce::project(std::span<double> modal_force) const {
  const std::size_t nc = static_cast<std::size_t>(channels_);
  for (int p = 0; p < pairs_; ++p) {
    const int n = pair_n_[static_cast<std::size_t>(p)], m0 = pair_mode_[static_cast<std::size_t>(p)];
    const double* sb = shape_b_.data() + static_cast<std::size_t>(p) * nc;
    const Complex* f = f_.data() + static_cast<std::size_t>(n) * nc;
    const Complex* hs = hs_.data() + static_cast<std::size_t>(n) * 3;
    Complex y = 0.0;
    for (int c = 0; c < 3; ++c) {
      Complex acc = 0.0;
      double sum_b = 0.0;
      for (int i = 0; i < nf_; ++i) {
        acc += sb[c * nf_ + i] * f[c * nf_ + i];
        sum_b += sb[c * nf_ + i];
      }
      acc += sum_b * hs[c];
      if (c == 0 && n > 0) acc = {-acc.imag(), acc.real()};  // conj(σ_x) = i
      y += acc;
    }
    modal_force[static_cast<std::size_t>(m0)] += y.real();
    if (n > 0) modal_force[static_cast<std::size_t>(m0 + 1)] -= y.imag();
  }
}

void DiscretePadForce::add_forces(double time, double speed, std::span<const double> q, std::span<const double> qdot,
                                  std::span<const double> sleeper_displacement, std::span<const double> sleeper_velocity,
                                  std::span<double> modal_force, std::span<double> sleeper_force) {
  check_span(q.size(), modes_, "q");
  check_span(qdot.size(), modes_, "qdot");
  check_span(modal_force.size(), modes_, "modal_force");
  check_span(sleeper_displacement.size(), 3 * sleepers_, "sleeper_displacement");
  check_span(sleeper_velocity.size(), 3 * sleepers_, "sleeper_velocity");
  check_span(sleeper_force.size(), 3 * sleepers_, "sleeper_force");
  const double x0 = sleeper_x_[0] - speed * time;
  if (blocks_) {
    rotation_table(x0);
    rotate_into_blocks(speed, q, qdot);
    sleeper_terms_fast(sleeper_displacement, sleeper_velocity, sleeper_force);
    add_block_forces(modal_force);
    return;
  }
  synthesise(speed, q, qdot);
  if (fast_) {
    convolve_fast(x0);
    foot_integrated_field_from_g();
    rotation_table(x0);
    sleeper_terms_fast(sleeper_displacement, sleeper_velocity, sleeper_force);
  } else {
    convolve_general(time, speed);
    sleeper_terms_general(time, speed, sleeper_displacement, sleeper_velocity, sleeper_force);
  }
  project(modal_force);
}

}  // namespace wtsim::support

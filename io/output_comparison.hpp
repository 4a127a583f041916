#pragma once
/// Error of one wtsim output file (A, the run under test) against another (B, the reference),
/// channel by channel — the accuracy-study and "results unchanged" tool behind `wtsim compare`.
///
/// Both files are sampled onto the coarser of the two output grids, restricted to the time
/// overlap: the coarser file's own samples are used as they are and the finer file is linearly
/// interpolated onto them (exact where the fine grid contains the coarse times, e.g. 100 kHz
/// against 50 kHz). Per channel (a time-series variable, or one column of a labelled one such
/// as wheel=left):
///   rms_error / max_error      of e = a − b over the common grid, in the channel's unit;
///   *_relative                 the same divided by B's dynamic rms (rms about B's mean), so a
///                              static offset (the axle load) does not hide a dynamic error;
///   band differences           1/3-octave band levels L_A − L_B in dB (model/spectrum: Welch
///                              PSD integrated over exact IEC 61260 band edges).
/// Incompatible files (a channel missing in one, different labels or units, no time overlap,
/// non-finite samples) throw io::InputError: the CLI exits with 2.
#include <optional>
#include <string>
#include <vector>

namespace wtsim::io {

struct ComparisonOptions {
  std::vector<std::string> variables;  ///< empty: every time-series variable (they must match)
  double band_fmin = 0.0;              ///< Hz, lowest band centre; 0 → max(10 Hz, 4 PSD lines)
  double band_fmax = 0.0;              ///< Hz, highest band centre; 0 → below Nyquist of the grid
};

struct BandDifference {
  double nominal = 0.0;                  ///< Hz, IEC nominal centre
  std::optional<double> difference_db;   ///< L_A − L_B, dB; empty when either band power is zero
};

struct ChannelComparison {
  std::string variable;
  std::string label;  ///< "wheel=left" for a labelled column, "" for a scalar series
  std::string units;
  double reference_mean = 0.0;         ///< B's mean over the overlap, channel unit
  double reference_dynamic_rms = 0.0;  ///< B's rms about its mean, channel unit
  double rms_error = 0.0;              ///< rms of A − B, channel unit
  double max_error = 0.0;              ///< max |A − B|, channel unit
  double max_error_time = 0.0;         ///< s, where |A − B| is largest
  std::optional<double> rms_relative;  ///< rms_error / reference_dynamic_rms (empty if that is 0)
  std::optional<double> max_relative;  ///< max_error / reference_dynamic_rms
  std::vector<BandDifference> bands;   ///< empty when the overlap is too short for a spectrum
  [[nodiscard]] std::optional<double> max_abs_band_difference_db() const;
  [[nodiscard]] std::string name() const { return label.empty() ? variable : variable + "[" + label + "]"; }
};

struct TimeAlignment {
  double a_start = 0.0, a_end = 0.0, b_start = 0.0, b_end = 0.0;  ///< s, first/last record
  double a_interval = 0.0, b_interval = 0.0;                      ///< s, mean output interval
  double overlap_start = 0.0, overlap_end = 0.0;                  ///< s
  double start_offset = 0.0;  ///< s, a_start − b_start
  double end_offset = 0.0;    ///< s, a_end − b_end
  std::size_t samples = 0;    ///< points of the common (coarser) grid inside the overlap
  char grid = 'B';            ///< whose samples form the common grid: 'A' or 'B'
  bool same_grid = false;     ///< both files sampled at the same times (to 1e-9 of an interval)
};

struct ComparisonResult {
  std::string file_a, file_b;
  std::string run_status_a, run_status_b;  ///< the files' run_status ("" if absent)
  TimeAlignment alignment;
  std::vector<ChannelComparison> channels;
};

ComparisonResult compare_outputs(const std::string& file_a, const std::string& file_b,
                                 const ComparisonOptions& options = {});

}  // namespace wtsim::io

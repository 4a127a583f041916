#pragma once
/// `wtsim sweep collect`: one NetCDF file for a whole sweep, readable with plain
/// xarray.open_dataset.
///
/// Layout. The study dimensions are the axes (grid: one dimension per axis, named by the
/// axis; zip: one dimension named by the first axis, the other axes as coordinates on it) and
/// `realization` where seeds are swept; each has its swept values as coordinate variable, so
/// `ds.sel(speed=…)` selects by parameter value (xarray indexes only dimension coordinates).
/// The `case` dimension lists the members in manifest order (file, case hash, status, run
/// time), for tools that want one row per run; each swept value is a coordinate on it
/// (`case_<axis>`, and `case_seed`, `case_realization` with seeds), so
/// ds.sel(<axis>=ds.case_<axis>, …) maps the study variables onto `case`.
/// Per member, on the study dimensions (× wheel where the channel has one): min/max/rms of
/// every time-series channel, 1/3-octave band levels of the main channels (contact forces,
/// rail velocities), contact-loss counts, run time and status; optionally the full time series
/// when all members share one time axis. Members that are not complete give NaN and their
/// status says why.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "runner/sweep_manifest.hpp"

namespace wtsim::runner {

struct CollectOptions {
  bool time_series = false;  ///< also write the full time series (all members must share `time`)
  bool overwrite = false;
};

struct CollectReport {
  std::size_t members = 0, complete = 0;
  std::vector<std::pair<std::size_t, std::string>> incomplete;  ///< member index, status
  std::vector<std::string> notes;  ///< e.g. why the time series were not written
};

CollectReport collect_sweep(const SweepManifest& manifest, const std::string& output_path, const CollectOptions& options);

/// Event counts of a run from its `event_counts` attribute ("left wheel: contact loss: 3; …"):
/// the sum of the counts whose name contains `event` and starts with `prefix` ("" = any).
long count_events(const std::string& event_counts, const std::string& event, const std::string& prefix = "");

}  // namespace wtsim::runner

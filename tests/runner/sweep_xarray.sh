#!/usr/bin/env bash
# sweep.nc opens with plain xarray.open_dataset and selects by parameter value (grid, zip and
# seeds sweeps); the swept values are coordinates on `case` and map the summaries onto it; the
# member files combine with open_mfdataset(combine="nested", concat_dim="case")
# (docs/sweeps.md); the sweep plot script runs. Exit 77 (ctest: skipped) when python3-xarray is missing.
set -euo pipefail
wtsim=$1 src=$2 work=$3
py=/usr/bin/python3
"$py" -c "import xarray, dask, matplotlib, netCDF4" 2>/dev/null || { echo "skipped: python3-xarray/dask/matplotlib/netCDF4 missing"; exit 77; }
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$wtsim" sweep run "$src/tests/data/sweeps/lumped_speeds.sweep.toml" --dir grid --jobs 2 >/dev/null 2>&1
"$wtsim" sweep collect "$src/tests/data/sweeps/lumped_speeds.sweep.toml" --dir grid -o grid.nc >/dev/null
"$wtsim" sweep run "$src/tests/data/sweeps/lumped_seeds.sweep.toml" --dir seeds --jobs 2 >/dev/null 2>&1
"$wtsim" sweep collect "$src/tests/data/sweeps/lumped_seeds.sweep.toml" --dir seeds -o seeds.nc >/dev/null
"$wtsim" sweep run "$src/tests/data/sweeps/lumped_zip.sweep.toml" --dir zip --jobs 2 >/dev/null 2>&1
"$wtsim" sweep collect "$src/tests/data/sweeps/lumped_zip.sweep.toml" --dir zip -o zip.nc >/dev/null
"$py" - <<'PY'
import glob
import numpy as np
import xarray as xr

ds = xr.open_dataset("grid.nc")
assert ds.sizes["speed"] == 3 and ds.sizes["pad_stiffness"] == 2 and ds.sizes["case"] == 6, ds.sizes
one = ds.sel(speed=60.0, pad_stiffness=5e8)
assert str(one.status.values) == "completed", one.status.values
assert int(one.member) == 3
member = xr.open_dataset("grid/members/member_000003.nc")
rms = float(np.sqrt((member.normal_contact_force ** 2).mean()))
assert abs(float(one.normal_contact_force_rms) - rms) <= 1e-12 * rms, (float(one.normal_contact_force_rms), rms)
lev = ds.normal_contact_force_band_level.sel(speed=80.0, pad_stiffness=2e8).sel(band=1000.0)
assert np.isfinite(float(lev))
assert ds.normal_contact_force_rms.sel(speed=[40.0, 80.0]).shape == (2, 2)

s = xr.open_dataset("seeds.nc")
assert s.sizes["realization"] == 3 and s.sizes["speed"] == 2
assert list(s.seed.values) == [1, 2, 3]
r = s.normal_contact_force_rms.sel(speed=83.333333333333329)
assert r.dims == ("realization",) and len(set(np.round(r.values, 6))) == 3, r.values  # seeds differ
# zip: one study dimension (the first axis), the other axis a coordinate on it
z = xr.open_dataset("zip.nc")
assert z.sizes["speed"] == 3 and "pad_stiffness" not in z.sizes and z.sizes["case"] == 3, z.sizes
assert "pad_stiffness" in z.coords and float(z.pad_stiffness.sel(speed=60.0)) == 5e8
assert int(z.sel(speed=80.0).member) == 2 and str(z.sel(speed=80.0).status.values) == "completed"

# the swept values are coordinates on `case` (not data variables), and the recipe of
# docs/sweeps.md maps every per-member summary onto `case`, in member order
for d, dims in ((ds, ("speed", "pad_stiffness")), (z, ("speed",)), (s, ("speed", "realization"))):
    names = ["case_" + k for k in dims]
    assert all(n in d.coords and d[n].dims == ("case",) for n in names), list(d.coords)
    assert "case_status" in d.data_vars and "case_speed" not in d.data_vars
    by_case = d.sel({k: d["case_" + k] for k in dims})
    assert by_case.status.dims == ("case",), by_case.status.dims
    assert list(by_case.member.values) == list(d.case.values), (by_case.member.values, d.case.values)
    assert list(by_case.status.values) == list(d.case_status.values)
    assert np.array_equal(by_case.run_time.values, d.case_run_time.values, equal_nan=True)
assert list(s.sel(speed=s.case_speed, realization=s.case_realization).seed.values) == list(s.case_seed.values)

# open_mfdataset recipe of docs/sweeps.md on the full member files
files = sorted(glob.glob("grid/members/member_*.nc"))
mf = xr.open_mfdataset(files, combine="nested", concat_dim="case")
assert mf.sizes["case"] == 6
assert np.allclose(mf.wheelset_speed.values, ds.case_speed.values)
print("xarray checks OK")
PY
"$py" "$src/tools/plot/plot_sweep.py" grid.nc --var normal_contact_force_band_level --band 1000 --x-scale 3.6 \
  --x-label "speed [km/h]" -o grid.png
"$py" "$src/tools/plot/plot_sweep.py" seeds.nc --var normal_contact_force_rms -o seeds.png
[ -s grid.png ] && [ -s seeds.png ]
echo "sweep xarray OK"

#!/usr/bin/env bash
# Runs every plot script on small wtsim outputs made here, so that a renamed variable or a
# broken script fails the test suite. Exit 77 (ctest: skipped) when matplotlib/netCDF4 are missing.
set -euo pipefail
wtsim=$1 src=$2 work=$3
py=/usr/bin/python3
mkdir -p "$work" && cd "$work"
"$py" -c "import matplotlib, netCDF4" 2>/dev/null || { echo "skipped: python3-matplotlib / python3-netcdf4 missing"; exit 77; }
"$wtsim" run "$src/cases/lumped_quickstart.toml" --set solver.end_time=0.01 --progress none --overwrite -o run.nc >/dev/null
"$wtsim" geometry --overwrite -o table.nc >/dev/null
"$wtsim" contact --load 60e3 --creepage 0.001,0.001,0 --overwrite --patch patch.nc >/dev/null
"$wtsim" contact --strip-study --overwrite -o study.nc >/dev/null
"$wtsim" modes --no-cache --set track.rail.f_max=3000 --set track.window_length=6 --overwrite -o modes.nc >/dev/null
"$wtsim" spectrum run.nc --var normal_contact_force --overwrite -o spec.nc >/dev/null
"$py" "$src/tools/plot/plot_time_history.py" run.nc --zoom 0:0.002 -o run.png
"$py" "$src/tools/plot/plot_spectrum.py" spec.nc -o spec.png
"$py" "$src/tools/plot/plot_geometry.py" table.nc -o geometry.png
"$py" "$src/tools/plot/plot_contact_patch.py" patch.nc -o patch.png
"$py" "$src/tools/plot/plot_strip_study.py" study.nc -o study.png
"$py" "$src/tools/plot/plot_modes.py" modes.nc -o modes.png
"$wtsim" receptance --no-cache --set track.rail.f_max=2000 --set track.window_length=12 --set track.rail.mesh_size_head=0.012 \
  --set track.rail.mesh_size=0.016 --f 50:2000:40 --overwrite -o rec.nc >/dev/null
"$py" "$src/tools/plot/plot_receptance.py" rec.nc -o rec.png
"$py" "$src/tools/plot/paper_figures.py" --wtsim "$wtsim" --quick -o paper --page paper/results.md >/dev/null
# the page template filled from the quick runs: no placeholder left (paper_numbers.py fails on one)
grep -q "^## Table 2" paper/results.md || { echo "paper/results.md incomplete"; exit 1; }
# a one-generation growth run of the tests' small growth case
"$wtsim" grow "$src/tests/data/growth_small.toml" --generations 1 --jobs 1 --progress none --overwrite -o grow.nc >/dev/null
"$py" "$src/tools/plot/plot_growth.py" grow.nc --wear grow.nc.work/g00001_p1_wear.nc -o grow
for f in paper/results.md paper/fig11b_wheelset_models_wtsim_mode.png paper/fig4_receptance.png paper/fig5_rail_modes.png paper/fig7_strip_study.png paper/fig8_contact_patch.png grow_spectra.png grow_rate.png grow_profile.png grow_wear.png run.png spec.png geometry.png patch.png study.png modes.png rec.png; do [ -s "$f" ] || { echo "missing $f"; exit 1; }; done
echo "plot scripts OK"

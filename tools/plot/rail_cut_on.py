#!/usr/bin/python3
"""Classify the rail's section branches from their shapes (the cut-on table of docs/rail.md).

usage: wtsim modes CASE --component rail -o modes.nc
       /usr/bin/python3 tools/plot/rail_cut_on.py modes.nc [-o table.md]

For each section shape written by `wtsim modes -o` (the branches j at the first harmonic n = 1,
k = 2 pi / L, i.e. just above cut-on) it reports, with area weights (element area / 6 to each of
its six nodes):
  axial   share of the axial displacement u_x in the weighted sum of |u|^2;
  theta_y share of u_x explained by a rigid rotation of the section about the lateral axis
          beyond a uniform u_x: u_x = a + b (z - z_c) (the vertical-shear branch: the sections
          rotate against the bending, Timoshenko cut-on sqrt(kappa G A / (rho I_y)));
  theta_z the same for a rotation about the vertical axis, u_x = a + c (y - y_c) (lateral shear);
  twist   share of the in-plane motion explained by a rigid in-plane rotation beyond a translation;
  roll head / roll foot  in-plane rotation (least squares) of the head and the foot zones,
          relative to the largest |u| (sign: opposite for the first web bending branch);
  foot / web / head  share of the in-plane motion |u_y|^2 + |u_z|^2 in the three zones
          (foot: lowest 20 % of the height, head: top 30 %, web between);
  sym     in-plane symmetry about y = 0: +1 symmetric (u_y odd, u_z even), -1 antisymmetric;
and a label from these numbers. Prints a markdown table.
"""
import argparse
import sys

import netCDF4
import numpy as np


def classify(r):
    if r["f0"] < 1.0:  # starts at 0 Hz: a rigid-section branch
        if r["axial"] > 0.5:
            return "axial (rigid section)"
        if r["twist"] > 0.9:
            return "torsion (rigid section)"
        return "lateral bending (rigid section)" if r["sym"] < 0 else "vertical bending (rigid section)"
    if r["axial"] > 0.5:
        if r["rot_y"] > 0.8:
            return "vertical shear: sections rotate about the lateral axis"
        if r["rot_z"] > 0.8:
            return "lateral shear: sections rotate about the vertical axis"
        return "axial / warping"
    if r["foot"] > 0.6 and r["sym"] > 0:
        return "foot flapping (symmetric)"
    if r["sym"] < 0:
        if r["roll_head"] * r["roll_foot"] < 0:
            return "web bending: head and foot roll in opposition"
        return "web bending: head and foot roll together"
    return "symmetric in-plane"


def branches(modes_path):
    """One dict per section shape of the modes file: the measures above, f0 = f(k -> 0) and a label."""
    with netCDF4.Dataset(modes_path) as ds:
        y = np.asarray(ds["node_y"][:])
        z = np.asarray(ds["node_z"][:])
        el = np.asarray(ds["element_nodes"][:]).astype(int)
        f = np.asarray(ds["shape_frequency"][:])
        ux, uy, uz = (np.asarray(ds[v][:]) for v in ("shape_ux", "shape_uy", "shape_uz"))
        k1 = float(np.asarray(ds["wavenumber"][1]))
    w = np.zeros_like(y)
    for e in el:
        p = np.stack([y[e[:3]], z[e[:3]]], axis=1)
        area = 0.5 * abs((p[1, 0] - p[0, 0]) * (p[2, 1] - p[0, 1]) - (p[2, 0] - p[0, 0]) * (p[1, 1] - p[0, 1]))
        w[e] += area / 6.0
    z_lo, z_hi = z.min(), z.max()
    h = z_hi - z_lo
    zone_foot = z < z_lo + 0.2 * h
    zone_head = z > z_hi - 0.3 * h
    zone_web = ~zone_foot & ~zone_head
    zc = np.sum(w * z) / np.sum(w)
    yc = np.sum(w * y) / np.sum(w)
    # mirror map for the symmetry measure: node closest to (-y, z)
    pts = np.stack([y, z], axis=1)
    mirror = np.array([np.argmin(np.sum((pts - np.array([-yi, zi])) ** 2, axis=1)) for yi, zi in pts])

    def explained(u, basis):
        coef, *_ = np.linalg.lstsq(basis * np.sqrt(w)[:, None], u * np.sqrt(w), rcond=None)
        r = u - basis @ coef
        return 1.0 - np.sum(w * r * r) / max(np.sum(w * u * u), 1e-300)

    one = np.ones_like(y)
    with netCDF4.Dataset(modes_path) as ds:
        f0 = np.asarray(ds["dispersion_frequency"][0, :])

    def inplane_rigid(j, mask):
        # u_y = a - phi (z - z0), u_z = b + phi (y - y0): least squares over the zone
        yy, zz, ww = y[mask], z[mask], w[mask]
        y0, z0 = np.sum(ww * yy) / np.sum(ww), np.sum(ww * zz) / np.sum(ww)
        n = len(yy)
        A = np.zeros((2 * n, 3))
        A[:n, 0] = 1.0
        A[:n, 2] = -(zz - z0)
        A[n:, 1] = 1.0
        A[n:, 2] = yy - y0
        u = np.concatenate([uy[j][mask], uz[j][mask]])
        sw = np.sqrt(np.concatenate([ww, ww]))
        coef, *_ = np.linalg.lstsq(A * sw[:, None], u * sw, rcond=None)
        res = u - A @ coef
        ct, *_ = np.linalg.lstsq(A[:, :2] * sw[:, None], u * sw, rcond=None)
        rt = u - A[:, :2] @ ct
        norm = max(np.sum(sw**2 * u**2), 1e-300)
        return coef[2], (np.sum(sw**2 * rt**2) - np.sum(sw**2 * res**2)) / norm

    rows = []
    for j in range(len(f)):
        ex, ey, ez = (np.sum(w * u[j] ** 2) for u in (ux, uy, uz))
        total = ex + ey + ez
        inplane = w * (uy[j] ** 2 + uz[j] ** 2)
        ip = max(np.sum(inplane), 1e-300)
        sym_num = np.sum(w * (uy[j] * -uy[j][mirror] + uz[j] * uz[j][mirror]))
        sym = sym_num / max(np.sum(w * (uy[j] ** 2 + uz[j] ** 2)), 1e-300)
        vals = dict(
            f=f[j], axial=ex / total,
            rot_y=explained(ux[j], np.stack([one, z - zc], axis=1)) - explained(ux[j], one[:, None]),
            rot_z=explained(ux[j], np.stack([one, y - yc], axis=1)) - explained(ux[j], one[:, None]),
            foot=np.sum(inplane[zone_foot]) / ip, web=np.sum(inplane[zone_web]) / ip, head=np.sum(inplane[zone_head]) / ip,
            sym=sym, f0=f0[j] if j < len(f0) else np.nan)
        umax = np.max(np.sqrt(ux[j] ** 2 + uy[j] ** 2 + uz[j] ** 2))
        vals["twist"] = inplane_rigid(j, np.ones_like(y, dtype=bool))[1]
        vals["roll_head"] = inplane_rigid(j, zone_head)[0] * h / umax
        vals["roll_foot"] = inplane_rigid(j, zone_foot)[0] * h / umax
        vals["label"] = classify(vals)
        rows.append(vals)
    return rows, k1


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("modes", help="NetCDF from wtsim modes --component rail -o")
    ap.add_argument("-o", "--output", help="write the markdown table here as well")
    a = ap.parse_args(argv)
    rows, k1 = branches(a.modes)
    lines = [f"Section branches at n = 1 (k = {k1:.4f} 1/m), {a.modes}:", "",
             "| j | f(k→0) (Hz) | f(n=1) (Hz) | axial | θ_y | θ_z | twist | foot | web | head | sym | roll head / foot | branch |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for j, r in enumerate(rows):
        lines.append(f"| {j} | {r['f0']:.1f} | {r['f']:.1f} | {r['axial']:.3f} | {r['rot_y']:.3f} | {r['rot_z']:.3f} | "
                     f"{r['twist']:.2f} | {r['foot']:.2f} | {r['web']:.2f} | {r['head']:.2f} | {r['sym']:+.2f} | "
                     f"{r['roll_head']:+.2f} / {r['roll_foot']:+.2f} | {r['label']} |")
    text = "\n".join(lines) + "\n"
    sys.stdout.write(text)
    if a.output:
        with open(a.output, "w") as fh:
            fh.write(text)


if __name__ == "__main__":
    main()

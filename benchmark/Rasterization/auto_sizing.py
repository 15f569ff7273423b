#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The automatic size (afsm mesh --auto: curves and faces rasterized, a Cartesian background
graded by the slope) beside Gmsh 4.8.4's curvature-based size (-clcurv N, N = 360 / angle
elements per full turn, with the same -clmin and -clmax), on every model of the shared corpus.

Per model and mesher: triangles, failed faces, whole-process wall time, peak memory, the
smallest and largest edge, the largest distance to the CAD (meshstat --cad) against the bound
that alpha_max implies, and for afsm the rasterization figures (boxes, background cells, their
size over the sample lengths, times) and the slope the mesh saw along its edges.

The bound: a piece of length l whose tangents (or normals) turn by at most alpha deviates from
its chord by l tan(alpha / 4) / 2 ~ alpha l / 8; a triangle of side l on such a surface lies
within kappa R^2 / 2 = alpha l / 6 of it (R = l / sqrt 3 its circumradius, kappa l <= alpha);
edges up to sqrt 2 times the size (the conformity band) double that: alpha h / 3. Where Lmin
stops the angle criterion, a chord of Lmin over a feature of radius r stays within
min(2 r, Lmin^2 / (8 r)) <= Lmin / 2. So B = max(alpha Lmax / 3, Lmin / 2).

Usage (from the project root, after building with -DAFSM_WITH_OCCT=ON):
  /usr/bin/python3 benchmark/Rasterization/auto_sizing.py --afsm build/src/afsm \\
      --meshstat /path/to/meshstat [--angle 15] [--models a.step ...] [--out results/auto]
"""

import argparse
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
from corpus import CORPUS, run  # noqa: E402  (the same process runner and corpus folder)


def meshstat(ms, mesh, cad):
    p = subprocess.run([ms, "--cad", cad, "--no-selfint", mesh],
                       stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, timeout=1800)
    try:
        return json.loads(p.stdout)
    except json.JSONDecodeError:
        return None


def diagonal_of(afsm, model):
    out = subprocess.run([afsm, "info", model], stdout=subprocess.PIPE,
                         stderr=subprocess.DEVNULL, text=True).stdout
    for tok in out.split(","):
        if "bounding-box diagonal" in tok:
            return float(tok.split()[-1])
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--afsm", required=True)
    ap.add_argument("--meshstat", required=True)
    ap.add_argument("--gmsh", default="gmsh")
    ap.add_argument("--angle", type=float, default=15.0)
    ap.add_argument("--models", nargs="*")
    ap.add_argument("--timeout", type=float, default=600)
    ap.add_argument("--gmsh-memory-gb", type=float, default=8,
                    help="address-space limit for Gmsh (its -clcurv runs away on some models)")
    ap.add_argument("--out", default=os.path.join(HERE, "..", "results", "auto"))
    a = ap.parse_args()
    models = a.models or sorted(f for f in os.listdir(CORPUS)
                                if f.rsplit(".", 1)[-1].lower() in ("step", "stp", "iges", "igs", "brep"))
    work = tempfile.mkdtemp(prefix="afsm_auto_")
    rows = []
    for m in models:
        path = m if os.path.isabs(m) else os.path.join(CORPUS, m)
        name = os.path.basename(path)
        diag = diagonal_of(a.afsm, path)
        lmin, lmax = diag / 500, diag / 40
        alpha = math.radians(a.angle)
        bound = max(alpha * lmax / 3, lmin / 2)
        # afsm --auto
        out, rep = os.path.join(work, name + ".afsm.stl"), os.path.join(work, name + ".json")
        rc, wall, peak, text = run([a.afsm, "mesh", path, "-o", out, "--auto", "--angle",
                                    str(a.angle), "--report", rep, "-q"], a.timeout)
        row = {"model": name, "mesher": "afsm --auto", "rc": rc, "wall_s": round(wall, 2),
               "peak_mib": round(peak), "lmin": lmin, "lmax": lmax, "bound": bound}
        try:
            r = json.load(open(rep))
            au = r["automatic_size"]
            row.update(triangles=r["triangles"], failed_faces=r["failed_faces"],
                       curve_boxes=au["curve_boxes"], surface_boxes=au["surface_boxes"],
                       cells=au["leaves"], raster_s=round(au["seconds_rasterize"], 2),
                       octree_s=round(au["seconds_octree"], 2),
                       cell_over_length_median=round(au["cell_over_sample_length"]["median"], 3),
                       slope_median=round(au["size_slope_along_edges"]["median"], 3),
                       slope_max=round(au["size_slope_along_edges"]["max"], 3),
                       checks_passed=all(s["passed"] for s in r["solids"]))
        except (OSError, KeyError, json.JSONDecodeError):
            row["note"] = text.strip().splitlines()[-1][:200] if text.strip() else ""
        if os.path.exists(out):
            st = meshstat(a.meshstat, out, path)
            if st:
                row.update(edge_min=st["edge_length"]["min"], edge_max=st["edge_length"]["max"],
                           max_distance=st["cad"]["max"], max_rel_diag=st["cad"]["max_rel_diag"])
        rows.append(row)
        print(json.dumps(row), flush=True)
        # Gmsh -clcurv with the same Lmin, Lmax and elements per turn, front2d, one thread.
        gout = os.path.join(work, name + ".gmsh.msh")
        limit = int(a.gmsh_memory_gb * 1024 * 1024)
        per_turn = round(360 / a.angle)
        rc, wall, peak, text = run(["bash", "-c", f"ulimit -v {limit}; exec {a.gmsh} '{path}' -2 "
                                    f"-algo front2d -clcurv {per_turn} -clmin {lmin} -clmax {lmax} "
                                    f"-nt 1 -o '{gout}'"], a.timeout)
        row = {"model": name, "mesher": f"gmsh -clcurv {per_turn}", "rc": rc,
               "wall_s": round(wall, 2), "peak_mib": round(peak), "lmin": lmin, "lmax": lmax,
               "bound": bound}
        if rc == 0 and os.path.exists(gout):
            st = meshstat(a.meshstat, gout, path)
            if st:
                row.update(triangles=st["triangles"], edge_min=st["edge_length"]["min"],
                           edge_max=st["edge_length"]["max"], max_distance=st["cad"]["max"],
                           max_rel_diag=st["cad"]["max_rel_diag"],
                           gamma_below_0_3=st.get("gamma", {}).get("frac_lt_0.3"))
        else:
            lines = [l for l in text.strip().splitlines() if "rror" in l or "xception" in l]
            row["note"] = (lines[-1] if lines else f"exit {rc}")[:200]
        for f in (gout,):
            if os.path.exists(f):
                os.remove(f)
        rows.append(row)
        print(json.dumps(row), flush=True)
    os.makedirs(os.path.dirname(a.out), exist_ok=True)
    keys = sorted({k for r in rows for k in r}, key=lambda k: list(rows[0]).index(k)
                  if k in rows[0] else 100)
    with open(a.out + ".csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    write_markdown(rows, a.out + ".md", a)


def fmt(x, spec=".3g"):
    return "" if x is None or x == "" else (format(x, spec) if isinstance(x, float) else str(x))


def write_markdown(rows, path, a):
    with open(path, "w") as f:
        f.write(f"Automatic size, alpha_max {a.angle} deg, Lmin = diagonal/500, Lmax = diagonal/40, "
                f"slope 0.3 (afsm defaults); Gmsh front2d -clcurv {round(360 / a.angle)} with the "
                "same -clmin/-clmax, one thread. B = max(alpha Lmax / 3, Lmin / 2).\n\n")
        f.write("| model | mesher | triangles | failed faces | wall s | edge min | edge max | "
                "max dist | B | dist <= B | cells | cell/len | raster s | octree s | slope max | note |\n")
        f.write("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            d = r.get("max_distance")
            ok = "" if d is None else ("yes" if d <= r["bound"] else "NO")
            f.write("| " + " | ".join([r["model"], r["mesher"], fmt(r.get("triangles")),
                                       fmt(r.get("failed_faces")), fmt(r["wall_s"]),
                                       fmt(r.get("edge_min")), fmt(r.get("edge_max")), fmt(d),
                                       fmt(r["bound"]), ok, fmt(r.get("cells")),
                                       fmt(r.get("cell_over_length_median")),
                                       fmt(r.get("raster_s")), fmt(r.get("octree_s")),
                                       fmt(r.get("slope_max")),
                                       r.get("note", "") if r["rc"] != 0 else ""]) + " |\n")


if __name__ == "__main__":
    main()

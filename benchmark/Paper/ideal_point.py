#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The paper's figures 7-9: the NURBS patch stretched 500:1 meshed with the standard ideal
point (figure 7: the invalid mesh) and with the improved one (figure 9: valid), and the
convergence history of the Newton iterations (figure 8: the mean log10 relative residual
before each step, over every ideal point of the run).

Runs the `stretched_ideal_point` example, renders both meshes (seen along the patch's normal)
and the history to PNG, and writes a JSON summary.

Usage: /usr/bin/python3 benchmark/Paper/ideal_point.py [--build build] [--size 0.1]
           [--out doc/benchmarks]
"""

import argparse
import csv
import json
import os
import re
import subprocess

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def read_off(path):
    words = open(path).read().split()
    assert words[0] == "OFF", path
    nv, nf = int(words[1]), int(words[2])
    xyz = [tuple(map(float, words[4 + 3 * i:7 + 3 * i])) for i in range(nv)]
    k = 4 + 3 * nv
    faces = []
    for _ in range(nf):
        n = int(words[k])
        faces.append([int(w) for w in words[k + 1:k + 1 + n]])
        k += 1 + n
    return xyz, faces


def signed_area(p):
    return 0.5 * sum(p[i][0] * p[(i + 1) % 3][1] - p[(i + 1) % 3][0] * p[i][1] for i in range(3))


def gamma(p):
    """2 r_in / R_circ of a triangle: 1 equilateral, 0 degenerate."""
    a, b, c = (((p[i][0] - p[(i + 1) % 3][0]) ** 2 + (p[i][1] - p[(i + 1) % 3][1]) ** 2) ** 0.5
               for i in range(3))
    area = abs(signed_area(p))
    return 16 * area * area / (a * b * c * (a + b + c)) if a * b * c > 0 else 0.0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--size", type=float, default=0.1)
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "benchmarks"))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    prefix = os.path.join(a.out, "stretched")
    exe = os.path.join(a.build, "examples", "stretched_ideal_point")
    p = subprocess.run([exe, repr(a.size), prefix], stdout=subprocess.PIPE, text=True)
    text = p.stdout
    summary = {"size": a.size, "improved_valid": p.returncode == 0,
               "command": f"/usr/bin/python3 benchmark/Paper/ideal_point.py --size {a.size}"}
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for ax, name in zip(axes, ("standard", "improved")):
        m = re.search(name + r" ideal point: (\w+), (\d+) triangles; (\d+) ideal points, "
                      r"(\d+) Newton steps, (\d+) restarts, (\d+) 3D fallbacks, (\d+) not", text)
        xyz, faces = read_off(f"{prefix}_{name}.off")
        # The patch is nearly flat in z: seen from above, a folded triangle turns clockwise.
        polys = [[xyz[v][:2] for v in f] for f in faces]
        flipped = sum(1 for q in polys if signed_area(q) <= 0)
        slivers = sum(1 for q in polys if gamma(q) < 0.3)
        summary[name] = {"triangles": int(m[2]), "ideal_points": int(m[3]),
                         "newton_steps": int(m[4]), "not_converged": int(m[7]),
                         "folded_triangles": flipped, "gamma_below_0_3": slivers}
        colours = ["#d62728" if signed_area(q) <= 0 else "#fdae6b" if gamma(q) < 0.3
                   else "#c6dbef" for q in polys]
        ax.add_collection(PolyCollection(polys, facecolors=colours, edgecolors="#08306b",
                                         linewidths=0.3))
        ax.autoscale()
        ax.set_aspect("equal")
        ax.set_title(f"{name} ideal point: {m[2]} triangles, {m[7]} of {m[3]} not converged,\n"
                     f"{slivers} with gamma < 0.3 (orange), {flipped} folded (red)", fontsize=9)
    plt.tight_layout()
    plt.savefig(os.path.join(a.out, "stretched_meshes.png"), dpi=110)
    rows = list(csv.DictReader(open(prefix + "_convergence.csv")))
    plt.figure(figsize=(6.5, 4.2))
    for name, style in (("standard", "o-"), ("improved", "s-")):
        pts = [(int(r["step"]), float(r[name])) for r in rows if r[name]]
        plt.plot(*zip(*pts), style, label=name)
        summary[name]["mean_log10_residual"] = [v for _, v in pts]
    plt.axhline(-6, color="grey", ls=":", label="convergence (1e-6)")
    plt.xlabel("Newton step")
    plt.ylabel("mean log10 relative residual")
    plt.title("Ideal-point iterations on the 500:1 stretched NURBS patch", fontsize=10)
    plt.legend()
    plt.grid(alpha=0.3)
    plt.tight_layout()
    plt.savefig(os.path.join(a.out, "ideal_point_convergence.png"), dpi=110)
    for ext in ("vtk", "off"):
        for name in ("standard", "improved"):
            os.remove(f"{prefix}_{name}.{ext}")
    json.dump(summary, open(os.path.join(a.out, "ideal_point.json"), "w"), indent=1)
    print(json.dumps(summary, indent=1))


if __name__ == "__main__":
    main()

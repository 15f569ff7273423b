#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Meshes every model of the shared CAD corpus with afsm and with Gmsh (front2d, del2d) at the
same uniform sizes, grades every mesh with meshstat, asks TetGen to build a volume mesh inside
it, and prints the figures side by side (Markdown) with the time ratios; a CSV keeps every row.

The size for a target triangle count N on a model of surface area A is
h = sqrt(4 A / (sqrt(3) N)): an equilateral triangle of side h has area sqrt(3)/4 h^2.
Times are whole processes (reading, meshing, writing), one thread, measured in the same run.
TetGen runs on each closed solid of our meshes (the report says which faces make it) and on
the whole mesh of the peers (their output does not say which surface belongs to which solid).

Usage (from the project root, after building with -DAFSM_WITH_OCCT=ON):
  /usr/bin/python3 benchmark/corpus.py --afsm build/src/afsm \\
      --meshstat /tmp/meshstat-build/meshstat [--triangles 20000 200000] [--models a.step ...]
"""

import argparse
import csv
import json
import math
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from compare import gmsh_failed_faces  # noqa: E402  (one reading of Gmsh's log)
CORPUS = os.path.normpath(os.path.join(HERE, "..", "..", "shared", "data", "cad"))


def run(cmd, timeout):
    """Runs cmd under /usr/bin/time; returns (exit code, wall seconds, peak MiB, output)."""
    with tempfile.NamedTemporaryFile("r", suffix=".time") as t:
        start = time.perf_counter()
        try:
            p = subprocess.run(["/usr/bin/time", "-f", "%M", "-o", t.name] + cmd,
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               stdin=subprocess.DEVNULL, timeout=timeout, text=True,
                               errors="replace")
            rc, out = p.returncode, p.stdout
        except subprocess.TimeoutExpired as e:
            rc = "timeout"
            out = e.stdout.decode(errors="replace") if isinstance(e.stdout, bytes) else ""
        wall = time.perf_counter() - start
        try:
            peak = int(t.read().strip().splitlines()[-1]) / 1024
        except (ValueError, IndexError):
            peak = float("nan")
    return rc, wall, peak, out


def area_of(afsm, model):
    out = subprocess.run([afsm, "info", model], stdout=subprocess.PIPE,
                         stderr=subprocess.DEVNULL, text=True).stdout
    m = re.search(r"area ([0-9.e+-]+)", out)
    return float(m.group(1)) if m else None


def grade(meshstat, mesh, h, model):
    if not os.path.exists(mesh):
        return {}
    p = subprocess.run([meshstat, "--size", repr(h), "--cad", model, "--no-merge", mesh],
                       stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
                       timeout=1800)
    try:
        return json.loads(p.stdout)
    except json.JSONDecodeError:
        return {}


def tetgen(mesh):
    """Whether TetGen builds a volume mesh inside the surface mesh (-p: the surface is a
    piecewise linear complex, -Y: keep it as it is, -Q: quiet)."""
    if not os.path.exists(mesh):
        return "no mesh"
    rc, _, _, out = run(["tetgen", "-pYQ", mesh], 900)
    base = mesh[:-len(".mesh")]
    ok = rc == 0 and os.path.exists(base + ".1.ele")
    for ext in (".1.ele", ".1.node", ".1.face", ".1.edge", ".1.smesh", ".1.mesh"):
        if os.path.exists(base + ext):
            os.remove(base + ext)
    if ok:
        return "yes"
    reason = [l for l in out.splitlines() if "error" in l.lower() or "intersect" in l.lower()]
    return "no: " + (reason[0].strip()[:60] if reason else f"exit {rc}")


def read_medit(path):
    """The vertices and the (a, b, c, reference) triangles of a Medit .mesh file."""
    words = open(path).read().split()
    points, tris, i = [], [], 0
    while i < len(words):
        if words[i] == "Vertices":
            n = int(words[i + 1])
            points = words[i + 2:i + 2 + 4 * n]
            i += 2 + 4 * n
        elif words[i] == "Triangles":
            n = int(words[i + 1])
            tris = [words[i + 2 + 4 * k:i + 6 + 4 * k] for k in range(n)]
            i += 2 + 4 * n
        else:
            i += 1
    return points, tris


def tetgen_per_solid(mesh, report):
    """TetGen on each closed solid of an afsm mesh on its own (the report lists each solid's
    faces; the Medit reference of a triangle is its face id + 1): solids of an assembly touch
    or overlap in the CAD, which no volume mesher accepts as one domain."""
    try:
        solids = [s for s in json.load(open(report))["solids"] if s["closed_expected"]]
    except (OSError, ValueError, KeyError):
        return "no report"
    if not solids:
        return "no closed solid"
    points, tris = read_medit(mesh)
    ok = 0
    first_failure = ""
    for s in solids:
        refs = {str(f + 1) for f in s["face_ids"]}
        sub = [t for t in tris if t[3] in refs]
        used = sorted({int(v) for t in sub for v in t[:3]})
        renum = {v: k + 1 for k, v in enumerate(used)}
        path = f"{mesh[:-len('.mesh')]}.solid{s['solid']}.mesh"
        with open(path, "w") as f:
            f.write(f"MeshVersionFormatted 2\nDimension 3\nVertices\n{len(used)}\n")
            for v in used:
                f.write(" ".join(points[4 * (v - 1):4 * v]) + "\n")
            f.write(f"Triangles\n{len(sub)}\n")
            f.write("".join(f"{renum[int(t[0])]} {renum[int(t[1])]} {renum[int(t[2])]} {t[3]}\n"
                            for t in sub))
            f.write("End\n")
        verdict = tetgen(path)
        os.remove(path)
        if verdict == "yes":
            ok += 1
        elif not first_failure:
            first_failure = f"; solid {s['solid']}: {verdict}"
    return f"{'yes' if ok == len(solids) else 'no'} ({ok}/{len(solids)} solids{first_failure})"


def figures(ms):
    g = ms.get("gamma", {})
    return {
        "triangles": ms.get("triangles"),
        "min_angle": ms.get("angle_deg", {}).get("min"),
        "gamma_min": g.get("min"), "gamma_p1": g.get("p1"), "gamma_median": g.get("median"),
        "conformity": (ms.get("size") or {}).get("conformity"),
        "boundary_edges": ms.get("boundary_edges"),
        "nonmanifold_edges": ms.get("nonmanifold_edges"),
        "self_intersections": ms.get("self_intersecting_pairs_within_component"),
        "max_distance_rel": (ms.get("cad") or {}).get("max_rel_diag"),
    }


def mesh_afsm(args, model, h, out):
    report = out + ".json"
    rc, wall, peak, _ = run([args.afsm, "mesh", model, "-o", out, "--size", repr(h),
                             "--report", report, "-q", "--allow-partial"], args.timeout)
    failed = None
    try:
        with open(report) as f:
            failed = json.load(f)["failed_faces"]
    except (OSError, ValueError, KeyError):
        pass
    return rc, wall, peak, failed


def mesh_gmsh(args, model, h, out, algo):
    rc, wall, peak, log = run(["gmsh", model, "-2", "-algo", algo, "-clmin", repr(h),
                               "-clmax", repr(h), "-nt", "1", "-o", out], args.timeout)
    return rc, wall, peak, gmsh_failed_faces(log)


def fmt(x, spec):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "–"
    return format(x, spec)


def print_tables(rows, args):
    print(f"Command: /usr/bin/python3 benchmark/corpus.py --afsm {args.afsm} --meshstat "
          f"{args.meshstat} --triangles {' '.join(map(str, args.triangles))}\n")
    for n in args.triangles:
        sel = [r for r in rows if r["target"] == n]
        print(f"### About {n} triangles\n")
        print("| model | mesher | failed faces | triangles | s | MiB | min angle | γ min | γ 1 % "
              "| γ median | conformity | boundary | non-manifold | self-int. | max dist/diag "
              "| TetGen |")
        print("|" + "---|" * 16)
        for r in sel:
            print(f"| {r['model']} | {r['mesher']} | {fmt(r['failed_faces'], 'd')} "
                  f"| {fmt(r['triangles'], 'd')} | {r['seconds']:.2f} | {r['peak_mib']:.0f} "
                  f"| {fmt(r['min_angle'], '.1f')} | {fmt(r['gamma_min'], '.3f')} "
                  f"| {fmt(r['gamma_p1'], '.3f')} | {fmt(r['gamma_median'], '.4f')} "
                  f"| {fmt(r['conformity'], '.3f')} | {fmt(r['boundary_edges'], 'd')} "
                  f"| {fmt(r['nonmanifold_edges'], 'd')} | {fmt(r['self_intersections'], 'd')} "
                  f"| {fmt(r['max_distance_rel'], '.1e')} | {r['tetgen']} |")
        print()

        def med(m, key):
            vals = [r[key] for r in sel if r["mesher"] == m and r[key] is not None]
            return statistics.median(vals) if vals else float("nan")

        def fails(m):
            return sum(r["failed_faces"] or 0 for r in sel if r["mesher"] == m)

        ours = sum(r["seconds"] for r in sel if r["mesher"] == "afsm")
        for peer in [m for m in args.meshers if m != "afsm"]:
            theirs = sum(r["seconds"] for r in sel if r["mesher"] == peer)
            ratio = ours / theirs if theirs else float("nan")
            print(f"- afsm vs {peer}: total time {ours:.1f} s vs {theirs:.1f} s (ratio "
                  f"{ratio:.2f}); median over the models of the median γ "
                  f"{med('afsm', 'gamma_median'):.4f} vs {med(peer, 'gamma_median'):.4f}, of the "
                  f"size conformity {med('afsm', 'conformity'):.3f} vs "
                  f"{med(peer, 'conformity'):.3f}; failed faces {fails('afsm')} vs {fails(peer)}")
        print()


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--afsm", required=True, help="the afsm executable")
    ap.add_argument("--meshstat", required=True, help="meshstat built with OpenCASCADE")
    ap.add_argument("--triangles", type=int, nargs="+", default=[20000, 200000])
    ap.add_argument("--models", nargs="*", help="file names in the corpus (default: all)")
    ap.add_argument("--meshers", nargs="+", default=["afsm", "front2d", "del2d"])
    ap.add_argument("--timeout", type=float, default=900, help="seconds per mesher run")
    ap.add_argument("--csv", default="corpus_results.csv")
    ap.add_argument("--work", default=None, help="where the meshes go (default: a temporary "
                                                 "directory)")
    args = ap.parse_args()
    if not os.path.isdir(CORPUS):
        sys.exit(f"corpus.py: {CORPUS} is absent")
    work = args.work or tempfile.mkdtemp(prefix="afsm_corpus_")
    os.makedirs(work, exist_ok=True)
    manifest = open(os.path.join(CORPUS, "MANIFEST.tsv")).read().splitlines()[1:]
    models = args.models or [l.split("\t")[0] for l in manifest if l.strip()]
    rows = []
    for n in args.triangles:
        for name in models:
            model = os.path.join(CORPUS, name)
            area = area_of(args.afsm, model)
            if not area:
                print(f"{name}: afsm info cannot read it", file=sys.stderr)
                continue
            h = math.sqrt(4 * area / (math.sqrt(3) * n))
            for mesher in args.meshers:
                out = os.path.join(work, f"{name}.{n}.{mesher}.mesh")
                if os.path.exists(out):
                    os.remove(out)
                if mesher == "afsm":
                    rc, wall, peak, failed = mesh_afsm(args, model, h, out)
                else:
                    rc, wall, peak, failed = mesh_gmsh(args, model, h, out, mesher)
                row = {"model": name, "target": n, "size": h, "mesher": mesher, "exit": rc,
                       "seconds": wall, "peak_mib": peak, "failed_faces": failed}
                row.update(figures(grade(args.meshstat, out, h, model)))
                if mesher == "afsm":
                    row["tetgen"] = tetgen_per_solid(out, out + ".json")
                else:
                    row["tetgen"] = tetgen(out)
                rows.append(row)
                print(json.dumps(row), file=sys.stderr, flush=True)
    with open(args.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    print_tables(rows, args)


if __name__ == "__main__":
    main()

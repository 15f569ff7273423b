#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Meshes every model of a corpus folder with afsm (at a target triangle count and with the
default automatic size) and with Gmsh front2d at the same size, grades every mesh with meshstat,
and writes one row per model and mesher with the verdict and, for a failure, its class.

A mesh is valid when the mesher exited 0 (Gmsh: wrote a mesh and meshed every face), and
meshstat finds no self-intersecting pair inside one edge-connected component, no non-manifold
edge, and no boundary edge unless the model has free edges (an open shell).

The size for a target count N on a model of area A is h = sqrt(A / (0.433 N)).

Usage (from the project root, after building with -DAFSM_WITH_OCCT=ON):
  /usr/bin/python3 benchmark/robustness.py --afsm build/src/afsm \\
      --meshstat /tmp/meshstat-build/meshstat --corpus ../shared/data/cad-extended \\
      [--triangles 20000] [--runs size auto gmsh] [--jobs 2] [--out results/robust]
"""

import argparse
import concurrent.futures
import csv
import json
import math
import os
import re
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def run(cmd, timeout):
    """(exit code or 'timeout' or 'signal N', wall seconds, combined output)."""
    start = time.perf_counter()
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           stdin=subprocess.DEVNULL, timeout=timeout, text=True,
                           errors="replace")
        rc = p.returncode if p.returncode >= 0 else f"signal {-p.returncode}"
        out = p.stdout
    except subprocess.TimeoutExpired as e:
        rc = "timeout"
        out = e.stdout.decode(errors="replace") if isinstance(e.stdout, bytes) else (e.stdout or "")
    return rc, time.perf_counter() - start, out


def model_info(afsm, model):
    rc, _, out = run([afsm, "info", model], 120)
    area = re.search(r"area ([0-9.e+-]+)", out)
    faces = re.search(r"(\d+) faces", out)
    free = re.search(r"(\d+) free edges", out)
    return (float(area.group(1)) if area else None, int(faces.group(1)) if faces else 0,
            int(free.group(1)) if free else 0, rc, out.strip().splitlines()[-1:] if out else [])


def meshstat(tool, mesh, h, model):
    if not os.path.exists(mesh):
        return {}
    cmd = [tool, "--no-merge", mesh] if h is None else [tool, "--size", repr(h), "--no-merge", mesh]
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
                           timeout=600)
        return json.loads(p.stdout)
    except (subprocess.TimeoutExpired, json.JSONDecodeError):
        return {}


def afsm_class(rc, out, report):
    """The failure class of an afsm run from its exit code, report and output."""
    if rc == "timeout":
        return "hang"
    if isinstance(rc, str):
        return "crash (" + rc + ")"
    try:
        r = json.load(open(report))
    except (OSError, ValueError):
        r = None
    if rc == 2:
        return "refused: " + (out.strip().splitlines() or ["?"])[-1][:120]
    if r is None:
        return f"exit {rc}: " + (out.strip().splitlines() or ["?"])[-1][:120]
    reasons = [f.get("reason", f["status"]) for f in r.get("faces", [])
               if f["status"] not in ("meshed", "not meshed")]
    if rc == 5:
        d = r.get("cad_defects", [])
        if not d and reasons:  # faces refused for faults of their own
            return f"CAD defect [refused faces]: {len(reasons)} faces: {reasons[0][:120]}"
        kinds = sorted({x["kind"] for x in d})
        return (f"CAD defect [{', '.join(kinds)}]: {len(d)} face pairs: "
                + (d[0]["description"][:120] if d else "?"))
    if reasons:
        statuses = sorted({f["status"] for f in r["faces"]
                           if f["status"] not in ("meshed", "not meshed")})
        return f"{len(reasons)} failed faces [{', '.join(statuses)}]: {reasons[0][:120]}"
    bad = [s for s in r.get("solids", []) if not s.get("passed", True)]
    if bad:
        s = bad[0]
        what = []
        if s.get("self_intersecting_pairs"):
            what.append(f"{s['self_intersecting_pairs']} self-intersecting pairs")
        if s.get("boundary_edges"):
            what.append(f"{s['boundary_edges']} boundary edges")
        if s.get("nonmanifold_edges"):
            what.append(f"{s['nonmanifold_edges']} non-manifold edges")
        if s.get("misoriented_edges"):
            what.append(f"{s['misoriented_edges']} misoriented edges")
        return f"check failed on {len(bad)} solids: " + ", ".join(what)
    return f"exit {rc}"


def verdict(ms, free_edges):
    """'' when meshstat finds the mesh valid, else what is wrong."""
    if not ms:
        return "no mesh"
    what = []
    si = ms.get("self_intersecting_pairs_within_component")
    if si is None:
        what.append("self-intersection unchecked")
    elif si:
        what.append(f"{si} self-intersecting pairs")
    if ms.get("nonmanifold_edges"):
        what.append(f"{ms['nonmanifold_edges']} non-manifold edges")
    if ms.get("boundary_edges") and not free_edges:
        what.append(f"{ms['boundary_edges']} boundary edges")
    return ", ".join(what)


def one(args, name, work):
    model = os.path.join(args.corpus, name)
    area, faces, free, rc, last = model_info(args.afsm, model)
    rows = []
    base = {"model": name, "faces": faces, "free_edges": free}
    if not area or faces == 0:
        # A file without faces (or unreadable) must be refused by afsm mesh with exit 2.
        out_path = os.path.join(work, name + ".none.msh")
        rc, wall, out = run([args.afsm, "mesh", model, "-o", out_path, "-q"], args.timeout)
        rows.append(dict(base, run="faceless", exit=rc, seconds=round(wall, 2),
                         valid=rc == 2, triangles=0, gamma_p1=None, gamma_median=None,
                         gamma_below_0_3=None,
                         conformity=None, failure="" if rc == 2 else f"exit {rc}",
                         message=(out.strip().splitlines() or [""])[-1][:160]))
        return rows
    h = math.sqrt(area / (0.433 * args.triangles))
    for kind in args.runs:
        mesh = os.path.join(work, f"{name}.{kind}.msh")
        report = mesh + ".json"
        for p in (mesh, report):
            if os.path.exists(p):
                os.remove(p)
        if kind == "gmsh":
            rc, wall, out = run(["gmsh", model, "-2", "-algo", "front2d", "-clmin", repr(h),
                                 "-clmax", repr(h), "-nt", "1", "-o", mesh], args.timeout)
            failed = len(re.findall(r"Error\s*:.*[Ff]ailed to mesh (surface|face)|Impossible to "
                                    r"mesh periodic surface", out))
            fail = ("hang" if rc == "timeout" else
                    f"exit {rc}" if rc != 0 else
                    f"{failed} failed faces" if failed else "")
            ms = meshstat(args.meshstat, mesh, h, model)
        else:
            cmd = [args.afsm, "mesh", model, "-o", mesh, "--report", report, "-q"]
            cmd += ["--size", repr(h)] if kind == "size" else []
            rc, wall, out = run(cmd, args.timeout)
            fail = "" if rc == 0 else afsm_class(rc, out, report)
            ms = meshstat(args.meshstat, mesh, h if kind == "size" else None, model)
        v = verdict(ms, free) if not fail else ""
        g = ms.get("gamma", {})
        rows.append(dict(base, run=kind, exit=rc, seconds=round(wall, 2),
                         valid=not fail and not v, triangles=ms.get("triangles"),
                         gamma_p1=g.get("p1"), gamma_median=g.get("median"),
                         gamma_below_0_3=g.get("frac_lt_0.3"),
                         conformity=(ms.get("size") or {}).get("conformity"),
                         failure=fail or (f"meshstat: {v}" if v else ""), message=""))
        if not args.keep:
            for p in (mesh, report):
                if os.path.exists(p):
                    os.remove(p)
    return rows


def summary(rows, args):
    lines = [f"Corpus {os.path.basename(os.path.normpath(args.corpus))}, "
             f"{args.triangles} triangles; command: /usr/bin/python3 benchmark/robustness.py "
             f"--corpus {args.corpus} --triangles {args.triangles} --runs {' '.join(args.runs)}",
             ""]
    faceless = [r for r in rows if r["run"] == "faceless"]
    if faceless:
        lines.append(f"- face-less files refused with exit 2: "
                     f"{sum(r['valid'] for r in faceless)} of {len(faceless)}")
    for kind in args.runs:
        sel = [r for r in rows if r["run"] == kind]
        if not sel:
            continue
        valid = sum(r["valid"] for r in sel)
        slow = sum(1 for r in sel if r["seconds"] > 60)
        total = sum(r["seconds"] for r in sel)
        lines.append(f"- {kind}: {valid} of {len(sel)} valid, {slow} over 60 s, "
                     f"total {total:.0f} s")
        good = [r for r in sel if r["valid"] and r["gamma_p1"] is not None]
        if good:
            slivery = [r for r in good if (r["gamma_below_0_3"] or 0) > 0.005]
            p1 = sorted(r["gamma_p1"] for r in good)
            lines.append(f"  - shape: median over valid meshes of γ 1 % {p1[len(p1) // 2]:.3f}; "
                         f"{len(slivery)} valid meshes with more than 0.5 % below γ 0.3"
                         + (": " + ", ".join(f"{r['model']} {100 * r['gamma_below_0_3']:.2f} %"
                                             for r in sorted(slivery, key=lambda r:
                                                             -r["gamma_below_0_3"])[:12])
                            if slivery else ""))
        classes = {}
        for r in sel:
            if not r["valid"]:
                c = re.sub(r"\d+", "N", r["failure"].split(":")[0])
                classes[c] = classes.get(c, 0) + 1
        for c, n in sorted(classes.items(), key=lambda x: -x[1]):
            lines.append(f"  - {n}: {c}")
    lines.append("")
    lines.append("| model | run | exit | s | valid | triangles | γ 1 % | γ median | < 0.3 | failure |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        if not r["valid"] or args.all_rows:
            f = lambda x, s: "–" if x is None else format(x, s)
            lines.append(f"| {r['model']} | {r['run']} | {r['exit']} | {r['seconds']} "
                         f"| {'yes' if r['valid'] else 'no'} | {f(r['triangles'], 'd')} "
                         f"| {f(r['gamma_p1'], '.3f')} | {f(r['gamma_median'], '.4f')} "
                         f"| {f(r['gamma_below_0_3'] and 100 * r['gamma_below_0_3'], '.2f')} "
                         f"| {(r['failure'] or r['message']).replace('|', '/')} |")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--afsm", required=True)
    ap.add_argument("--meshstat", required=True)
    ap.add_argument("--corpus", default=os.path.join(HERE, "..", "..", "shared", "data",
                                                     "cad-extended"))
    ap.add_argument("--triangles", type=int, default=20000)
    ap.add_argument("--runs", nargs="+", default=["size", "auto", "gmsh"],
                    choices=["size", "auto", "gmsh"])
    ap.add_argument("--models", nargs="*", help="file names in the corpus (default: all)")
    ap.add_argument("--timeout", type=float, default=120)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--keep", action="store_true", help="keep the meshes and reports")
    ap.add_argument("--all-rows", action="store_true", help="list valid rows too")
    ap.add_argument("--work", default=None)
    ap.add_argument("--out", default="robustness", help="writes OUT.csv and OUT.md")
    args = ap.parse_args()
    if not os.path.isdir(args.corpus):
        sys.exit(f"robustness.py: {args.corpus} is absent")
    work = args.work or tempfile.mkdtemp(prefix="afsm_robust_")
    os.makedirs(work, exist_ok=True)
    manifest = os.path.join(args.corpus, "MANIFEST.tsv")
    if args.models:
        models = args.models
    elif os.path.exists(manifest):
        models = [l.split("\t")[0] for l in open(manifest).read().splitlines()[1:] if l.strip()]
    else:
        models = sorted(f for f in os.listdir(args.corpus) if not f.startswith("."))
    rows = []
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        for res in pool.map(lambda m: one(args, m, work), models):
            for r in res:
                print(json.dumps(r), file=sys.stderr, flush=True)
            rows.extend(res)
    with open(args.out + ".csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    text = summary(rows, args)
    with open(args.out + ".md", "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    main()

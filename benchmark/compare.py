#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The comparison driver: meshes each model with every mesher at the same uniform size and
writes one row per run (CSV and JSON), graded by one piece of the package's code
(`afsm grade`: the same reader, quality, self-intersection and CAD-distance code for every
mesher's file).

Meshers (each a function from (model, size, output) to a process to run):
  afsm-<priority>-<ideal point>   ours: old-sides-first / shortest-side-first x improved /
                                  standard
  gmsh-<algo>-nt<k>               Gmsh 4.8.4: meshadapt, del2d, front2d; one and two threads
  netgen                          Netgen 6.2 through nglib (afsm_peer_netgen)
  cgal-remesh / -mesh3 / -mesh2   CGAL 5.5 (afsm_peer_cgal): isotropic remeshing of the
                                  OpenCASCADE tessellation, Mesh_3 boundary, Mesh_2 per face

The size for N triangles on a model of area A is h = sqrt(4 A / (sqrt(3) N)) (an equilateral
triangle of side h has area sqrt(3)/4 h^2). The default run takes N = 10 000 on the corpus
(about 18 minutes here); --full adds N = 25 000 (about 30 minutes more). Times are whole processes (reading, meshing, writing) under
/usr/bin/time, in the same run; a run is stopped after --timeout (30) seconds and --memory
(8) GiB. All meshes of a model are graded by one `afsm grade` call.

`--triangles auto` compares the automatic sizes instead: ours (`afsm mesh --auto`) and Gmsh's
size from curvature between the same bounds (`-clmin D/500 -clmax D/40 -clcurv 24`, D the
bounding-box diagonal: our defaults, 15 degrees per element); conformity and distances are
measured against D/500 there, and the meshers without an automatic size are not run.

Usage (from the project root, after building with -DAFSM_WITH_OCCT=ON
-DAFSM_BUILD_BENCHMARKS=ON in build/):
  /usr/bin/python3 benchmark/compare.py [--build build] [--full] [--models a.step ...]
      [--meshers afsm gmsh ...] [--out benchmark/results/compare]
"""

import argparse
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
CORPUS = os.path.normpath(os.path.join(ROOT, "..", "shared", "data", "cad"))

FIELDS = ["model", "faces", "target_triangles", "size", "mesher", "options", "status",
          "message", "triangles", "wall_s", "cpu_s", "peak_mib", "triangles_per_s",
          "failed_faces", "min_angle", "max_angle", "gamma_min", "gamma_p1", "gamma_p5",
          "gamma_median", "gamma_mean", "gamma_below_0_3", "size_conformity",
          "boundary_edges", "nonmanifold_edges", "self_intersecting_pairs",
          "self_intersecting_pairs_within_component", "distance_max",
          "distance_rms", "distance_max_over_size", "size_histogram"]


def run(cmd, timeout, memory_gib):
    """Runs cmd under /usr/bin/time with an address-space limit; returns (exit code or
    'timeout', wall s, CPU s, peak MiB, output)."""
    limit = f"ulimit -v {int(memory_gib * 1024 * 1024)}; exec \"$@\""
    with tempfile.NamedTemporaryFile("r", suffix=".time") as t:
        start = time.perf_counter()
        try:
            p = subprocess.run(["bash", "-c", limit, "run", "/usr/bin/time", "-f", "%U %S %M",
                                "-o", t.name] + cmd, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                               timeout=timeout, text=True, errors="replace",
                               start_new_session=True)
            rc, out = p.returncode, p.stdout
        except subprocess.TimeoutExpired as e:
            rc = "timeout"
            out = e.stdout.decode(errors="replace") if isinstance(e.stdout, bytes) else ""
            subprocess.run(["pkill", "-9", "-f", cmd[-1]], stderr=subprocess.DEVNULL)
        wall = time.perf_counter() - start
        cpu, peak = float("nan"), float("nan")
        try:
            words = t.read().strip().splitlines()[-1].split()
            cpu = float(words[0]) + float(words[1])
            peak = int(words[2]) / 1024
        except (ValueError, IndexError):
            pass
    return rc, wall, cpu, peak, out


def model_info(afsm, model):
    """(area, faces, bounding-box diagonal) of a model, from `afsm info`."""
    out = subprocess.run([afsm, "info", model], stdout=subprocess.PIPE,
                         stderr=subprocess.DEVNULL, text=True).stdout
    a = re.search(r"area ([0-9.e+-]+)", out)
    f = re.search(r"(\d+) faces", out)
    d = re.search(r"diagonal ([0-9.e+-]+)", out)
    return ((float(a.group(1)) if a else None), (int(f.group(1)) if f else None),
            (float(d.group(1)) if d else None))


def last_error(log):
    """The line of a failed run's output that says why."""
    lines = [l.strip() for l in log.splitlines() if l.strip()]
    for pattern in (r"error|exception|cannot|abort|terminate|needs|assertion|no triangle",
                    r"fail"):
        for l in reversed(lines):
            if re.search(pattern, l, re.I):
                return l[:200]
    return lines[-1][:200] if lines else ""


def gmsh_failed_faces(log):
    failed = set()
    for line in log.splitlines():
        if ("Error" in line or "invalid" in line or "fail" in line.lower()) and "urface" in line:
            failed.update(int(s) for s in re.findall(r"urface (\d+)", line))
    return len(failed)


# ---- the meshers: each returns (command, output file, how to count failed faces) ---------

def afsm_mesher(priority, ideal):
    def mesher(tools, model, h, base):
        out = base + ".msh"
        size = ["--auto"] if isinstance(h, Automatic) else ["--size", repr(h)]
        cmd = [tools["afsm"], "mesh", model, "-o", out] + size + [
            "--priority", priority, "--ideal-point", ideal, "--report", base + ".json", "-q",
            "--allow-partial", "--max-triangles", "2e7"]

        def failed(_log):
            try:
                with open(base + ".json") as f:
                    return json.load(f)["failed_faces"]
            except (OSError, ValueError, KeyError):
                return None
        return cmd, out, failed
    return mesher


def gmsh_mesher(algo, threads):
    def mesher(tools, model, h, base):
        out = base + ".msh"
        if isinstance(h, Automatic):  # our automatic size's bounds and angle, by curvature
            size = ["-clmin", repr(h.lmin), "-clmax", repr(h.lmax), "-clcurv",
                    repr(360 / h.angle)]
        else:
            size = ["-clmin", repr(h), "-clmax", repr(h)]
        return ([tools["gmsh"], model, "-2", "-algo", algo] + size +
                ["-nt", str(threads), "-format", "msh41", "-o", out], out, gmsh_failed_faces)
    return mesher


class Automatic(float):
    """The automatic size: ours (`afsm mesh --auto`); a peer that has one (Gmsh: by curvature,
    between two bounds) gets our bounds and angle, the others are not run. As a number it is lmin, the
    length the grades measure conformity and distances against."""

    def __new__(cls, lmin, lmax, angle):
        a = super().__new__(cls, lmin)
        a.lmin, a.lmax, a.angle = lmin, lmax, angle
        return a


def automatic_size(diagonal):
    """Our automatic size's default bounds and angle on a model of that bounding-box diagonal
    (`afsm mesh --help`: Lmin = diagonal / 500, Lmax = diagonal / 40, 15 degrees)."""
    return Automatic(diagonal / 500, diagonal / 40, 15.0)


def netgen_mesher(tools, model, h, base):
    out = base + ".off"
    return [tools["netgen"], model, repr(h), out], out, lambda _log: None


def failed_faces_line(log):
    """The count afsm_peer_cgal mesh2 prints of the faces Mesh_2 could not refine."""
    m = re.search(r"failed faces: (\d+)", log)
    return int(m.group(1)) if m else None


def cgal_mesher(mode):
    def mesher(tools, model, h, base):
        out = base + ".off"
        return [tools["cgal"], mode, model, repr(h), out], out, failed_faces_line
    return mesher


MESHERS = [
    ("afsm-old-improved", "afsm", "--priority old-sides-first --ideal-point improved",
     afsm_mesher("old-sides-first", "improved")),
    ("afsm-shortest-improved", "afsm", "--priority shortest-side-first --ideal-point improved",
     afsm_mesher("shortest-side-first", "improved")),
    ("afsm-old-standard", "afsm", "--priority old-sides-first --ideal-point standard",
     afsm_mesher("old-sides-first", "standard")),
    ("afsm-shortest-standard", "afsm", "--priority shortest-side-first --ideal-point standard",
     afsm_mesher("shortest-side-first", "standard")),
]
for _algo in ("meshadapt", "del2d", "front2d"):
    for _nt in (1, 2):
        MESHERS.append((f"gmsh-{_algo}-nt{_nt}", "gmsh", f"-algo {_algo} -nt {_nt}",
                        gmsh_mesher(_algo, _nt)))
MESHERS.append(("netgen", "netgen", "nglib maxh=h, other parameters default", netgen_mesher))
for _mode, _what in (("remesh", "isotropic_remeshing of BRepMesh, B-rep edges protected"),
                     ("mesh3", "Mesh_3 facet_size h/sqrt3, edge_size h, boundary kept"),
                     ("mesh2", "Mesh_2 per face in parameter space, lifted")):
    MESHERS.append((f"cgal-{_mode}", "cgal", _what, cgal_mesher(_mode)))


def grade(tools, meshes, model, h):
    """The figures of each mesh by one `afsm grade` call (the CAD reference is built once);
    {path: (figures or None, error message)}. Exactly coincident points are merged, as a
    reader of the file would: a writer that repeats the points of one vertex (Mesh_3's boundary
    at non-manifold places) is not charged with boundary edges and self-intersections that are
    not there."""
    if not meshes:
        return {}
    p = subprocess.run([tools["afsm"], "grade"] + meshes + ["--cad", model, "--size", repr(h)],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=3600)
    try:
        out = json.loads(p.stdout)
    except json.JSONDecodeError:
        return {m: (None, "afsm grade: " + p.stderr.strip()[:200]) for m in meshes}
    if isinstance(out, dict):
        out = [out]
    return {g["mesh"]: (None, g["error"]) if "error" in g else (g, "") for g in out}


def row_of(model, faces, n, h, name, options, result, g, failed, message):
    rc, wall, cpu, peak, _ = result
    r = {k: "" for k in FIELDS}
    r.update(model=os.path.basename(model), faces=faces, target_triangles=n, size=h,
             mesher=name, options=options, wall_s=wall, cpu_s=cpu, peak_mib=peak,
             failed_faces="" if failed is None else failed)
    if g is None:
        r["status"] = "failed"
        r["message"] = message or f"exit {rc}"
        return r
    r["status"] = "ok" if rc == 0 else "partial"
    r["message"] = message
    d = g.get("distance") or {}
    q = g["gamma"]
    r.update(triangles=g["triangles"], triangles_per_s=g["triangles"] / wall if wall else "",
             min_angle=g["min_angle"], max_angle=g["max_angle"], gamma_min=q["min"],
             gamma_p1=q["p1"], gamma_p5=q["p5"], gamma_median=q["median"], gamma_mean=q["mean"],
             gamma_below_0_3=g["gamma_below_0_3"], size_conformity=g["size_conformity"],
             boundary_edges=g["boundary_edges"], nonmanifold_edges=g["nonmanifold_edges"],
             self_intersecting_pairs=g["self_intersecting_pairs"],
             self_intersecting_pairs_within_component=g[
                 "self_intersecting_pairs_within_component"],
             distance_max=d.get("max", ""), distance_rms=d.get("rms", ""),
             distance_max_over_size=d["max"] / h if d else "",
             size_histogram=" ".join(str(c) for c in g.get("size_histogram", {}).get("counts",
                                                                                     [])))
    return r


def find_tools(args):
    b = args.build
    tools = {"afsm": os.path.join(b, "src", "afsm"),
             "cgal": os.path.join(b, "benchmark", "afsm_peer_cgal"),
             "netgen": os.path.join(b, "benchmark", "afsm_peer_netgen"),
             "gmsh": shutil.which("gmsh") or ""}
    return {k: v for k, v in tools.items() if v and os.access(v, os.X_OK)}


MISSING = {"cgal": "afsm_peer_cgal not built (configure with -DAFSM_BUILD_BENCHMARKS=ON)",
           "netgen": "afsm_peer_netgen not built (install libnglib-dev, reconfigure)",
           "gmsh": "gmsh not installed (apt-get install gmsh)"}


def run_all(args):
    tools = find_tools(args)
    if "afsm" not in tools:
        sys.exit(f"compare.py: {args.build}/src/afsm not found: build with -DAFSM_WITH_OCCT=ON")
    models = args.models or sorted(os.path.join(CORPUS, f) for f in os.listdir(CORPUS)
                                   if not f.endswith(".tsv"))
    sizes = [10000] + ([25000] if args.full else [])
    if args.triangles:
        sizes = args.triangles
    meshers = [m for m in MESHERS if not args.meshers or m[1] in args.meshers or
               m[0] in args.meshers]
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    work = tempfile.mkdtemp(prefix="afsm_compare_")
    rows = []
    for model in models:
        area, faces, diagonal = model_info(tools["afsm"], model)
        for n in sizes:
            if not area:
                for name, kind, options, _ in meshers:
                    rows.append(row_of(model, faces, n, "", name, options,
                                       ("", math.nan, math.nan, math.nan, ""), None, None,
                                       "afsm info cannot read the model"))
                continue
            h = automatic_size(diagonal) if n == "auto" else math.sqrt(
                4 * area / (math.sqrt(3) * n))
            runs = []
            for name, kind, options, mesher in meshers:
                if n == "auto" and kind not in ("afsm", "gmsh"):
                    continue  # no automatic size of its own to compare
                if kind not in tools:
                    rows.append(row_of(model, faces, n, h, name, options,
                                       ("", math.nan, math.nan, math.nan, ""), None, None,
                                       MISSING[kind]))
                    continue
                base = os.path.join(work, f"{os.path.basename(model)}.{n}.{name}")
                cmd, out, failed_of = mesher(tools, model, h, base)
                result = run(cmd, args.timeout, args.memory)
                rc, log = result[0], result[4]
                msg = ""
                if rc == "timeout":
                    msg = f"stopped after {args.timeout:g} s"
                elif rc != 0:
                    msg = f"exit {rc}: {last_error(log)}"
                runs.append((name, options, base, out, result, failed_of(log), msg))
            grades = grade(tools, [r[3] for r in runs if os.path.exists(r[3])], model, h)
            for name, options, base, out, result, failed, msg in runs:
                g, grade_msg = grades.get(out, (None, ""))
                if g is None and not msg:
                    msg = grade_msg or f"no mesh written: {last_error(result[4])}"
                rows.append(row_of(model, faces, n, h, name, options, result, g, failed, msg))
                r = rows[-1]
                print(f"{r['model']:24} {n:>7} {name:24} {r['status']:8} "
                      f"{r['triangles'] or '':>8} {result[1]:7.2f} s {r['message'][:60]}",
                      flush=True)
                for ext in (".msh", ".off", ".json"):
                    if os.path.exists(base + ext):
                        os.remove(base + ext)
    shutil.rmtree(work, ignore_errors=True)
    return rows, tools


def write_rows(rows, path, meta):
    with open(path + ".csv.part", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        w.writerows(rows)
    os.replace(path + ".csv.part", path + ".csv")
    with open(path + ".json.part", "w") as f:
        json.dump({"meta": meta, "rows": rows}, f, indent=1, default=str)
    os.replace(path + ".json.part", path + ".json")


def versions(tools):
    def first_line(cmd):
        try:
            return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                  text=True, timeout=30).stdout.strip().splitlines()[0]
        except (OSError, IndexError, subprocess.TimeoutExpired):
            return ""

    def deb(pkg):
        return first_line(["dpkg-query", "-W", "-f", "${Version}", pkg])
    cpu = ""
    try:
        cpu = next(l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo")
                   if l.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return {"afsm": first_line([tools["afsm"], "--version"]),
            "commit": first_line(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"]),
            "gmsh": first_line(["gmsh", "--version"]) if "gmsh" in tools else "",
            "netgen (libnglib)": deb("libnglib-6.2"), "cgal": deb("libcgal-dev"),
            "opencascade": deb("libocct-foundation-dev"), "compiler": first_line(["c++", "--version"]),
            "cpu": cpu, "cores": os.cpu_count(),
            "date": time.strftime("%Y-%m-%d")}


def reproducible_command(argv):
    """The command as a reader of the results runs it from the project root: the build folder
    left to its default (build/), the output named under benchmark/results/."""
    out, skip = [], False
    for i, a in enumerate(argv):
        if skip:
            skip = False
            continue
        if a == "--build":
            skip = True
            continue
        if i > 0 and argv[i - 1] == "--out":
            a = os.path.join("benchmark", "results", os.path.basename(a))
        out.append(a)
    return " ".join(["/usr/bin/python3", "benchmark/compare.py"] + out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--models", nargs="*")
    ap.add_argument("--meshers", nargs="*", help="kinds (afsm gmsh netgen cgal) or names")
    ap.add_argument("--full", action="store_true", help="also about 25 000 triangles")
    ap.add_argument("--triangles", nargs="*", type=lambda v: v if v == "auto" else int(v),
                    help="the target counts instead; auto: the automatic size (ours with "
                    "--auto, Gmsh by curvature between its bounds)")
    ap.add_argument("--timeout", type=float, default=30)
    ap.add_argument("--memory", type=float, default=8, help="GiB per run")
    ap.add_argument("--out", default=os.path.join(HERE, "results", "compare"))
    args = ap.parse_args()
    start = time.time()
    rows, tools = run_all(args)
    meta = versions(tools)
    meta["command"] = reproducible_command(sys.argv[1:])
    meta["seconds"] = round(time.time() - start, 1)
    write_rows(rows, args.out, meta)
    print(f"{len(rows)} rows in {meta['seconds']} s: {args.out}.csv, {args.out}.json")


if __name__ == "__main__":
    main()

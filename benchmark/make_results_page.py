#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes doc/benchmarks.md from the comparison rows (compare.py's JSON) and the paper
experiments' summaries (benchmark/Paper/*.py), and draws the size-conformity histogram per
mesher. Every figure on the page comes from those files.

Usage: /usr/bin/python3 benchmark/make_results_page.py RESULTS.json [--paper doc/benchmarks]
           [--out doc/benchmarks.md]
"""

import argparse
import json
import math
import os
import statistics

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
OURS = "afsm-old-improved"


def num(x):
    try:
        v = float(x)
        return None if math.isnan(v) else v
    except (TypeError, ValueError):
        return None


def f(x, spec, dash="–"):
    v = num(x)
    return dash if v is None else format(v, spec)


def median(values):
    v = [x for x in values if x is not None]
    return statistics.median(v) if v else None


def graded(r):
    return r["status"] != "failed" and num(r["triangles"])


def defects(r):
    """Self-intersecting pairs inside one body (contacts of touching bodies apart)."""
    v = num(r.get("self_intersecting_pairs_within_component"))
    return int(v) if v is not None else int(num(r["self_intersecting_pairs"]) or 0)


def contacts(r):
    return int(num(r["self_intersecting_pairs"]) or 0) - defects(r)


def summary_table(rows, meshers, out):
    ours_time = {r["model"]: num(r["wall_s"]) for r in rows if r["mesher"] == OURS and graded(r)}
    out.append("| mesher | meshed | failed | triangles | wall s (sum) | time / ours (median) "
               "| triangles/s (median) | γ 1 % | γ median | share γ<0.3 | min angle | conformity "
               "| max dist / h | RMS dist / h | boundary edges | non-manifold | self-int. pairs "
               "in a body | between bodies |")
    out.append("|" + "---|" * 18)
    for m in meshers:
        sel = [r for r in rows if r["mesher"] == m]
        ok = [r for r in sel if graded(r)]
        ratios = [num(r["wall_s"]) / ours_time[r["model"]] for r in ok
                  if ours_time.get(r["model"]) and num(r["wall_s"])]

        def med(k, g=ok):
            return median([num(r[k]) for r in g])
        rms = median([num(r["distance_rms"]) / num(r["size"]) for r in ok
                      if num(r["distance_rms"]) is not None and num(r["size"])])
        sums = {k: sum(int(num(r[k]) or 0) for r in ok)
                for k in ("boundary_edges", "nonmanifold_edges")}
        out.append(
            f"| {m} | {len(ok)} | {len(sel) - len(ok)} | {sum(int(num(r['triangles'])) for r in ok)} "
            f"| {sum(num(r['wall_s']) or 0 for r in ok):.1f} | {f(median(ratios), '.2f')} "
            f"| {f(med('triangles_per_s'), '.0f')} | {f(med('gamma_p1'), '.3f')} "
            f"| {f(med('gamma_median'), '.4f')} | {f(med('gamma_below_0_3'), '.4f')} "
            f"| {f(med('min_angle'), '.1f')} | {f(med('size_conformity'), '.3f')} "
            f"| {f(med('distance_max_over_size'), '.3f')} | {f(rms, '.4f')} "
            f"| {sums['boundary_edges']} | {sums['nonmanifold_edges']} "
            f"| {sum(defects(r) for r in ok)} | {sum(contacts(r) for r in ok)} |")


def model_table(rows, model, out):
    out.append(f"#### {model}\n")
    out.append("| mesher | status | triangles | wall s | CPU s | MiB | failed faces | min angle "
               "| γ min | γ 1 % | γ 5 % | γ median | γ<0.3 | conformity | boundary | non-manif. "
               "| self-int. in a body (between bodies) | max dist / h | RMS dist / h |")
    out.append("|" + "---|" * 19)
    for r in rows:
        if r["model"] != model:
            continue
        h = num(r["size"])
        rms = num(r["distance_rms"])
        status = r["status"] if r["status"] == "ok" else f"{r['status']}: {r['message'][:70]}"
        status = status.replace("|", "/")
        out.append(
            f"| {r['mesher']} | {status} | {r['triangles'] or '–'} | {f(r['wall_s'], '.2f')} "
            f"| {f(r['cpu_s'], '.2f')} | {f(r['peak_mib'], '.0f')} | {r['failed_faces'] or '–'} "
            f"| {f(r['min_angle'], '.1f')} | {f(r['gamma_min'], '.3f')} | {f(r['gamma_p1'], '.3f')} "
            f"| {f(r['gamma_p5'], '.3f')} | {f(r['gamma_median'], '.4f')} "
            f"| {f(r['gamma_below_0_3'], '.4f')} | {f(r['size_conformity'], '.3f')} "
            f"| {r['boundary_edges'] or '–'} | {r['nonmanifold_edges'] or '–'} "
            f"| {(str(defects(r)) + ' (' + str(contacts(r)) + ')') if graded(r) else '–'} "
            f"| {f(r['distance_max_over_size'], '.3f')} "
            f"| {f(rms / h if rms is not None and h else None, '.4f')} |")
    out.append("")


def histogram_plot(rows, meshers, path, n):
    plt.figure(figsize=(9, 5))
    for m in meshers:
        counts = None
        for r in rows:
            if r["mesher"] != m or not graded(r) or not r["size_histogram"]:
                continue
            c = [int(x) for x in r["size_histogram"].split()]
            counts = c if counts is None else [a + b for a, b in zip(counts, c)]
        if not counts:
            continue
        total = sum(counts)
        bins = len(counts) - 2
        width = 4 / bins
        # the end bins hold every shorter and every longer edge: drawn at -2.1 and 2.1
        xs = [-2 - width] + [-2 + (k + 0.5) * width for k in range(bins)] + [2 + width]
        style = "-" if m.startswith("afsm") else "--" if m.startswith("gmsh") else ":"
        plt.plot(xs, [c / total for c in counts], style, lw=1.6 if m == OURS else 1,
                 label=m)
    plt.axvspan(-0.5, 0.5, color="grey", alpha=0.12, label="conforming [0.707, 1.414] h")
    plt.xlabel("log2(edge length / h)   (end points: all shorter / all longer than 1/4, 4)")
    plt.ylabel("share of edges")
    plt.title(f"Edge lengths over the target, all corpus models, about {n} triangles", fontsize=10)
    plt.legend(fontsize=7, ncol=2)
    plt.grid(alpha=0.3)
    plt.tight_layout()
    plt.savefig(path, dpi=110)
    plt.close()


def leads_and_trails(rows, meshers, out):
    """Our mesher against each peer on the models both meshed: median ratios."""
    ours = {r["model"]: r for r in rows if r["mesher"] == OURS and graded(r)}
    out.append("| peer | models both meshed | peer time / ours | peer γ 1 % − ours "
               "| peer conformity − ours | peer max dist / ours | models the peer failed "
               "| its self-int. pairs in a body (ours) |")
    out.append("|" + "---|" * 8)
    for m in meshers:
        if m.startswith("afsm"):
            continue
        peer = [r for r in rows if r["mesher"] == m]
        both = [(ours[r["model"]], r) for r in peer if graded(r) and r["model"] in ours]

        def med(fun):
            return median([fun(a, b) for a, b in both])
        t = med(lambda a, b: num(b["wall_s"]) / num(a["wall_s"]) if num(a["wall_s"]) else None)
        g = med(lambda a, b: num(b["gamma_p1"]) - num(a["gamma_p1"]))
        c = med(lambda a, b: num(b["size_conformity"]) - num(a["size_conformity"]))
        d = med(lambda a, b: num(b["distance_max"]) / num(a["distance_max"])
                if num(a["distance_max"]) else None)
        si_peer = sum(defects(b) for _, b in both)
        si_ours = sum(defects(a) for a, _ in both)
        out.append(f"| {m} | {len(both)} | {f(t, '.2f')} | {f(g, '+.3f')} | {f(c, '+.3f')} "
                   f"| {f(d, '.2f')} | {len(peer) - len([1 for r in peer if graded(r)])} "
                   f"| {si_peer} ({si_ours}) |")


def paper_section(paper, out):
    fp = os.path.join(paper, "front_priorities.json")
    ip = os.path.join(paper, "ideal_point.json")
    if os.path.exists(fp):
        s = json.load(open(fp))
        out.append("### Front priorities (paper, figure 5)\n")
        out.append(f"`{s['command']}`: a 2 × 1 plate at size {s['size']} ({s['triangles']} "
                   f"triangles on its face 0). Peak front: Old_sides_first "
                   f"{s['peak_front_old_sides_first']} sides, Shortest_side_first "
                   f"{s['peak_front_shortest_side_first']}; mean front "
                   f"{s['mean_front_old_sides_first']:.0f} against "
                   f"{s['mean_front_shortest_side_first']:.0f}. Run time (median of repeats): "
                   f"{s['seconds_old_sides_first']:.3f} s against "
                   f"{s['seconds_shortest_side_first']:.3f} s, a ratio of "
                   f"{100 * s['time_ratio_old_over_shortest']:.0f} % (the paper: 75 %).\n")
        out.append("![front sides over the triangulation](benchmarks/front_priorities.png)\n")
    if os.path.exists(ip):
        s = json.load(open(ip))
        out.append("### Ideal point on the 500:1 stretched NURBS patch (paper, figures 7–9)\n")
        for name in ("standard", "improved"):
            x = s[name]
            out.append(f"- {name}: {x['triangles']} triangles, {x['not_converged']} of "
                       f"{x['ideal_points']} ideal points not converged, "
                       f"{x['gamma_below_0_3']} triangles with γ < 0.3, {x['folded_triangles']} "
                       f"folded; mean log10 residual by Newton step: "
                       + ", ".join(f"{v:.1f}" for v in x["mean_log10_residual"]))
        out.append(f"\n`{s['command']}`\n")
        out.append("![standard (figure 7) and improved (figure 9) ideal point]"
                   "(benchmarks/stretched_meshes.png)\n")
        out.append("![convergence history (figure 8)](benchmarks/ideal_point_convergence.png)\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("results", nargs="+", help="compare.py JSON files")
    ap.add_argument("--paper", default=os.path.join(ROOT, "doc", "benchmarks"))
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "benchmarks.md"))
    a = ap.parse_args()
    metas, by_run = [], {}
    for path in a.results:
        d = json.load(open(path))
        metas.append(d["meta"])
        # a later file's run of the same model, size and mesher replaces the earlier one
        for r in d["rows"]:
            by_run[(r["model"], r["target_triangles"], r["mesher"])] = r
    rows = list(by_run.values())
    meshers = list(dict.fromkeys(r["mesher"] for r in rows))
    sizes = sorted({int(r["target_triangles"]) for r in rows})
    figdir = os.path.join(os.path.dirname(a.out), "benchmarks")
    os.makedirs(figdir, exist_ok=True)
    m = metas[0]
    out = ["# Benchmarks: the advancing-front mesher beside CGAL, Gmsh and Netgen", "",
           "Generated by `benchmark/make_results_page.py` from the rows of `benchmark/compare.py` "
           "and the summaries of `benchmark/Paper/*.py`; nothing on this page is typed by hand. "
           "See `benchmark/README.md` for what each mesher runs and how the figures are defined.",
           "", "## Machine, versions, commands", ""]
    for k in ("date", "cpu", "cores", "compiler", "commit", "afsm", "cgal", "gmsh",
              "netgen (libnglib)", "opencascade"):
        out.append(f"- {k}: {m.get(k, '')}")
    for meta, path in zip(metas, a.results):
        out.append(f"- `{meta['command']}` ({meta['seconds'] / 60:.1f} min, "
                   f"{os.path.relpath(path, ROOT)})")
    out.append("- `/usr/bin/python3 benchmark/make_results_page.py "
               + " ".join(os.path.relpath(p, ROOT) for p in a.results) + "`")
    out.append("")
    out.append("h = sqrt(4 A / (sqrt 3 N)) for N target triangles on a model of area A. Times are "
               "whole processes (read, mesh, write). *conformity*: share of edges with length / h in "
               "[0.707, 1.414]; *dist / h*: distance of vertices and centroids to the B-rep over h; "
               "medians over the models a mesher meshed, sums for the defect counts.\n")
    for n in sizes:
        sel = [r for r in rows if int(r["target_triangles"]) == n]
        out.append(f"## About {n} triangles per model\n")
        out.append("### Summary over the corpus\n")
        summary_table(sel, meshers, out)
        out.append("")
        out.append(f"### Where {OURS} leads and trails (medians over the models both meshed)\n")
        leads_and_trails(sel, meshers, out)
        out.append("")
        png = f"size_histogram_{n}.png"
        histogram_plot(sel, meshers, os.path.join(figdir, png), n)
        out.append(f"![size conformity per mesher](benchmarks/{png})\n")
    out.append("## The paper's experiments\n")
    paper_section(a.paper, out)
    for n in sizes:
        sel = [r for r in rows if int(r["target_triangles"]) == n]
        out.append(f"## Every run, about {n} triangles\n")
        for model in dict.fromkeys(r["model"] for r in sel):
            model_table(sel, model, out)
    with open(a.out + ".part", "w") as fo:
        fo.write("\n".join(out) + "\n")
    os.replace(a.out + ".part", a.out)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The worst triangles of ours against one peer, per model and size, from a `compare.py` run:
gamma 1 % and the share of triangles below gamma 0.3 side by side, and whether ours is at
least as good on both (a Markdown table on standard output).

Usage (from the project root):
  /usr/bin/python3 benchmark/compare.py --meshers afsm-old-improved gmsh-front2d-nt1 \\
      --triangles 20000 500000 auto --timeout 600 --out benchmark/results/quality
  /usr/bin/python3 benchmark/quality_table.py benchmark/results/quality.json \\
      [--ours afsm-old-improved] [--peer gmsh-front2d-nt1]
"""

import argparse
import json
import statistics


def number(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results")
    ap.add_argument("--ours", default="afsm-old-improved")
    ap.add_argument("--peer", default="gmsh-front2d-nt1")
    a = ap.parse_args()
    with open(a.results) as f:
        data = json.load(f)
    rows = {(r["model"], str(r["target_triangles"]), r["mesher"]): r for r in data["rows"]}
    keys = sorted({(m, n) for m, n, _ in rows}, key=lambda k: (k[0], k[1] != "auto",
                                                                 int(k[1]) if k[1].isdigit() else 0))
    print(f"| model | triangles asked | ours: triangles | γ 1 % | below 0.3 | median γ | "
          f"{a.peer}: triangles | γ 1 % | below 0.3 | median γ | ours at least as good |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    wins, total, medians = 0, 0, {a.ours: [], a.peer: []}
    for model, n in keys:
        o, p = rows.get((model, n, a.ours)), rows.get((model, n, a.peer))
        if not o or not p:
            continue
        cells, ok = [], True

        def failed(r):  # a peer that wrote an empty mesh meshed nothing
            return r["status"] == "failed" or not number(r["triangles"])

        def figures(r):
            if failed(r):
                return ["failed: " + (str(r["message"])[:40] or "no triangle"), "", "", ""]
            return [str(r["triangles"]), f"{number(r['gamma_p1']):.3f}",
                    f"{100 * number(r['gamma_below_0_3']):.3f} %",
                    f"{number(r['gamma_median']):.3f}"]
        cells = figures(o) + figures(p)
        if failed(o):
            ok = False
        elif not failed(p):
            ok = (number(o["gamma_p1"]) >= number(p["gamma_p1"]) and
                  number(o["gamma_below_0_3"]) <= number(p["gamma_below_0_3"]))
        for m, r in ((a.ours, o), (a.peer, p)):
            if not failed(r):
                medians[m].append(number(r["gamma_median"]))
        wins += ok
        total += 1
        print(f"| {model} | {n} | " + " | ".join(cells) + f" | {'yes' if ok else '**no**'} |")
    print(f"\nOurs at least as good on both figures in {wins} of {total} runs; median over the "
          "runs of the median γ: " + ", ".join(
              f"{m} {statistics.median(v):.3f}" for m, v in medians.items() if v) + ".")
    print(f"\nFrom `{data['meta'].get('command', '')}` ({data['meta'].get('date', '')}, commit "
          f"{data['meta'].get('commit', '')}).")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The paper's figure 5: the number of front sides over the triangulation for
Old_sides_first and Shortest_side_first, and the run-time ratio (the paper: 75 %).

Runs the `front_priorities` example (a 2 x 1 plate meshed at SIZE), repeats the timing
--repeat times (the median is kept), writes the history CSV, a JSON summary and a PNG plot.

Usage: /usr/bin/python3 benchmark/Paper/front_priorities.py [--build build] [--size 0.01]
           [--out doc/benchmarks]
"""

import argparse
import csv
import json
import os
import re
import statistics
import subprocess

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--size", type=float, default=0.01)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "benchmarks"))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    exe = os.path.join(a.build, "examples", "front_priorities")
    history = os.path.join(a.out, "front_priorities.csv")
    times = {"old": [], "shortest": []}
    text = ""
    for _ in range(a.repeat):
        text = subprocess.run([exe, repr(a.size), history], stdout=subprocess.PIPE, text=True,
                              check=True).stdout
        times["old"].append(float(re.search(r"Old_sides_first:.*run ([0-9.]+) s", text)[1]))
        times["shortest"].append(
            float(re.search(r"Shortest_side_first:.*run ([0-9.]+) s", text)[1]))
    triangles = int(re.search(r"face 0: (\d+) triangles", text)[1])
    rows = list(csv.DictReader(open(history)))
    old = [(int(r["step"]), int(r["old_sides_first"])) for r in rows if r["old_sides_first"]]
    short = [(int(r["step"]), int(r["shortest_side_first"])) for r in rows
             if r["shortest_side_first"]]
    t_old, t_short = statistics.median(times["old"]), statistics.median(times["shortest"])
    summary = {"size": a.size, "triangles": triangles,
               "peak_front_old_sides_first": max(n for _, n in old),
               "peak_front_shortest_side_first": max(n for _, n in short),
               "mean_front_old_sides_first": statistics.mean(n for _, n in old),
               "mean_front_shortest_side_first": statistics.mean(n for _, n in short),
               "seconds_old_sides_first": t_old, "seconds_shortest_side_first": t_short,
               "time_ratio_old_over_shortest": t_old / t_short,
               "command": f"/usr/bin/python3 benchmark/Paper/front_priorities.py --size {a.size}"}
    json.dump(summary, open(os.path.join(a.out, "front_priorities.json"), "w"), indent=1)
    plt.figure(figsize=(8, 4.5))
    plt.plot(*zip(*short), label=f"Shortest_side_first ({t_short:.3f} s)", lw=1)
    plt.plot(*zip(*old), label=f"Old_sides_first ({t_old:.3f} s)", lw=1)
    plt.xlabel("triangles formed")
    plt.ylabel("sides in the front")
    plt.title(f"Front size on a 2 x 1 plate at size {a.size} ({triangles} triangles): "
              f"time ratio {100 * t_old / t_short:.0f} %", fontsize=10)
    plt.legend()
    plt.grid(alpha=0.3)
    plt.tight_layout()
    plt.savefig(os.path.join(a.out, "front_priorities.png"), dpi=110)
    print(json.dumps(summary, indent=1))


if __name__ == "__main__":
    main()

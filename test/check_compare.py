#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Smoke test of the comparison driver: one model, a small size, every mesher. Every mesher
gets a row; ours mesh and are graded; a peer that is not built or installed says why; a peer
that ran has its figures.
Usage: check_compare.py BUILD_DIR MODEL WORK_DIR"""

import csv
import os
import subprocess
import sys

build, model, work = sys.argv[1:4]
here = os.path.dirname(os.path.abspath(__file__))
driver = os.path.join(here, "..", "benchmark", "compare.py")
sys.path.insert(0, os.path.dirname(driver))
import compare  # noqa: E402

os.makedirs(work, exist_ok=True)
out = os.path.join(work, "smoke")
p = subprocess.run([sys.executable, driver, "--build", build, "--models", model,
                    "--triangles", "3000", "--timeout", "120", "--out", out],
                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
print(p.stdout)
assert p.returncode == 0, f"compare.py exit {p.returncode}"
rows = list(csv.DictReader(open(out + ".csv")))
names = [r["mesher"] for r in rows]
assert names == [m[0] for m in compare.MESHERS], f"rows {names}"
assert os.path.exists(out + ".json"), "no JSON rows"
problems = []
for r in rows:
    if r["status"] == "failed":
        if not r["message"]:
            problems.append(f"{r['mesher']}: failed without a message")
        continue
    for k in ("triangles", "gamma_median", "size_conformity", "distance_max", "wall_s"):
        if r[k] == "":
            problems.append(f"{r['mesher']}: no {k}")
    if r["mesher"].startswith("afsm-") and r["mesher"].endswith("improved"):
        if r["status"] != "ok" or int(r["boundary_edges"]) != 0 or \
                float(r["size_conformity"]) < 0.9 or int(r["self_intersecting_pairs"]) != 0:
            problems.append(f"{r['mesher']}: {r}")
    print(f"{r['mesher']:24} {r['status']:8} {r['triangles']:>6} "
          f"conformity {float(r['size_conformity']):.3f}")
for r in rows:
    if r["mesher"].startswith("afsm-") and r["status"] == "failed":
        problems.append(f"{r['mesher']}: {r['message']}")
assert not problems, "\n".join(problems)
print(f"{len(rows)} rows, every mesher present")

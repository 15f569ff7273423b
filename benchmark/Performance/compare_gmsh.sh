#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Our mesher against Gmsh 4.8.4 (front2d and del2d, one thread) on a sphere, a torus and a NURBS
# patch at about one million triangles, graded by meshstat when it is built:
#   bash benchmark/Performance/compare_gmsh.sh [SCALE]   (SCALE multiplies the sizes; 1 = 1M)
# Needs: gmsh, python3-gmsh; meshstat from ../shared/tools/meshstat (optional, for the grades).
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
scale=${1:-1}
build=${AFSM_BENCH_BUILD:-$top/build-bench}
out=${AFSM_BENCH_OUT:-$build/bench-out}
mkdir -p "$out"
cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=Release -DAFSM_BUILD_BENCHMARKS=ON -DAFSM_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j2 --target afsm_bench_native >/dev/null
meshstat=${MESHSTAT:-}
if [ -z "$meshstat" ] && [ -d "$top/../shared/tools/meshstat" ]; then
  cmake -S "$top/../shared/tools/meshstat" -B "$build/meshstat" -DCMAKE_BUILD_TYPE=Release -DMESHSTAT_WITH_OCC=OFF >/dev/null 2>&1 &&
    cmake --build "$build/meshstat" -j2 >/dev/null 2>&1 && meshstat=$build/meshstat/meshstat
fi
py=${PYTHON:-/usr/bin/python3} # Debian's, where python3-gmsh installs
results=$out/results.jsonl
: > "$results"
for spec in "sphere 0.0054" "torus 0.0165" "nurbs 0.0053"; do
  set -- $spec
  shape=$1
  h=$(python3 -c "print($2 * $scale ** -0.5)")
  "$build/benchmark/afsm_bench_native" "$shape" "$h" "$out/afsm_$shape.msh" >> "$results"
  for algo in front2d del2d; do
    "$py" "$top/benchmark/Performance/gmsh_shapes.py" "$shape" "$h" "$algo" 1 "$out/gmsh_${algo}_$shape.msh" >> "$results"
  done
done
python3 - "$results" "$out" "$meshstat" <<'PY'
import json, subprocess, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
out, meshstat = sys.argv[2], sys.argv[3]
def grade(r):
    name = "afsm" if r["mesher"] == "afsm" else "gmsh_" + r["mesher"][5:]
    path = f"{out}/{name}_{r['shape']}.msh"
    if not meshstat:
        return {}
    d = json.loads(subprocess.run([meshstat, "--no-selfint", "--size", str(r["size"]), path],
                                  capture_output=True, text=True).stdout)
    return {"gamma_median": d["gamma"]["median"], "gamma_p1": d["gamma"]["p1"],
            "conformity": d["size"]["conformity"], "closed": d["is_closed"]}
print("| shape | mesher | triangles | seconds | triangles/s | bytes/triangle | median γ | γ 1 % | conformity | speed vs this front2d |")
print("|---|---|---|---|---|---|---|---|---|---|")
base = {r["shape"]: r["triangles_per_second"] for r in rows if r["mesher"] == "gmsh-front2d"}
for r in rows:
    g = grade(r)
    print(f"| {r['shape']} | {r['mesher']} | {r['triangles']} | {r['seconds']:.2f} | {r['triangles_per_second']:.0f} | "
          f"{r['bytes_per_triangle']:.0f} | {g.get('gamma_median', float('nan')):.3f} | {g.get('gamma_p1', float('nan')):.3f} | "
          f"{g.get('conformity', float('nan')):.3f} | {r['triangles_per_second'] / base[r['shape']]:.2f} |")
PY

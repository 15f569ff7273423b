#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Meshes the benchmark shapes with Gmsh (its OpenCASCADE kernel), as afsm_bench_native does:
    gmsh_shapes.py sphere|torus|nurbs SIZE front2d|del2d THREADS OUTPUT.msh
prints one JSON line. The NURBS patch has the control points, weights and knots of
make_wavy_nurbs_surface() in include/.../Geometry/Brep_builders.h."""
import json
import math
import resource
import sys
import time

import gmsh

shape, size, algo, threads, out = sys.argv[1], float(sys.argv[2]), sys.argv[3], int(sys.argv[4]), sys.argv[5]
gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.model.add(shape)
occ = gmsh.model.occ
if shape == "sphere":
    occ.addSphere(0, 0, 0, 1)
elif shape == "torus":
    occ.addTorus(0, 0, 0, 3, 1)
elif shape == "nurbs":
    tags = []
    weights = []
    for j in range(5):          # gmsh wants u varying fastest
        for i in range(5):
            z = 0.35 * math.sin(1.3 * i + 0.4) * math.cos(1.1 * j)
            tags.append(occ.addPoint(i, 0.75 * j, z))
            weights.append(1.0 + 0.25 * ((i * j) % 3))
    occ.addBSplineSurface(tags, 5, degreeU=3, degreeV=3, weights=weights,
                          knotsU=[0, 0.4, 1], knotsV=[0, 0.55, 1],
                          multiplicitiesU=[4, 1, 4], multiplicitiesV=[4, 1, 4])
else:
    sys.exit("unknown shape " + shape)
occ.synchronize()
gmsh.option.setNumber("Mesh.CharacteristicLengthMin", size)
gmsh.option.setNumber("Mesh.CharacteristicLengthMax", size)
gmsh.option.setNumber("Mesh.CharacteristicLengthFromCurvature", 0)
gmsh.option.setNumber("Mesh.Algorithm", {"front2d": 6, "del2d": 5, "meshadapt": 1}[algo])
gmsh.option.setNumber("General.NumThreads", threads)
t0 = time.perf_counter()
gmsh.model.mesh.generate(2)
seconds = time.perf_counter() - t0
types, tags, _ = gmsh.model.mesh.getElements(2)
triangles = sum(len(t) for ty, t in zip(types, tags) if ty == 2)
gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
gmsh.write(out)
gmsh.finalize()
rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
print(json.dumps({"mesher": "gmsh-" + algo, "shape": shape, "size": size, "threads": threads,
                  "triangles": triangles, "seconds": round(seconds, 3),
                  "triangles_per_second": round(triangles / seconds), "peak_rss_bytes": rss,
                  "bytes_per_triangle": round(rss / triangles, 1)}))

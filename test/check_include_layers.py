#!/usr/bin/env python3
# Copyright (c) 2026 The Advancing_front_surface_mesher authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""The package's headers include downwards only: each header belongs to a layer, and may include
headers of its own layer or of lower ones, never of a higher one nor of a sibling at its rank
(the native geometry and the OpenCASCADE adapter know nothing of each other).

usage: check_include_layers.py [INCLUDE_DIR]      (default: the tree's include/)
Prints each offending include and exits 1 when there is one; lists the layers with --layers.
"""
import pathlib
import re
import sys

PACKAGE = "CGAL/Advancing_front_surface_mesher"

# (rank, layer, members: header paths relative to PACKAGE/, a trailing '/' for a folder).
# Same rank, different layer: siblings, which may not include each other.
LAYERS = [
    (0, "types", ["Types.h", "Brep_index.h", "parameters.h", "Utility/internal/"]),
    (1, "geometry numerics", ["Geometry/internal/"]),
    (2, "native geometry", ["Geometry/"]),
    (2, "OpenCASCADE adapter", ["OCCT/"]),
    (3, "sizes and results", ["Sizing/", "Front_priority.h", "Mesher_result.h", "Mesher_options.h",
                              "Mesher_visitor.h", "Mesh_quality.h", "Quality_by_face.h",
                              "Brep_validation.h"]),
    (4, "mesher", ["internal/"]),
    (5, "automatic size and driver", ["Rasterization/", "Advancing_front_mesher.h"]),
    (6, "entry points", ["IO/", "../Advancing_front_surface_mesher.h"]),
]


def layer_of(rel):
    """The most specific layer holding `rel` (a path relative to PACKAGE/)."""
    best = None
    for rank, name, members in LAYERS:
        for m in members:
            hit = rel.startswith(m) if m.endswith("/") else rel == m
            if hit and (best is None or len(m) > best[2]):
                best = (rank, name, len(m))
    return best


def main(argv):
    if "--layers" in argv:
        for rank, name, members in LAYERS:
            print(f"{rank} {name}: {' '.join(members)}")
        return 0
    args = [a for a in argv if not a.startswith("--")]
    root = pathlib.Path(args[0] if args else pathlib.Path(__file__).resolve().parent.parent /
                        "include")
    package = root / PACKAGE
    headers = sorted(package.rglob("*.h")) + [root / (PACKAGE + ".h")]
    include = re.compile(r'^\s*#\s*include\s*[<"]' + re.escape(PACKAGE) + r'/([^>"]+)[>"]')
    bad, unplaced = [], []
    for h in headers:
        rel = h.relative_to(package).as_posix() if h.is_relative_to(package) else \
            "../" + h.name
        mine = layer_of(rel)
        if mine is None:
            unplaced.append(rel)
            continue
        for n, line in enumerate(h.read_text().splitlines(), 1):
            m = include.match(line)
            if not m:
                continue
            theirs = layer_of(m.group(1))
            if theirs is None:
                unplaced.append(m.group(1))
            elif theirs[0] > mine[0] or (theirs[0] == mine[0] and theirs[1] != mine[1]):
                bad.append(f"{rel}:{n}: the {mine[1]} (layer {mine[0]}) includes "
                           f"{m.group(1)}, of the {theirs[1]} (layer {theirs[0]})")
    for u in sorted(set(unplaced)):
        bad.append(f"{u}: in no layer (add it to LAYERS in {pathlib.Path(__file__).name})")
    for b in bad:
        print(b)
    print(f"{len(headers)} headers, {len(bad)} includes against the layers")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

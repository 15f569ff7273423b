#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Where a mesh's worst triangles are and what they touch: reads a Gmsh 4.1 ASCII .msh (ours or
Gmsh's; one surface tag per B-rep face) and prints, for the worst percent of triangles by
gamma = 2 r_in / R_circ:
  - how many of each triangle's corners are inside a face (not on an edge with one triangle or
    between two face tags): 0 means only the boundary discretization shapes it;
  - the valences (triangles around) of those interior corners, against all interior nodes';
  - the triangles with two boundary edges at one corner, by corner angle (a right angle closed
    by one triangle is at most 0.83);
  - the faces (msh tags: our face id + 1) holding most of them.

Usage: /usr/bin/python3 benchmark/tail_anatomy.py MESH.msh [--share 0.01]
"""

import argparse
import collections
import math
import sys


def read_msh(path):
    """(points, triangles, tags) of a Gmsh 4.1 ASCII file."""
    with open(path) as f:
        lines = f.read().split("\n")
    nodes, tris, tags = {}, [], []
    i = 0
    while i < len(lines):
        if lines[i] == "$Nodes":
            blocks = int(lines[i + 1].split()[0])
            i += 2
            for _ in range(blocks):
                n = int(lines[i].split()[3])
                ids = [int(lines[i + 1 + k]) for k in range(n)]
                for k in range(n):
                    nodes[ids[k]] = tuple(map(float, lines[i + 1 + n + k].split()[:3]))
                i += 1 + 2 * n
        elif lines[i] == "$Elements":
            blocks = int(lines[i + 1].split()[0])
            i += 2
            for _ in range(blocks):
                _, tag, kind, n = map(int, lines[i].split())
                for k in range(n):
                    w = list(map(int, lines[i + 1 + k].split()))
                    if kind == 2:
                        tris.append((w[1], w[2], w[3]))
                        tags.append(tag)
                i += 1 + n
        else:
            i += 1
    if not tris:
        sys.exit(f"{path}: no triangle (not a Gmsh 4.1 ASCII mesh?)")
    return nodes, tris, tags


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def norm(a):
    return math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2])


def gamma(p, q, r):
    a, b, c = norm(sub(q, r)), norm(sub(r, p)), norm(sub(p, q))
    s = (a + b + c) / 2
    area2 = max(s * (s - a) * (s - b) * (s - c), 0.0)
    return 16 * area2 / (a * b * c * (a + b + c)) if a * b * c > 0 else 0.0


def angle(at, p, q):
    u, v = sub(p, at), sub(q, at)
    d = norm(u) * norm(v)
    return math.degrees(math.acos(max(-1.0, min(1.0, sum(x * y for x, y in zip(u, v)) / d)))) \
        if d > 0 else 0.0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("mesh")
    ap.add_argument("--share", type=float, default=0.01, help="the tail's share (0.01)")
    args = ap.parse_args()
    P, T, tags = read_msh(args.mesh)
    g = [gamma(P[a], P[b], P[c]) for a, b, c in T]
    edges = collections.defaultdict(list)
    for t, (a, b, c) in enumerate(T):
        for u, v in ((a, b), (b, c), (c, a)):
            edges[(min(u, v), max(u, v))].append(t)

    def on_boundary(u, v):
        ts = edges[(min(u, v), max(u, v))]
        return len(ts) != 2 or tags[ts[0]] != tags[ts[1]]

    boundary = set()
    for (u, v) in edges:
        if on_boundary(u, v):
            boundary.update((u, v))
    valence = collections.Counter(v for t in T for v in t)
    order = sorted(range(len(T)), key=g.__getitem__)
    k = max(1, int(len(T) * args.share))
    worst = order[:k]
    print(f"{args.mesh}: {len(T)} triangles, gamma {args.share:g} quantile {g[order[k - 1]]:.4f}, "
          f"{sum(x < 0.3 for x in g)} below 0.3")
    inside = collections.Counter(sum(v not in boundary for v in T[t]) for t in worst)
    print("worst: interior corners per triangle", dict(sorted(inside.items())))
    tail_val = collections.Counter(valence[v] for t in worst for v in T[t] if v not in boundary)
    all_val = collections.Counter(valence[v] for v in valence if v not in boundary)
    print("worst: valences of interior corners", dict(sorted(tail_val.items())))
    print("all interior nodes' valences      ", dict(sorted(all_val.items())))
    corners = collections.Counter()
    for t in worst:
        a, b, c = T[t]
        for q, p, r in ((a, b, c), (b, c, a), (c, a, b)):
            if on_boundary(q, p) and on_boundary(q, r):
                corners[int(angle(P[q], P[p], P[r]) // 10 * 10)] += 1
    print("worst: triangles closing a boundary corner, by angle (10 degree bins)",
          dict(sorted(corners.items())))
    print("worst: faces (msh tag: triangles)", collections.Counter(tags[t] for t in worst)
          .most_common(10))


if __name__ == "__main__":
    main()

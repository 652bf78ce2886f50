#!/usr/bin/env python3
"""Writes the bundled models of cstate (datasets/models/*.off). Python 3 standard library only.

Every model is a union of axis-aligned cells of a (non-uniform) integer grid. Its boundary is
emitted as one quad per grid-cell face between a filled and an empty cell, so the mesh is
conforming (no T-junctions), every coordinate is an integer, and faces are counter-clockwise
seen from outside. cstate merges coplanar adjacent quads into maximal faces.

Before writing, each mesh is checked here (independently of cstate):
  * closed and 2-manifold: every directed edge occurs exactly once and its reverse exactly once;
  * outward orientation: the signed volume (divergence theorem) equals the filled-cell volume > 0;
  * one shell: the faces form one edge-connected component;
  * the number of maximal faces after merging coplanar edge-adjacent quads is computed and
    compared with the count stated in datasets/README.md.

Usage: python3 datasets/tools/make_models.py [output_dir]   (default: datasets/models)
"""

import os
import sys
from fractions import Fraction


def grid_model(xs, ys, zs, filled):
    """Boundary quads of the union of cells [xs[i],xs[i+1]] x [ys[j],ys[j+1]] x [zs[k],zs[k+1]]
    with filled(i, j, k) true. Returns (points, faces)."""
    nx, ny, nz = len(xs) - 1, len(ys) - 1, len(zs) - 1

    def inside(i, j, k):
        return 0 <= i < nx and 0 <= j < ny and 0 <= k < nz and filled(i, j, k)

    index = {}
    points = []

    def vid(i, j, k):
        key = (i, j, k)
        if key not in index:
            index[key] = len(points)
            points.append((xs[i], ys[j], zs[k]))
        return index[key]

    faces = []
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                if not inside(i, j, k):
                    continue
                cell = (i, j, k)
                for axis in range(3):
                    for side in (0, 1):
                        nb = list(cell)
                        nb[axis] += 1 if side else -1
                        if inside(*nb):
                            continue
                        # Face at grid index cell[axis] + side along axis; the two other axes
                        # b, c in cyclic order so that e_b x e_c = e_axis.
                        b, c = (axis + 1) % 3, (axis + 2) % 3
                        corners = []
                        for db, dc in ((0, 0), (1, 0), (1, 1), (0, 1)):
                            g = list(cell)
                            g[axis] += side
                            g[b] += db
                            g[c] += dc
                            corners.append(vid(*g))
                        if side == 0:  # normal -e_axis: reverse
                            corners.reverse()
                        faces.append(corners)
    # Renumber vertices in a stable order (lexicographic by grid index) for readability.
    order = sorted(index, key=lambda g: g)
    remap = {index[g]: n for n, g in enumerate(order)}
    points = [(xs[g[0]], ys[g[1]], zs[g[2]]) for g in order]
    faces = [[remap[v] for v in f] for f in faces]
    volume = sum((xs[i + 1] - xs[i]) * (ys[j + 1] - ys[j]) * (zs[k + 1] - zs[k])
                 for i in range(nx) for j in range(ny) for k in range(nz) if filled(i, j, k))
    return points, faces, volume


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


class Disjoint_sets:
    """Union-find over 0..n-1 (path halving); shared by the generators."""

    def __init__(self, n):
        self.parent = list(range(n))

    def find(self, x):
        while self.parent[x] != x:
            self.parent[x] = self.parent[self.parent[x]]
            x = self.parent[x]
        return x

    def union(self, a, b):
        self.parent[self.find(a)] = self.find(b)


def check(name, points, faces, expected_volume):
    directed = {}
    for fi, f in enumerate(faces):
        for a, b in zip(f, f[1:] + f[:1]):
            if (a, b) in directed:
                raise SystemExit(f"{name}: directed edge {a}->{b} used twice (faces {directed[(a, b)]}, {fi})")
            directed[(a, b)] = fi
    for (a, b) in directed:
        if (b, a) not in directed:
            raise SystemExit(f"{name}: edge {a}->{b} has no opposite (open or inconsistent)")
    # Vertex manifoldness: the faces around each vertex form one cycle.
    around = {}
    for (a, b), fi in directed.items():
        around.setdefault(a, []).append((a, b))
    for v, outs in around.items():
        # next outgoing edge around v: from (v, b) in face f, the face's edge into v is (p, v);
        # the opposite (v, p) is the next outgoing edge.
        nxt = {}
        for (a, b) in outs:
            f = faces[directed[(a, b)]]
            pos = f.index(v)
            p = f[pos - 1]
            nxt[(a, b)] = (v, p)
        start = outs[0]
        seen, e = 0, start
        while True:
            seen += 1
            e = nxt[e]
            if e == start:
                break
        if seen != len(outs):
            raise SystemExit(f"{name}: vertex {v} is not manifold")
    # Signed volume: sum over triangles (fan) of det(p0, p1, p2) / 6.
    vol6 = 0
    for f in faces:
        p0 = points[f[0]]
        for a, b in zip(f[1:], f[2:]):
            vol6 += dot(p0, cross(points[a], points[b]))
    if Fraction(vol6, 6) != expected_volume or expected_volume <= 0:
        raise SystemExit(f"{name}: signed volume {Fraction(vol6, 6)} != {expected_volume}")
    # Planarity and nonzero area of each quad, and one shell.
    for fi, f in enumerate(faces):
        n = cross(sub(points[f[1]], points[f[0]]), sub(points[f[2]], points[f[0]]))
        if n == (0, 0, 0) or any(dot(n, sub(points[v], points[f[0]])) != 0 for v in f):
            raise SystemExit(f"{name}: face {fi} degenerate or non-planar")
    shells = Disjoint_sets(len(faces))
    for (a, b), fi in directed.items():
        shells.union(fi, directed[(b, a)])
    if len({shells.find(f) for f in range(len(faces))}) != 1:
        raise SystemExit(f"{name}: more than one shell")
    return merged_face_count(points, faces, directed)


def merged_face_count(points, faces, directed):
    """Number of maximal planar faces: components of edge-adjacent coplanar same-normal quads."""
    def normal(f):
        n = cross(sub(points[f[1]], points[f[0]]), sub(points[f[2]], points[f[0]]))
        g = 0
        for c in n:
            g = abs(c) if g == 0 else __import__("math").gcd(g, abs(c))
        return tuple(c // g for c in n), None

    keys = []
    for f in faces:
        n, _ = normal(f)
        keys.append((n, dot(n, points[f[0]])))
    parent = list(range(len(faces)))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for (a, b), fi in directed.items():
        fj = directed[(b, a)]
        if keys[fi] == keys[fj]:
            parent[find(fi)] = find(fj)
    return len({find(f) for f in range(len(faces))})


def write_off(path, comment, points, faces):
    with open(path, "w") as out:
        out.write("OFF\n")
        for line in comment.strip().splitlines():
            out.write(f"# {line}\n")
        out.write(f"{len(points)} {len(faces)} 0\n")
        for p in points:
            out.write(" ".join(str(c) for c in p) + "\n")
        for f in faces:
            out.write(f"{len(f)} " + " ".join(str(v) for v in f) + "\n")


def comb(name, teeth):
    length = 2 * teeth - 1
    return (name, f"comb: bar [0,{length}]x[0,1]x[0,1] with {teeth} teeth [2i,2i+1]x[0,1]x[1,3], i=0..{teeth - 1}",
            (list(range(length + 1)), [0, 1], [0, 1, 3]), lambda i, j, k: k == 0 or i % 2 == 0, 4 * teeth + 2)


def models():
    # name, comment, grid, filled predicate, expected merged face count
    return [
        ("box", "box [0,2]x[0,2]x[0,1] (2 x 2 x 1); fits the slot of slot.off exactly",
         ([0, 2], [0, 2], [0, 1]), lambda i, j, k: True, 6),
        ("cube", "unit cube [0,1]^3",
         ([0, 1], [0, 1], [0, 1]), lambda i, j, k: True, 6),
        ("l_block", "L-block: [0,2]x[0,1]x[0,2] minus [1,2]x[0,1]x[1,2] (L profile in xz, extruded along y)",
         ([0, 1, 2], [0, 1], [0, 1, 2]), lambda i, j, k: not (i == 1 and k == 1), 8),
        ("slot", "U-shaped slot block: [0,4]x[0,2]x[0,2] minus the slot [1,3]x[0,2]x[1,2]\n"
                 "(slot 2 wide in x, through along y, 1 deep in z; box.off fits it exactly at t=(1,0,1))",
         ([0, 1, 3, 4], [0, 2], [0, 1, 2]), lambda i, j, k: not (i == 1 and k == 1), 10),
        ("plate_with_hole", "plate [0,3]x[0,3]x[0,1] with the square hole [1,2]x[1,2] through it along z (genus 1)",
         ([0, 1, 2, 3], [0, 1, 2, 3], [0, 1]), lambda i, j, k: not (i == 1 and j == 1), 10),
        ("table", "table [-5,5]x[-5,5]x[-1,0] (top face z = 0): the unit cube's GCR graph of the main job",
         ([-5, 5], [-5, 5], [-1, 0]), lambda i, j, k: True, 6),
        ("corner", "corner block: [-1,2]^3 minus the octant (0,2]^3, a concave corner at the origin whose\n"
                   "inner faces x = 0, y = 0, z = 0 hold cube.off at the identity pose in three f-f contacts",
         ([-1, 0, 2], [-1, 0, 2], [-1, 0, 2]), lambda i, j, k: not (i == 1 and j == 1 and k == 1), 9),
        comb("comb_25", 25),
        comb("comb", 250),
    ]


def write_models(out_dir, verbose=True):
    """Writes every model into out_dir; returns {name: (comment, points, faces, volume)}
    (datasets/tools/make_datasets.py uses the meshes for the manifest's seeds)."""
    os.makedirs(out_dir, exist_ok=True)
    written = {}
    for name, comment, (xs, ys, zs), filled, expected_faces in models():
        points, faces, volume = grid_model(xs, ys, zs, filled)
        merged = check(name, points, faces, volume)
        if merged != expected_faces:
            raise SystemExit(f"{name}: {merged} merged faces, expected {expected_faces}")
        text = (f"{comment}\nGenerated by datasets/tools/make_models.py. Volume {volume}; "
                f"{len(points)} vertices, {len(faces)} quads, {merged} faces after merging.")
        write_off(os.path.join(out_dir, name + ".off"), text, points, faces)
        if verbose:
            print(f"{name}.off: {len(points)} vertices, {len(faces)} quads, {merged} merged faces, volume {volume}")
        written[name] = (comment, points, faces, volume)
    return written


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    write_models(sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "models"))


if __name__ == "__main__":
    main()

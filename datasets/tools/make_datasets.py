#!/usr/bin/env python3
"""Writes the datasets of cstate: every model (datasets/models/*.off) and the manifest of object
pairs with their seed poses (datasets/manifest.json). Python 3 standard library only.

    python3 datasets/tools/make_datasets.py [--out DIR]      (default DIR: datasets/)

writes DIR/models/*.off and DIR/manifest.json. The grid models of make_models.py are written by
its own code (byte-identical to `make_models.py`); the others are built here:

  * prisms: a simple polygon (exact rationals, possibly non-convex) extruded along an axis;
  * square lathes: a profile (r, z) turned into nested squares |x|, |y| <= r at height z
    (pegs with chamfers, chamfered holes, posts, stepped pyramids);
  * plates with a polygonal hole (the hole star-shaped about the plate's centre).

Every mesh is checked here, independently of cstate: closed and 2-manifold (each directed
edge once, its reverse once, one fan per vertex), planar faces, one shell, and outward
oriented with the signed volume equal to the volume of the construction (computed from
the shape, not from the mesh). Then the element ids that cstate gives (kernel/README.md,
"Element ids": faces by smallest input face, corners in input order, edges by their sorted
vertex ids) are recomputed here, so that each seed's CF text is derived from the
construction: every seed names its principal contacts geometrically (a face of A by its
normal and a point, an edge by its end points, ...), the generator turns them into ids and
checks that the placed elements meet as the contact type requires (coplanar, on the plane,
collinear). tests/datasets checks the same CFs against `cstate detect`.
"""

import argparse
import functools
import json
import math
import os
import sys
from fractions import Fraction as F

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_models  # noqa: E402  (the grid models, written by their own generator)


# ----------------------------------------------------------------------------- vectors

def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def add(a, b):
    return tuple(x + y for x, y in zip(a, b))


def scale(a, s):
    return tuple(x * s for x in a)


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def primitive(v):
    """The integer vector with coprime components along the rational vector v (same direction)."""
    den = 1
    for c in v:
        den = den * F(c).denominator // math.gcd(den, F(c).denominator)
    ints = [int(F(c) * den) for c in v]
    g = 0
    for c in ints:
        g = math.gcd(g, abs(c))
    if g == 0:
        raise ValueError("zero vector")
    return tuple(c // g for c in ints)


def newell(points, f):
    """Area-weighted normal of a planar polygon (exact; any simple polygon, convex or not)."""
    n = [F(0), F(0), F(0)]
    for i in range(len(f)):
        p, q = points[f[i]], points[f[(i + 1) % len(f)]]
        n[0] += (p[1] - q[1]) * (p[2] + q[2])
        n[1] += (p[2] - q[2]) * (p[0] + q[0])
        n[2] += (p[0] - q[0]) * (p[1] + q[1])
    return tuple(n)


def parallel(a, b):
    return cross(a, b) == (0, 0, 0)


def num(x):
    """Exact text of a rational: an integer or p/q."""
    x = F(x)
    return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"


# ----------------------------------------------------------------------------- rotations

def quat_mul(p, q):
    w1, x1, y1, z1 = p
    w2, x2, y2, z2 = q
    return (w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2)


def canonical_quat(q):
    """Primitive integer quaternion with its first nonzero component positive (as cstate keeps it)."""
    p = primitive(q)
    for c in p:
        if c != 0:
            return p if c > 0 else tuple(-x for x in p)
    raise ValueError("zero quaternion")


def rotate(q, v):
    """R(q) v with R(q) = M(q) / |q|^2 (DESIGN.md §3)."""
    w, x, y, z = (F(c) for c in q)
    n2 = w * w + x * x + y * y + z * z
    m = ((w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)),
         (2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)),
         (2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z))
    return tuple(sum(m[i][j] * v[j] for j in range(3)) / n2 for i in range(3))


def rot_between(u, v):
    """A quaternion turning direction u onto direction v; u and v rational of equal length
    (so that 1 + cos and the axis are rational). For opposite u and v, a half turn about an
    axis perpendicular to u."""
    u, v = tuple(F(c) for c in u), tuple(F(c) for c in v)
    if dot(u, u) != dot(v, v):
        raise ValueError("rot_between: lengths differ")
    c = cross(u, v)
    w = dot(u, u) + dot(u, v)
    if w == 0:  # opposite: half turn about a perpendicular axis
        axis = cross(u, (1, 0, 0)) if cross(u, (1, 0, 0)) != (0, 0, 0) else cross(u, (0, 1, 0))
        return canonical_quat((0,) + axis)
    return canonical_quat((w,) + c)


class Pose:
    def __init__(self, q=(1, 0, 0, 0), t=(0, 0, 0)):
        self.q = canonical_quat(q)
        self.t = tuple(F(c) for c in t)

    def apply(self, p):
        return add(rotate(self.q, p), self.t)

    def vec(self, v):
        return rotate(self.q, v)

    def text(self):
        return f"q={','.join(str(c) for c in self.q)} t={','.join(num(c) for c in self.t)}"


# ----------------------------------------------------------------------------- meshes

class Mesh:
    """An input mesh (points, polygons) with the elements cstate derives from it."""

    def __init__(self, name, points, faces, volume, comment, convex=None):
        self.name, self.comment, self.volume = name, comment, volume
        self.points = [tuple(F(c) for c in p) for p in points]
        self.faces = faces
        self.convex_expected = convex
        check_mesh(self)
        derive_elements(self)
        if convex is not None and (self.concave_edges == 0) != convex:
            raise SystemExit(f"{name}: convexity {self.concave_edges == 0}, expected {convex}")

    # Element lookup by geometry (coordinates in the model's own frame).
    def face(self, normal, point):
        normal = primitive(normal)
        hits = [i for i, (n, d) in enumerate(self.face_planes)
                if n == normal and dot(n, point) == d and self.point_in_face(i, point)]
        if len(hits) != 1:
            raise SystemExit(f"{self.name}: {len(hits)} faces with normal {normal} at {point}")
        return ("f", hits[0])

    def point_in_face(self, fid, point):
        n = self.face_planes[fid][0]
        drop = max(range(3), key=lambda k: abs(n[k]))
        keep = [k for k in range(3) if k != drop]
        px, py = point[keep[0]], point[keep[1]]
        for fi in self.members[fid]:
            poly = [(self.points[v][keep[0]], self.points[v][keep[1]]) for v in self.faces[fi]]
            if point_in_polygon(poly, px, py):
                return True
        return False

    def vertex(self, point):
        point = tuple(F(c) for c in point)
        hits = [i for i, p in enumerate(self.corner_points) if p == point]
        if len(hits) != 1:
            raise SystemExit(f"{self.name}: no vertex at {point}")
        return ("v", hits[0])

    def edge(self, p, q):
        a, b = self.vertex(p)[1], self.vertex(q)[1]
        key = (min(a, b), max(a, b))
        if key not in self.edge_index:
            raise SystemExit(f"{self.name}: no edge {p}-{q}")
        return ("e", self.edge_index[key])

    def geometry(self, ref):
        """(kind, data) of an element: face -> (normal, offset), edge -> (p, q), vertex -> p."""
        kind, i = ref
        if kind == "f":
            return self.face_planes[i]
        if kind == "e":
            a, b = self.edge_list[i]
            return (self.corner_points[a], self.corner_points[b])
        return self.corner_points[i]


def point_in_polygon(poly, x, y):
    """Closed polygon test (boundary counts as inside), exact."""
    n = len(poly)
    for i in range(n):
        (x1, y1), (x2, y2) = poly[i], poly[(i + 1) % n]
        if (x2 - x1) * (y - y1) - (y2 - y1) * (x - x1) == 0 and min(x1, x2) <= x <= max(x1, x2) \
                and min(y1, y2) <= y <= max(y1, y2):
            return True
    inside = False
    for i in range(n):
        (x1, y1), (x2, y2) = poly[i], poly[(i + 1) % n]
        if (y1 > y) != (y2 > y):
            xc = x1 + (y - y1) * (x2 - x1) / (y2 - y1)
            if xc > x:
                inside = not inside
    return inside


def check_mesh(m):
    name, points, faces = m.name, m.points, m.faces
    directed = {}
    for fi, f in enumerate(faces):
        if len(set(f)) != len(f) or len(f) < 3:
            raise SystemExit(f"{name}: face {fi} repeats a vertex")
        for a, b in zip(f, f[1:] + f[:1]):
            if (a, b) in directed:
                raise SystemExit(f"{name}: directed edge {a}->{b} used twice")
            directed[(a, b)] = fi
    for (a, b) in directed:
        if (b, a) not in directed:
            raise SystemExit(f"{name}: edge {a}->{b} has no opposite")
    used = {v for f in faces for v in f}
    if used != set(range(len(points))):
        raise SystemExit(f"{name}: unused vertices")
    # One fan per vertex.
    outs = {}
    for (a, b) in directed:
        outs.setdefault(a, []).append((a, b))
    for v, es in outs.items():
        nxt = {}
        for (a, b) in es:
            f = faces[directed[(a, b)]]
            nxt[(a, b)] = (v, f[f.index(v) - 1])
        seen, e = 0, es[0]
        while True:
            seen += 1
            e = nxt[e]
            if e == es[0]:
                break
        if seen != len(es):
            raise SystemExit(f"{name}: vertex {v} is not manifold")
    # Planar, nonzero area.
    for fi, f in enumerate(faces):
        n = newell(points, f)
        if n == (0, 0, 0) or any(dot(n, sub(points[v], points[f[0]])) != 0 for v in f):
            raise SystemExit(f"{name}: face {fi} degenerate or non-planar")
    # Signed volume (fan from the first vertex of each planar face; exact for any polygon).
    vol6 = F(0)
    for f in faces:
        p0 = points[f[0]]
        for a, b in zip(f[1:], f[2:]):
            vol6 += dot(p0, cross(points[a], points[b]))
    if vol6 / 6 != m.volume or m.volume <= 0:
        raise SystemExit(f"{name}: signed volume {vol6 / 6} != {m.volume}")
    # One shell.
    shells = make_models.Disjoint_sets(len(faces))
    for (a, b), fi in directed.items():
        shells.union(fi, directed[(b, a)])
    if len({shells.find(f) for f in range(len(faces))}) != 1:
        raise SystemExit(f"{name}: more than one shell")
    m.directed = directed


def derive_elements(m):
    """cstate's elements (kernel/README.md): merged faces numbered by their smallest input face,
    corners (vertices on boundary segments that are not inside a straight edge) in input
    order, edges (maximal chains of boundary segments) sorted by their corner ids."""
    points, faces, directed = m.points, m.faces, m.directed
    normals = [primitive(newell(points, f)) for f in faces]
    merged_faces = make_models.Disjoint_sets(len(faces))
    find = merged_faces.find
    for (a, b), fi in directed.items():
        fj = directed[(b, a)]
        if normals[fi] == normals[fj]:
            merged_faces.union(fi, fj)
    face_of_root, merged = {}, []
    for fi in range(len(faces)):
        r = find(fi)
        if r not in face_of_root:
            face_of_root[r] = len(face_of_root)
        merged.append(face_of_root[r])
    m.face_count = len(face_of_root)
    m.members = [[] for _ in range(m.face_count)]
    for fi, g in enumerate(merged):
        m.members[g].append(fi)
    m.face_planes = []
    for g in range(m.face_count):
        f = faces[m.members[g][0]]
        n = normals[m.members[g][0]]
        m.face_planes.append((n, dot(n, points[f[0]])))
    seg_at = [[] for _ in points]
    for (a, b), fi in directed.items():
        if a < b and merged[fi] != merged[directed[(b, a)]]:
            seg_at[a].append(b)
            seg_at[b].append(a)
    vid, chain = [-1] * len(points), [False] * len(points)
    m.corner_points = []
    for i, s in enumerate(seg_at):
        if not s:
            continue
        if len(s) == 2 and parallel(sub(points[s[0]], points[i]), sub(points[s[1]], points[i])):
            chain[i] = True
            continue
        vid[i] = len(m.corner_points)
        m.corner_points.append(points[i])
    used = set()
    edges = []
    for c in range(len(points)):
        if vid[c] < 0:
            continue
        for nb in seg_at[c]:
            if (c, nb) in used:
                continue
            prev, cur = c, nb
            used.update({(prev, cur), (cur, prev)})
            while chain[cur]:
                s = seg_at[cur]
                prev, cur = cur, (s[1] if s[0] == prev else s[0])
                used.update({(prev, cur), (cur, prev)})
            edges.append((min(vid[c], vid[cur]), max(vid[c], vid[cur]), c, cur))
    edges.sort()
    m.edge_list = [(a, b) for a, b, _, _ in edges]
    if len(set(m.edge_list)) != len(m.edge_list):
        raise SystemExit(f"{m.name}: two edges join the same corners")
    m.edge_index = {e: i for i, e in enumerate(m.edge_list)}
    # Convexity of each edge: (n_left x n_right) . (p1 - p0) > 0 with face_left traversing
    # p0 -> p1 (kernel/README.md).
    m.concave_edges = 0
    for a, b, ia, ib in edges:
        nxt = [v for v in seg_at[ia]]
        # the first segment of the chain from corner ia toward ib: the one of this edge
        first = None
        for v in nxt:
            if v == ib or chain[v]:
                # follow to check it reaches ib
                prev, cur = ia, v
                while chain[cur] and cur != ib:
                    s = seg_at[cur]
                    prev, cur = cur, (s[1] if s[0] == prev else s[0])
                if cur == ib:
                    first = v
                    break
        fl, fr = merged[directed[(ia, first)]], merged[directed[(first, ia)]]
        nl, nr = m.face_planes[fl][0], m.face_planes[fr][0]
        if dot(cross(nl, nr), sub(points[first], points[ia])) < 0:
            m.concave_edges += 1


def write_off(path, m, generator="make_datasets.py", fmt=None):
    """Writes model m as OFF with its comment header; fmt formats a coordinate (num by default).
    make_degenerate.py writes its models through this too (its name, its decimal format)."""
    fmt = fmt or num
    with open(path, "w") as out:
        out.write("OFF\n")
        text = (f"{m.comment}\nGenerated by datasets/tools/{generator}. Volume {num(m.volume)}; "
                f"{len(m.points)} vertices, {len(m.faces)} input faces, {m.face_count} faces after merging.")
        for line in text.strip().splitlines():
            out.write(f"# {line}\n")
        out.write(f"{len(m.points)} {len(m.faces)} 0\n")
        for p in m.points:
            out.write(" ".join(fmt(c) for c in p) + "\n")
        for f in m.faces:
            out.write(f"{len(f)} " + " ".join(str(v) for v in f) + "\n")


# ----------------------------------------------------------------------------- builders

def angular_cmp(p, q):
    """Exact counter-clockwise order of 2-D directions from the +x axis (angle in [0, 2 pi))."""
    def upper(v):
        return v[1] > 0 or (v[1] == 0 and v[0] > 0)
    if upper(p) != upper(q):
        return -1 if upper(p) else 1
    c = p[0] * q[1] - p[1] * q[0]
    return -1 if c > 0 else (1 if c < 0 else 0)


def polygon_area(poly):
    return sum(F(x1) * F(y2) - F(x2) * F(y1)
               for (x1, y1), (x2, y2) in zip(poly, poly[1:] + poly[:1])) / 2


# Axis layouts: a prism's profile lies in the plane of the first two axes and is extruded along
# the third; cyclic permutations keep the orientation.
LAYOUT = {"xy": (0, 1, 2), "yz": (1, 2, 0), "zx": (2, 0, 1)}


def prism(name, profile, h0, h1, comment, layout="xy", convex=None):
    """The polygon `profile` (2-D, simple, any orientation) extruded from h0 to h1 along the
    third axis of `layout`. Volume = area x height."""
    profile = [(F(a), F(b)) for a, b in profile]
    if polygon_area(profile) < 0:
        profile.reverse()
    n = len(profile)
    ax = LAYOUT[layout]

    def place(a, b, h):
        p = [None, None, None]
        p[ax[0]], p[ax[1]], p[ax[2]] = a, b, F(h)
        return tuple(p)

    points = [place(a, b, h0) for a, b in profile] + [place(a, b, h1) for a, b in profile]
    faces = [list(range(n - 1, -1, -1)), list(range(n, 2 * n))]
    for i in range(n):
        j = (i + 1) % n
        faces.append([i, j, n + j, n + i])
    return Mesh(name, points, faces, polygon_area(profile) * (F(h1) - F(h0)), comment, convex)


def square_lathe(name, profile, comment, closed=False, convex=None):
    """Nested squares |x|, |y| <= r at height z for the profile points (r, z), consecutive
    squares joined by four planar trapezoids. Open profile: a solid with square caps at the
    first and last point (listed from bottom to top along the outer surface). Closed profile:
    a tube (genus 1). Volume: the sum of the square frustums, h/3 (A + B + sqrt(AB)) with
    A = 4r^2, so h/3 * 4 (r0^2 + r0 r1 + r1^2)."""
    prof = [(F(r), F(z)) for r, z in profile]
    corners = ((-1, -1), (1, -1), (1, 1), (-1, 1))
    points, loops = [], []
    for r, z in prof:
        loops.append([len(points) + k for k in range(4)])
        points.extend((sx * r, sy * r, z) for sx, sy in corners)
    faces = []
    pairs = list(zip(range(len(prof)), range(1, len(prof))))
    if closed:
        pairs.append((len(prof) - 1, 0))
    for i, j in pairs:
        for k in range(4):
            faces.append([loops[i][k], loops[i][(k + 1) % 4], loops[j][(k + 1) % 4], loops[j][k]])
    # Signed frustum volumes: a segment going up (outer side) adds, one going down (a hole's
    # side) subtracts; a closed profile is listed counter-clockwise in the (r, z) half-plane.
    volume = sum((z1 - z0) * 4 * (r0 * r0 + r0 * r1 + r1 * r1) / 3
                 for (r0, z0), (r1, z1) in [(prof[i], prof[j]) for i, j in pairs])
    if not closed:
        faces.insert(0, list(reversed(loops[0])))
        faces.append(list(loops[-1]))
    return Mesh(name, points, faces, volume, comment, convex)


def plate_with_polygon_hole(name, hole, half, z0, z1, comment):
    """The plate [-half, half]^2 x [z0, z1] with the polygonal hole `hole` through it; the hole
    is star-shaped about the origin and listed counter-clockwise. The ring between the hole
    and the square is cut by rays from the origin through the hole's vertices (and the
    square's corners), so every piece is a simple polygon and the mesh conforms."""
    hole = [(F(a), F(b)) for a, b in hole]
    half = F(half)
    if polygon_area(hole) <= 0:
        raise SystemExit(f"{name}: hole must be counter-clockwise")

    def on_square(p):  # the ray from the origin through p meets the square here
        s = half / max(abs(p[0]), abs(p[1]))
        return (p[0] * s, p[1] * s)

    square = [(half, F(0)), (half, half), (F(0), half), (-half, half), (-half, F(0)), (-half, -half),
              (F(0), -half), (half, -half)]
    # Outer ring: the square's corners plus the ray points of the hole vertices, in angular order.
    outer = {on_square(p) for p in hole} | {c for c in square if abs(c[0]) == abs(c[1])}
    outer = list(outer)
    outer.sort(key=functools.cmp_to_key(angular_cmp))
    # Rotate the hole so it starts at its first vertex in angular order.
    start = min(range(len(hole)), key=functools.cmp_to_key(lambda i, j: angular_cmp(hole[i], hole[j])))
    hole = hole[start:] + hole[:start]
    ray = [on_square(p) for p in hole]
    nh, no = len(hole), len(outer)
    points = [(a, b, F(z0)) for a, b in hole] + [(a, b, F(z1)) for a, b in hole] + \
             [(a, b, F(z0)) for a, b in outer] + [(a, b, F(z1)) for a, b in outer]
    hb, ht, ob, ot = 0, nh, 2 * nh, 2 * nh + no
    oidx = {p: i for i, p in enumerate(outer)}
    faces = []
    for i in range(nh):
        j = (i + 1) % nh
        a, b = oidx[ray[i]], oidx[ray[j]]
        run = []  # outer vertices from ray i to ray j counter-clockwise
        k = a
        while True:
            run.append(k)
            if k == b:
                break
            k = (k + 1) % no
        # top piece, counter-clockwise seen from +z: hole i, outer run..., hole j
        faces.append([ht + i] + [ot + k for k in run] + [ht + j])
        faces.append(list(reversed([hb + i] + [ob + k for k in run] + [hb + j])))
        # hole wall: material outside the hole, normal toward the axis
        faces.append([hb + j, hb + i, ht + i, ht + j])
    for k in range(no):
        kk = (k + 1) % no
        faces.append([ob + k, ob + kk, ot + kk, ot + k])
    volume = ((2 * half) ** 2 - polygon_area(hole)) * (F(z1) - F(z0))
    return Mesh(name, points, faces, volume, comment)


def lattice_circle(radius):
    """The integer points on the circle x^2 + y^2 = radius^2, counter-clockwise from +x."""
    pts = []
    for x in range(-radius, radius + 1):
        y2 = radius * radius - x * x
        y = math.isqrt(y2)
        if y * y == y2:
            pts.append((x, y))
            if y:
                pts.append((x, -y))
    return sorted(set(pts), key=functools.cmp_to_key(angular_cmp))


def star(outer, inner_scale):
    """A star polygon: the outer points and, between consecutive ones, their midpoint scaled by
    inner_scale toward the origin."""
    out = []
    for i, p in enumerate(outer):
        q = outer[(i + 1) % len(outer)]
        out.append(p)
        out.append(((p[0] + q[0]) * F(inner_scale) / 2, (p[1] + q[1]) * F(inner_scale) / 2))
    return out


# ----------------------------------------------------------------------------- models

def xz(profile):
    """A profile given as (x, z) pairs, for layout "zx" (profile plane (z, x), extruded along y)."""
    return [(z, x) for x, z in profile]


def grid_mesh(name, comment, xs, ys, zs, filled):
    points, faces, volume = make_models.grid_model(xs, ys, zs, filled)
    return Mesh(name, points, faces, volume, comment)


STAR8 = star([(F(a, 2), F(b, 2)) for a, b in
              [(5, 0), (3, 4), (0, 5), (-3, 4), (-5, 0), (-3, -4), (0, -5), (3, -4)]], F(1, 2))
BIG_R = 5 * 13 * 17 * 29 * 37  # 1185665: 972 lattice points on the circle of this radius


def prism_points():
    pts = [p for p in lattice_circle(BIG_R) if p[0] != 0 and p[1] != 0]
    return [(F(2 * a, BIG_R), F(2 * b, BIG_R)) for a, b in pts]


def stepped_profile(steps, run, rise):
    """Staircase (r, z) profile of a stepped pyramid: `steps` layers, each `rise` high and `run`
    narrower than the one below; the top layer has half-width `run`."""
    prof = []
    for k in range(steps):
        r = run * (steps - k)
        prof += [(r, rise * k), (r, rise * (k + 1))]
    return prof


def new_models():
    """The models built here (name -> Mesh)."""
    P = {}

    def put(m):
        P[m.name] = m

    put(prism("wedge", xz([(0, 0), (F(3, 2), 0), (0, 2)]), 0, 1,
              "wedge: right-triangle profile (x,z) (0,0),(3/2,0),(0,2) extruded along y in [0,1];\n"
              "its slanted face has the rational unit normal (4,0,3)/5 (a 3-4-5 slope)", "zx", convex=True))
    put(prism("ramp", xz([(-2, -2), (12, -2), (12, 9), (0, 0), (F(-6, 5), F(8, 5)), (-2, 1)]), -2, 2,
              "ramp with a stop: profile (x,z) (-2,-2),(12,-2),(12,9),(0,0),(-6/5,8/5),(-2,1) extruded along\n"
              "y in [-2,2]; the incline (0,0)-(12,9) has unit normal (-3,0,4)/5, the stop face (0,0)-(-6/5,8/5)\n"
              "is perpendicular to it (normal (4,0,3)/5), meeting it in a concave edge at x = z = 0", "zx"))
    put(prism("peg", [(0, 0), (1, 0), (1, 1), (0, 1)], 0, 3,
              "square peg [0,1]x[0,1]x[0,3]: fits the hole of plate_with_hole.off exactly", convex=True))
    put(prism("peg_thin", [(0, 0), (F(1, 2), 0), (F(1, 2), F(1, 2)), (0, F(1, 2))], 0, 2,
              "thin square peg [0,1/2]x[0,1/2]x[0,2]: loose in the pocket of pocket.off", convex=True))
    put(grid_mesh("pocket", "block [0,3]x[0,3]x[0,2] with the blind square hole (pocket) [1,2]x[1,2]x[1,2]",
                  [0, 1, 2, 3], [0, 1, 2, 3], [0, 1, 2], lambda i, j, k: not (i == 1 and j == 1 and k == 1)))
    put(square_lathe("peg_centered", [(F(1, 2), 0), (F(1, 2), 3)],
                     "square peg |x|,|y| <= 1/2, z in [0,3] (centred on the z axis)", convex=True))
    put(square_lathe("peg_chamfered", [(F(1, 4), 0), (F(1, 2), F(1, 4)), (F(1, 2), 3)],
                     "chamfered square peg: |x|,|y| <= 1/2 for z in [1/4,3], a 45-degree chamfer down to the\n"
                     "tip |x|,|y| <= 1/4 at z = 0 (chamfer faces with normals (+-1,0,-1), (0,+-1,-1))", convex=True))
    put(square_lathe("plate_chamfered_hole", [(2, 0), (2, 2), (1, 2), (F(1, 2), F(3, 2)), (F(1, 2), 0)],
                     "plate |x|,|y| <= 2, z in [0,2] with a square hole |x|,|y| <= 1/2 through it, chamfered at the\n"
                     "top at 45 degrees: the opening widens from |x|,|y| <= 1/2 at z = 3/2 to |x|,|y| <= 1 at z = 2",
                     closed=True))
    put(prism("star8", STAR8, 0, 1,
              "8-pointed star prism, z in [0,1]: tips (5,0),(3,4),(0,5),... /2 (Pythagorean points on the\n"
              "circle of radius 5/2), between consecutive tips their midpoint scaled by 1/2 (reflex vertices)",
              convex=False))
    put(plate_with_polygon_hole("plate_star_hole", STAR8, 4, 0, 1,
                                "plate [-4,4]x[-4,4]x[0,1] with a hole of the profile of star8.off through it"))
    pts = prism_points()
    put(prism("prism_968", pts, 0, 1,
              f"968-sided prism, z in [0,1]: the integer points (a,b) of the circle a^2 + b^2 = {BIG_R}^2 other\n"
              f"than (+-{BIG_R},0), (0,+-{BIG_R}), scaled by 2/{BIG_R} (radius 2); strictly convex; the side faces\n"
              f"x = +-{num(pts[0][0])} and y = +-{num(pts[0][0])} are axis-aligned", convex=True))
    put(square_lathe("pyramid_3", stepped_profile(3, 1, F(3, 4)),
                     "stepped pyramid of 3 square layers: |x|,|y| <= 3, 2, 1, each 3/4 high (z in [0,9/4]);\n"
                     "the outer edges of the treads lie on planes of slope 3/4 (unit normal (3,0,4)/5 on the +x side)"))
    put(square_lathe("pyramid_200", stepped_profile(200, 1, F(3, 4)),
                     "stepped pyramid of 200 square layers: |x|,|y| <= 200 - k for z in [3k/4, 3(k+1)/4], k = 0..199;\n"
                     "the outer tread edges lie on planes of slope 3/4"))
    stairs = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 2), (1, 2), (1, 1), (0, 1)]
    put(prism("stairs", xz(stairs), 0, 2,
              "staircase of 3 unit steps: profile (x,z) (0,0),(3,0),(3,3),(2,3),(2,2),(1,2),(1,1),(0,1), y in [0,2]",
              "zx"))
    put(prism("stairs_top", xz([(3, 4), (0, 4), (0, 1), (1, 1), (1, 2), (2, 2), (2, 3), (3, 3)]), 0, 1,
              "the complement of stairs.off in [0,3]x[0,4] (x,z): profile (3,4),(0,4),(0,1),(1,1),(1,2),(2,2),\n"
              "(2,3),(3,3), y in [0,1]; mates with stairs.off at the identity", "zx"))
    put(prism("u_channel", xz([(0, 0), (1, 0), (1, 1), (2, 1), (2, 0), (3, 0), (3, 2), (0, 2)]), 0, 1,
              "U channel opening downward: [0,3]x[0,2] (x,z) minus the channel [1,2]x[0,1], y in [0,1]", "zx"))
    put(prism("rail", xz([(-2, -1), (5, -1), (5, 0), (2, 0), (2, 1), (1, 1), (1, 0), (-2, 0)]), -1, 2,
              "rail on a base (inverted T): base [-2,5]x[-1,0] and rail [1,2]x[0,1] (x,z), y in [-1,2];\n"
              "the channel of u_channel.off fits the rail exactly", "zx"))
    put(prism("t_piece", xz([(0, 0), (3, 0), (3, 1), (2, 1), (2, 4), (1, 4), (1, 1), (0, 1)]), 0, 1,
              "T piece (T-bolt): head [0,3]x[0,1] and stem [1,2]x[1,4] (x,z), y in [0,1]", "zx"))
    put(grid_mesh("t_slot", "block [-1,5]x[0,2]x[-1,4] with a T-slot through it along y: head [0,4]x[0,2] and\n"
                            "neck [1,3]x[2,4] (x,z), open at the top z = 4",
                  [-1, 0, 1, 3, 4, 5], [0, 2], [-1, 0, 2, 4],
                  lambda i, j, k: not ((k == 1 and 1 <= i <= 3) or (k == 2 and i == 2))))
    put(prism("diamond", [(1, 0), (0, 1), (-1, 0), (0, -1)], 0, 2,
              "diamond prism: the square (1,0),(0,1),(-1,0),(0,-1) extruded along z in [0,2]", convex=True))
    put(prism("v_groove", [(-4, -1), (4, -1), (4, 4), (0, 0), (-4, 4)], -1, 3,
              "block with a 90-degree V-groove along z: profile (x,y) (-4,-1),(4,-1),(4,4),(0,0),(-4,4),\n"
              "z in [-1,3]; the groove sides y = |x| meet in the concave edge x = y = 0"))
    put(prism("table_big", [(-1000, -1000), (1000, -1000), (1000, 1000), (-1000, 1000)], -1, 0,
              "table [-1000,1000]x[-1000,1000]x[-1,0] (top face z = 0) for the large bodies", convex=True))
    put(prism("beam", [(0, 0), (4, 0), (4, 1), (0, 1)], 0, 1, "beam [0,4]x[0,1]x[0,1]", convex=True))
    put(square_lathe("post", [(2, -1), (2, 0), (F(1, 2), 0), (F(1, 2), 2)],
                     "post on a base: base |x|,|y| <= 2, z in [-1,0], post |x|,|y| <= 1/2, z in [0,2];\n"
                     "the hole of plate_with_hole.off fits the post exactly"))
    return P


# ----------------------------------------------------------------------------- seeds

PC_ORDER = ["f-f", "f-e", "e-f", "f-v", "v-f", "e-e-cross", "e-v", "v-e", "v-v", "e-e-touch"]
KINDS = {"f-f": "ff", "f-e": "fe", "e-f": "ef", "f-v": "fv", "v-f": "vf", "e-e-cross": "ee", "e-v": "ev",
         "v-e": "ve", "v-v": "vv", "e-e-touch": "ee"}


def check_pc(a, b, pose, pc):
    """The placed elements meet as the type requires: the equalities of DESIGN.md §7 (the
    relative-interior conditions are left to the construction and to cstate)."""
    typ, ra, rb = pc
    if (ra[0] + rb[0]) != KINDS[typ]:
        raise SystemExit(f"{a.name}/{b.name}: {typ} with elements {ra}, {rb}")

    def placed(ref):  # A's element in B's frame
        g = a.geometry(ref)
        if ref[0] == "f":
            n, d = g
            p0 = pose.apply(a.points[a.faces[a.members[ref[1]][0]][0]])
            return (pose.vec(n), p0)
        if ref[0] == "e":
            return (pose.apply(g[0]), pose.apply(g[1]))
        return pose.apply(g)

    ga, gb = placed(ra), b.geometry(rb)
    ok = True
    if typ == "f-f":
        ok = primitive(ga[0]) == tuple(-c for c in gb[0]) and dot(gb[0], ga[1]) == gb[1]
    elif typ in ("e-f", "v-f"):
        pts = ga if typ == "e-f" else (ga,)
        ok = all(dot(gb[0], p) == gb[1] for p in pts)
    elif typ in ("f-e", "f-v"):
        pts = gb if typ == "f-e" else (gb,)
        ok = all(dot(ga[0], sub(p, ga[1])) == 0 for p in pts)
    elif typ in ("e-e-cross", "e-e-touch"):
        u, v = sub(ga[1], ga[0]), sub(gb[1], gb[0])
        coplanar = dot(cross(u, v), sub(gb[0], ga[0])) == 0
        ok = coplanar and (parallel(u, v) == (typ == "e-e-touch"))
        if typ == "e-e-touch":
            ok = ok and parallel(u, sub(gb[0], ga[0]))
    else:
        raise SystemExit(f"check_pc: type {typ} not used by the datasets")
    if not ok:
        raise SystemExit(f"{a.name}/{b.name} at {pose.text()}: {typ}{ra}{rb} does not hold")


def cf_text(pcs):
    key = sorted(set((PC_ORDER.index(t), ra[1], rb[1]) for t, ra, rb in pcs))
    return " + ".join(f"{PC_ORDER[t]}({KINDS[PC_ORDER[t]][0]}{x},{KINDS[PC_ORDER[t]][1]}{y})"
                      for t, x, y in key) or "none"


def rest(a, b, q, b_face, target):
    """A (convex near its lowest part) turned by q and moved along B's face normal until it
    rests on that face's plane, its first lowest corner placed at `target` (a point of the
    plane). Returns (pose, PCs): the lowest corners of A in the direction of the normal give
    the PCs by construction: every face of A with all its corners among them is an f-f, an
    edge with both ends among them (not bounding such a face) an e-f, a remaining corner a
    v-f."""
    n, d = b.geometry(b_face)
    heights = [dot(n, rotate(q, p)) for p in a.corner_points]
    low = min(heights)
    S = {i for i, h in enumerate(heights) if h == low}
    first = min(S)
    t = sub(target, rotate(q, a.corner_points[first]))
    if dot(n, target) != d:
        raise SystemExit(f"rest: target {target} not on the plane of {b.name} {b_face}")
    pose = Pose(q, t)
    corner_of = {p: i for i, p in enumerate(a.corner_points)}
    face_corners = {}
    for fid in range(a.face_count):
        face_corners[fid] = {corner_of[a.points[v]] for fi in a.members[fid] for v in a.faces[fi]
                             if a.points[v] in corner_of}
    pcs, covered_edges, covered = [], set(), set()
    for fid, cs in face_corners.items():
        if cs <= S:
            pcs.append(("f-f", ("f", fid), b_face))
            covered |= cs
            covered_edges |= {e for e, (u, v) in enumerate(a.edge_list) if u in cs and v in cs}
    for e, (u, v) in enumerate(a.edge_list):
        if u in S and v in S and e not in covered_edges:
            pcs.append(("e-f", ("e", e), b_face))
            covered |= {u, v}
    for v in sorted(S - covered):
        pcs.append(("v-f", ("v", v), b_face))
    return pose, pcs


class Pair:
    def __init__(self, name, a, b, source):
        self.name, self.a, self.b, self.source = name, a, b, source
        self.seeds = []

    def seed(self, label, pose, pcs, why):
        for pc in pcs:
            check_pc(self.a, self.b, pose, pc)
        self.seeds.append({"name": label, "pose": pose.text(), "cf": cf_text(pcs), "pcs": len(set(pcs)),
                           "why": " ".join(why.split())})
        return self

    def rest_seed(self, label, q, b_face, target, why, expect):
        pose, pcs = rest(self.a, self.b, q, b_face, target)
        got = [t for t, _, _ in pcs]
        if sorted(got) != sorted(expect):
            raise SystemExit(f"{self.name} {label}: resting contacts {got}, expected {expect}")
        return self.seed(label, pose, pcs, why)


# ----------------------------------------------------------------------------- pairs

I = (1, 0, 0, 0)          # identity
HALF_X = (0, 1, 0, 0)     # half turn about x: (x,y,z) -> (x,-y,-z)
HALF_Y = (0, 0, 1, 0)     # half turn about y: (x,y,z) -> (-x,y,-z)
QUARTER_Y = (1, 0, 1, 0)  # quarter turn about y: (x,y,z) -> (z,y,-x)
QUARTER_Z = (1, 0, 0, 1)  # quarter turn about z: (x,y,z) -> (-y,x,z)
TILT_X = (2, 1, 0, 0)     # about x, cos 3/5, sin 4/5
GENERIC = (6, 3, 2, -1)   # |q|^2 = 50; no face or edge of a box horizontal


def ff(a, an, ap, b, bn, bp):
    return ("f-f", a.face(an, ap), b.face(bn, bp))


def pairs(M):
    """The object pairs (A moving, B fixed) and their seeds. M: name -> Mesh."""
    out = []

    def pair(name, a, b, source):
        p = Pair(name, M[a], M[b], source)
        out.append(p)
        return p

    h = F(1, 2)
    q4 = F(1, 4)

    # --- blocks: table, corner, slot, notch ---------------------------------------------
    p = pair("cube_on_table", "cube", "table", "block on a table: the paper's running example (cube, 10x10 table)")
    A, B = p.a, p.b
    top = B.face((0, 0, 1), (0, 0, 0))
    p.seed("flat", Pose(), [ff(A, (0, 0, -1), (h, h, 0), B, (0, 0, 1), (0, 0, 0))],
           "bottom face z = 0 on the table top, fully inside it")
    p.rest_seed("on an edge", TILT_X, top, (0, 0, 0),
                "turned about x (cos 3/5): the edge on the x axis is the lowest element, inside the table top",
                ["e-f"])
    p.rest_seed("on a vertex", GENERIC, top, (0, 0, 0),
                "generic rational rotation (|q|^2 = 50): one lowest vertex, placed at the table's centre", ["v-f"])

    p = pair("cube_in_corner", "cube", "corner", "box in a corner (floor and two walls): classic 3-f-f seed")
    A, B = p.a, p.b
    floor = ff(A, (0, 0, -1), (h, h, 0), B, (0, 0, 1), (1, 1, 0))
    wall_x = ff(A, (-1, 0, 0), (0, h, h), B, (1, 0, 0), (0, 1, 1))
    wall_y = ff(A, (0, -1, 0), (h, 0, h), B, (0, 1, 0), (1, 0, 1))
    p.seed("on the floor", Pose(t=(h, h, 0)), [floor], "bottom on the floor z = 0, away from both walls")
    p.seed("floor and wall", Pose(t=(0, h, 0)), [floor, wall_x], "bottom on the floor, face x = 0 on the wall x = 0")
    p.seed("in the corner", Pose(), [floor, wall_x, wall_y], "bottom, x = 0 and y = 0 faces on floor and both walls")

    p = pair("box_in_slot", "box", "slot", "tight fit: a 2-wide box in a 2-wide slot (assembly benchmark)")
    A, B = p.a, p.b
    bx0 = A.face((-1, 0, 0), (0, 1, h))
    bx2 = A.face((1, 0, 0), (2, 1, h))
    w1 = B.face((1, 0, 0), (1, 1, F(7, 4)))
    w3 = B.face((-1, 0, 0), (3, 1, F(7, 4)))
    p.seed("on a shoulder", Pose(t=(-h, h, 2)), [ff(A, (0, 0, -1), (1, 1, 0), B, (0, 0, 1), (h, 1, 2))],
           "bottom on the left shoulder top z = 2 (overlap [0,1/2] in x), overhanging the slot and the end")
    p.seed("between the walls", Pose(t=(1, h, F(3, 2))), [("f-f", bx0, w1), ("f-f", bx2, w3)],
           "in the slot 1/2 above its floor: the faces x = 0, 2 on the walls x = 1, 3")
    p.seed("tight fit", Pose(t=(1, 0, 1)),
           [("f-f", bx0, w1), ("f-f", bx2, w3), ff(A, (0, 0, -1), (1, 1, 0), B, (0, 0, 1), (2, 1, 1))],
           "fills the slot: bottom on the floor z = 1 and both walls")

    p = pair("cube_in_l_notch", "cube", "l_block", "block in the notch of an L (non-convex B)")
    A, B = p.a, p.b
    p.seed("on the arm", Pose(t=(-h, h, 2)), [ff(A, (0, 0, -1), (h, h, 0), B, (0, 0, 1), (h, h, 2))],
           "bottom on the arm top z = 2 (overlap [0,1/2]x[1/2,1])")
    p.seed("in the notch", Pose(t=(1, h, 1)),
           [ff(A, (0, 0, -1), (h, h, 0), B, (0, 0, 1), (F(3, 2), h, 1)),
            ff(A, (-1, 0, 0), (0, h, h), B, (1, 0, 0), (1, h, F(3, 2)))],
           "bottom on the foot top z = 1, face x = 0 on the arm's inner wall x = 1")

    p = pair("l_blocks_interlocked", "l_block", "l_block", "two L's interlocked into a block (non-convex pair)")
    A, B = p.a, p.b
    foot_top = ff(A, (0, 0, 1), (F(3, 2), h, 1), B, (0, 0, 1), (F(3, 2), h, 1))
    foot_side = ff(A, (1, 0, 0), (2, h, h), B, (1, 0, 0), (1, h, F(3, 2)))
    arm_wall = ff(A, (1, 0, 0), (1, h, F(3, 2)), B, (1, 0, 0), (2, h, h))
    p.seed("foot on foot", Pose(HALF_Y, (F(7, 2), h, 2)), [foot_top],
           "A half-turned about y: its foot's face (top in A's frame) on B's foot top z = 1, 1/2 out of the notch")
    p.seed("sliding in", Pose(HALF_Y, (3, h, F(5, 2))), [foot_side, arm_wall],
           "1/2 above the interlock: A's foot end on B's arm wall x = 1, A's arm wall on B's foot end x = 2")
    p.seed("interlocked", Pose(HALF_Y, (3, h, 2)), [foot_top, foot_side, arm_wall],
           "A's foot fills B's notch: foot on foot, foot end on arm wall, arm wall on foot end")

    p = pair("l_in_corner", "l_block", "corner", "non-convex block in a corner")
    A, B = p.a, p.b
    floor = ff(A, (0, 0, -1), (h, h, 0), B, (0, 0, 1), (1, 1, 0))
    wall_x = ff(A, (-1, 0, 0), (0, h, 1), B, (1, 0, 0), (0, 1, 1))
    wall_y = ff(A, (0, -1, 0), (h, 0, 1), B, (0, 1, 0), (1, 0, 1))
    p.seed("on the floor", Pose(t=(q4, h, 0)), [floor], "bottom [0,2]x[0,1] on the floor, 1/4 past its edge x = 2")
    p.seed("floor and wall", Pose(t=(0, h, 0)), [floor, wall_x], "bottom on the floor, the arm's back x = 0 on the wall")
    p.seed("in the corner", Pose(), [floor, wall_x, wall_y], "bottom, back and the L-shaped side y = 0 on the three faces")

    p = pair("beam_on_slot", "beam", "slot", "beam bridging two supports, or lying in a slot")
    A, B = p.a, p.b
    beam_bottom = A.face((0, 0, -1), (h, h, 0))
    p.seed("on a shoulder", Pose(QUARTER_Z, (F(3, 4), -1, 2)), [("f-f", beam_bottom, B.face((0, 0, 1), (h, 1, 2)))],
           "turned a quarter about z (along y): bottom on the left shoulder top, overhanging both ends")
    p.seed("bridging", Pose(t=(-h, h, 2)),
           [("f-f", beam_bottom, B.face((0, 0, 1), (h, 1, 2))), ("f-f", beam_bottom, B.face((0, 0, 1), (F(7, 2), 1, 2)))],
           "across the slot: bottom on both shoulder tops z = 2")
    p.seed("in the slot", Pose(QUARTER_Z, (2, -1, 1)),
           [("f-f", beam_bottom, B.face((0, 0, 1), (2, 1, 1))),
            ("f-f", A.face((0, 1, 0), (2, 1, h)), B.face((1, 0, 0), (1, 1, F(3, 2))))],
           "along the slot on its floor, its side y = 1 (turned to face -x) on the wall x = 1")

    # --- holes, pegs, chamfers -----------------------------------------------------------
    p = pair("cube_through_hole", "cube", "plate_with_hole", "block sliding through a square hole (genus-1 B)")
    A, B = p.a, p.b
    walls = [ff(A, (-1, 0, 0), (0, h, h), B, (1, 0, 0), (1, F(3, 2), h)),
             ff(A, (1, 0, 0), (1, h, h), B, (-1, 0, 0), (2, F(3, 2), h)),
             ff(A, (0, -1, 0), (h, 0, h), B, (0, 1, 0), (F(3, 2), 1, h)),
             ff(A, (0, 1, 0), (h, 1, h), B, (0, -1, 0), (F(3, 2), 2, h))]
    p.seed("on the plate", Pose(t=(h, h, 1)), [ff(A, (0, 0, -1), (h, h, 0), B, (0, 0, 1), (h, h, 1))],
           "bottom on the plate top, a quarter of it over the hole")
    p.seed("in the hole", Pose(t=(1, 1, h)), walls, "half way through the hole: its four sides on the four hole walls")
    rim = [("e-e-touch", A.edge(a0, a1), B.edge(b0, b1)) for a0, a1, b0, b1 in
           [((0, 0, 0), (1, 0, 0), (1, 1, 1), (2, 1, 1)), ((1, 0, 0), (1, 1, 0), (2, 1, 1), (2, 2, 1)),
            ((1, 1, 0), (0, 1, 0), (2, 2, 1), (1, 2, 1)), ((0, 1, 0), (0, 0, 0), (1, 2, 1), (1, 1, 1))]]
    p.seed("lid on the hole", Pose(t=(1, 1, 1)), rim,
           "exactly over the opening: the bottom edges lie along the four rim edges (faces meet in lines only)")

    p = pair("peg_in_hole", "peg", "plate_with_hole", "peg-in-hole, classic assembly benchmark (no chamfer, exact fit)")
    A, B = p.a, p.b
    walls = [ff(A, (-1, 0, 0), (0, h, 1), B, (1, 0, 0), (1, F(3, 2), h)),
             ff(A, (1, 0, 0), (1, h, 1), B, (-1, 0, 0), (2, F(3, 2), h)),
             ff(A, (0, -1, 0), (h, 0, 1), B, (0, 1, 0), (F(3, 2), 1, h)),
             ff(A, (0, 1, 0), (h, 1, 1), B, (0, -1, 0), (F(3, 2), 2, h))]
    p.seed("on the plate", Pose(t=(h, h, 1)), [ff(A, (0, 0, -1), (h, h, 0), B, (0, 0, 1), (h, h, 1))],
           "standing on the plate top beside the hole (a quarter of its bottom over the hole)")
    rim = [("e-e-touch", A.edge(a0, a1), B.edge(b0, b1)) for a0, a1, b0, b1 in
           [((0, 0, 0), (1, 0, 0), (1, 1, 1), (2, 1, 1)), ((1, 0, 0), (1, 1, 0), (2, 1, 1), (2, 2, 1)),
            ((1, 1, 0), (0, 1, 0), (2, 2, 1), (1, 2, 1)), ((0, 1, 0), (0, 0, 0), (1, 2, 1), (1, 1, 1))]]
    p.seed("at the mouth", Pose(t=(1, 1, 1)), rim, "bottom exactly over the opening: its edges along the rim edges")
    p.seed("inserted", Pose(t=(1, 1, -1)), walls, "through the hole: the four sides on the four walls")

    p = pair("thin_peg_in_pocket", "peg_thin", "pocket", "loose peg in a blind hole: floor, wall, corner")
    A, B = p.a, p.b
    floor = ff(A, (0, 0, -1), (q4, q4, 0), B, (0, 0, 1), (F(3, 2), F(3, 2), 1))
    wx = ff(A, (-1, 0, 0), (0, q4, 1), B, (1, 0, 0), (1, F(3, 2), F(3, 2)))
    wy = ff(A, (0, -1, 0), (q4, 0, 1), B, (0, 1, 0), (F(3, 2), 1, F(3, 2)))
    p.seed("on the floor", Pose(t=(F(5, 4), F(5, 4), 1)), [floor], "standing on the pocket floor z = 1, off the walls")
    p.seed("against a wall", Pose(t=(1, F(5, 4), 1)), [floor, wx], "on the floor against the wall x = 1")
    p.seed("in a corner", Pose(t=(1, 1, 1)), [floor, wx, wy], "on the floor in the pocket corner x = y = 1")

    C = F(3, 2)
    hole_walls_c = [((-1, 0, 0), (0, 1, 0)), ((1, 0, 0), (0, -1, 0))]
    p = pair("chamfered_peg_in_chamfered_hole", "peg_chamfered", "plate_chamfered_hole",
             "peg-in-hole with chamfers on both (assembly benchmark; 45-degree chamfers)")
    A, B = p.a, p.b
    cx = ff(A, (1, 0, -1), (F(3, 8), 0, F(1, 8)), B, (-1, 0, 1), (F(3, 4), 0, F(7, 4)))
    cy = ff(A, (0, 1, -1), (0, F(3, 8), F(1, 8)), B, (0, -1, 1), (0, F(3, 4), F(7, 4)))
    side_walls = [ff(A, (1, 0, 0), (h, 0, 1), B, (-1, 0, 0), (h, 0, 1)),
                  ff(A, (-1, 0, 0), (-h, 0, 1), B, (1, 0, 0), (-h, 0, 1)),
                  ff(A, (0, 1, 0), (0, h, 1), B, (0, -1, 0), (0, h, 1)),
                  ff(A, (0, -1, 0), (0, -h, 1), B, (0, 1, 0), (0, -h, 1))]
    p.seed("chamfer on chamfer", Pose(t=(q4, 0, C)), [cx],
           "1/4 off the axis in x and lowered until the peg's +x chamfer lies in the plane of the hole's +x chamfer")
    p.seed("two chamfers", Pose(t=(q4, q4, C)), [cx, cy], "1/4 off the axis in x and y: the +x and +y chamfers meet")
    p.seed("inserted", Pose(t=(0, 0, -h)), side_walls, "on the axis, through the narrow part: four sides on four walls")

    p = pair("peg_in_chamfered_hole", "peg_centered", "plate_chamfered_hole", "square peg entering a chamfered hole")
    A, B = p.a, p.b
    ex = ("e-f", A.edge((h, -h, 0), (h, h, 0)), B.face((-1, 0, 1), (F(3, 4), 0, F(7, 4))))
    ey = ("e-f", A.edge((-h, h, 0), (h, h, 0)), B.face((0, -1, 1), (0, F(3, 4), F(7, 4))))
    side_walls = [ff(A, (1, 0, 0), (h, 0, 1), B, (-1, 0, 0), (h, 0, 1)),
                  ff(A, (-1, 0, 0), (-h, 0, 1), B, (1, 0, 0), (-h, 0, 1)),
                  ff(A, (0, 1, 0), (0, h, 1), B, (0, -1, 0), (0, h, 1)),
                  ff(A, (0, -1, 0), (0, -h, 1), B, (0, 1, 0), (0, -h, 1))]
    p.seed("edge on the chamfer", Pose(t=(q4, 0, F(7, 4))), [ex],
           "1/4 off the axis in x: the bottom edge x = 1/2 rests on the +x chamfer at z = 7/4")
    p.seed("two edges on the chamfers", Pose(t=(q4, q4, F(7, 4))), [ex, ey],
           "1/4 off in x and y: the bottom edges x = 1/2 and y = 1/2 on the +x and +y chamfers")
    p.seed("inserted", Pose(t=(0, 0, -h)), side_walls, "through the narrow part: four sides on four walls")

    p = pair("chamfered_peg_in_hole", "peg_chamfered", "plate_with_hole", "chamfered peg entering a plain hole")
    A, B = p.a, p.b
    fx = ("f-e", A.face((-1, 0, -1), (-F(3, 8), 0, F(1, 8))), B.edge((1, 1, 1), (1, 2, 1)))
    fy = ("f-e", A.face((0, -1, -1), (0, -F(3, 8), F(1, 8))), B.edge((1, 1, 1), (2, 1, 1)))
    walls = [ff(A, (-1, 0, 0), (-h, 0, 1), B, (1, 0, 0), (1, F(3, 2), h)),
             ff(A, (1, 0, 0), (h, 0, 1), B, (-1, 0, 0), (2, F(3, 2), h)),
             ff(A, (0, -1, 0), (0, -h, 1), B, (0, 1, 0), (F(3, 2), 1, h)),
             ff(A, (0, 1, 0), (0, h, 1), B, (0, -1, 0), (F(3, 2), 2, h))]
    p.seed("chamfer on the rim", Pose(t=(F(11, 8), C, F(7, 8))), [fx],
           "axis 1/8 toward -x from the hole's centre, tip 1/8 below the top: the -x chamfer on the rim edge x = 1")
    p.seed("chamfers on two rims", Pose(t=(F(11, 8), F(11, 8), F(7, 8))), [fx, fy],
           "axis 1/8 toward -x and -y: the -x and -y chamfers on the rim edges x = 1 and y = 1")
    p.seed("inserted", Pose(t=(C, C, -1)), walls, "through the hole: four sides on four walls")

    p = pair("plate_over_post", "plate_with_hole", "post", "plate with a hole dropped over a post (A has the hole)")
    A, B = p.a, p.b
    walls = [ff(A, (1, 0, 0), (1, C, h), B, (-1, 0, 0), (-h, 0, 1)),
             ff(A, (-1, 0, 0), (2, C, h), B, (1, 0, 0), (h, 0, 1)),
             ff(A, (0, 1, 0), (C, 1, h), B, (0, -1, 0), (0, -h, 1)),
             ff(A, (0, -1, 0), (C, 2, h), B, (0, 1, 0), (0, h, 1))]
    bottom = A.face((0, 0, -1), (h, h, 0))
    p.seed("on the post top", Pose(t=(-F(3, 4), -C, 2)), [("f-f", bottom, B.face((0, 0, 1), (0, 0, 2)))],
           "bottom on the post top z = 2, the hole 1/4 over the post's edge")
    p.seed("around the post", Pose(t=(-C, -C, h)), walls, "the post through the hole, the plate 1/2 above the base")
    p.seed("seated", Pose(t=(-C, -C, 0)), walls + [("f-f", bottom, B.face((0, 0, 1), (1, 1, 0)))],
           "down on the base around the post: bottom on the base top, four hole walls on the post's sides")

    # --- wedges and slopes --------------------------------------------------------------
    incline = ((4, 0, 3), (F(3, 4), h, 1))
    p = pair("wedge_on_table", "wedge", "table", "wedge on a table (non-axis-aligned face; paper Fig. 3-like)")
    A, B = p.a, p.b
    top = B.face((0, 0, 1), (0, 0, 0))
    p.seed("on its base", Pose(), [ff(A, (0, 0, -1), (h, h, 0), B, (0, 0, 1), (0, 0, 0))], "base z = 0 on the table top")
    p.rest_seed("on its slope", rot_between((4, 0, 3), (0, 0, -5)), top, (0, 0, 0),
                "turned (exactly: the unit normal (4,0,3)/5 onto -z) to lie on its slanted face", ["f-f"])
    p.rest_seed("on its ridge", QUARTER_Y, top, (0, 0, 0),
                "a quarter turn about y puts the acute edge x = 3/2, z = 0 (base and slope) lowest", ["e-f"])

    p = pair("wedge_in_corner", "wedge", "corner", "wedge in a corner")
    A, B = p.a, p.b
    floor = ff(A, (0, 0, -1), (h, h, 0), B, (0, 0, 1), (1, 1, 0))
    wall_x = ff(A, (-1, 0, 0), (0, h, 1), B, (1, 0, 0), (0, 1, 1))
    wall_y = ff(A, (0, -1, 0), (q4, 0, h), B, (0, 1, 0), (1, 0, 1))
    p.seed("on the floor", Pose(t=(q4, h, 0)), [floor], "base on the floor z = 0")
    p.seed("floor and wall", Pose(t=(0, h, 0)), [floor, wall_x], "base on the floor, back x = 0 on the wall")
    p.seed("in the corner", Pose(), [floor, wall_x, wall_y], "base, back and triangular side on the three faces")

    p = pair("wedge_on_wedge", "wedge", "wedge", "two wedges sliding on their slopes (paper Fig. 3-like)")
    A, B = p.a, p.b
    slopes = ff(A, *incline, B, *incline)
    p.seed("slope on slope", Pose(HALF_Y, (C, h, 2)), [slopes],
           "A half-turned about y: its slope on B's slope, the two wedges form the box [0,3/2]x[0,2] (x,z)")
    p.seed("slid up the slope", Pose(HALF_Y, (F(6, 5), h, F(12, 5))), [slopes],
           "slid by (-3/10, 0, 2/5) (1/2 along the slope): slopes still coplanar, overlapping in part")

    p = pair("cube_on_ramp", "cube", "ramp", "block on an incline against a stop (3-4-5 slope)")
    A, B = p.a, p.b
    q = rot_between((0, 0, -5), (3, 0, -4))
    on_incline = ff(A, (0, 0, -1), (h, h, 0), B, (-3, 0, 4), (4, 0, 3))
    on_stop = ff(A, (-1, 0, 0), (0, h, h), B, (4, 0, 3), (F(-3, 5), 0, F(4, 5)))
    p.seed("on the incline", Pose(q, (4, -h, 3)), [on_incline],
           "turned about y to the slope (bottom normal onto (3,0,-4)/5), a corner at (4,-1/2,3) on the incline")
    p.seed("against the stop", Pose(q, (0, -h, 0)), [on_incline, on_stop],
           "slid down to the stop: bottom on the incline, face x = 0 on the stop (perpendicular to the incline)")
    p.seed("on the stop only", Pose(q, (F(-3, 10), -h, F(2, 5))), [on_stop],
           "lifted 1/2 off the incline along its normal: only the face x = 0 on the stop")

    # --- stars, many-sided prisms, diamonds and grooves --------------------------------
    p = pair("star_on_table", "star8", "table", "8-pointed star prism on a table (non-convex faces)")
    A, B = p.a, p.b
    top = B.face((0, 0, 1), (0, 0, 0))
    p.seed("flat", Pose(), [ff(A, (0, 0, -1), (0, 0, 0), B, (0, 0, 1), (0, 0, 0))], "star-shaped bottom on the table top")
    p.rest_seed("on a tip edge", QUARTER_Y, top, (0, 0, 0),
                "a quarter turn about y: the vertical edge at the tip (5/2,0) is lowest, lying along the table",
                ["e-f"])
    p.rest_seed("on two tips", (3, -1, 2, 0), top, (0, 0, 0),
                "turned about (-1,2,0): the tips (5/2,0,0) and (3/2,2,0), which maximize 2x + y, touch the table\n"
                "alone (the reflex vertex between them stays above): two v-f", ["v-f", "v-f"])

    p = pair("star_in_star_hole", "star8", "plate_star_hole", "star peg in a star hole: tight fit, 16 walls")
    A, B = p.a, p.b
    walls = []
    for i in range(16):
        p0, p1 = STAR8[i], STAR8[(i + 1) % 16]
        mid = ((p0[0] + p1[0]) / 2, (p0[1] + p1[1]) / 2, h)
        n = (p1[1] - p0[1], p0[0] - p1[0], 0)  # outward normal of the counter-clockwise profile
        walls.append(ff(A, n, mid, B, tuple(-c for c in n), (mid[0], mid[1], F(3, 4))))
    p.seed("on the plate", Pose(t=(1, 0, 1)), [ff(A, (0, 0, -1), (2, 0, 0), B, (0, 0, 1), (F(7, 2), 0, 1))],
           "on the plate top, 1 to the side of the hole (part of its bottom over the hole)")
    p.seed("inserted", Pose(t=(0, 0, h)), walls, "half way into the hole of the same profile: 16 sides on 16 walls")

    a_face = M["prism_968"].points[0][0]
    p = pair("prism968_on_table", "prism_968", "table", "generated stress shape: 968-sided prism (970 faces) on a table")
    A, B = p.a, p.b
    top = B.face((0, 0, 1), (0, 0, 0))
    p.seed("standing", Pose(), [ff(A, (0, 0, -1), (0, 0, 0), B, (0, 0, 1), (0, 0, 0))], "bottom (968-gon) on the table")
    p.rest_seed("lying on a side face", QUARTER_Y, top, (0, 0, 0),
                "a quarter turn about y puts the side face x = max lowest: it lies on the table", ["f-f"])
    p.rest_seed("on its rim", (3, 0, 1, 0), top, (0, 0, 0),
                "turned about y (cos 4/5): the bottom edge of the face x = max is lowest", ["e-f"])
    p.rest_seed("on a rim vertex", GENERIC, top, (0, 0, 0), "generic rational rotation: one lowest vertex", ["v-f"])

    p = pair("cube_on_prism968", "cube", "prism_968", "block on and against a many-sided prism (970 faces)")
    A, B = p.a, p.b
    p.seed("on the top", Pose(t=(-h, -h, 1)), [ff(A, (0, 0, -1), (h, h, 0), B, (0, 0, 1), (0, 0, 1))],
           "bottom on the prism's top face z = 1 (the 968-gon), inside it")
    p.seed("against a side", Pose(t=(a_face, -h, h)),
           [ff(A, (-1, 0, 0), (0, h, h), B, (1, 0, 0), (a_face, 0, h))],
           f"face x = 0 on the prism's side face x = {num(a_face)}, which is narrower than the cube")

    p = pair("diamonds_crossed", "diamond", "diamond", "convex pair: crossing edges, face on face, edge on face")
    A, B = p.a, p.b
    p.seed("ridges crossing", Pose(QUARTER_Y, (-1, 2, 1)),
           [("e-e-cross", A.edge((0, -1, 0), (0, -1, 2)), B.edge((0, 1, 0), (0, 1, 2)))],
           "A turned a quarter about y: its lowest ridge (along x at y = 1, z = 1) crosses B's top ridge")
    p.seed("face on face", Pose(t=(1, 1, 1)), [ff(A, (-1, -1, 0), (-h, -h, 1), B, (1, 1, 0), (h, h, 1))],
           "moved by (1,1,1): the faces x + y = -1 of A and x + y = 1 of B coincide in part")
    p.rest_seed("edge on a face", (2, 0, 0, 1), B.face((1, 1, 0), (h, h, 1)), (h, h, q4),
                "turned about z (cos 3/5): only A's vertical edge at (-1,0) reaches the plane x + y = 1", ["e-f"])

    p = pair("diamond_in_v_groove", "diamond", "v_groove", "square bar flush in a 90-degree V-groove")
    A, B = p.a, p.b
    right = ff(A, (1, -1, 0), (h, -h, 1), B, (-1, 1, 0), (1, 1, 1))
    left = ff(A, (-1, -1, 0), (-h, -h, 1), B, (1, 1, 0), (-1, 1, 1))
    p.seed("on one side", Pose(t=(h, C, 0)), [right], "slid 1/2 up the right side y = x: only that side touches")
    p.seed("flush", Pose(t=(0, 1, 0)), [right, left], "its two lower faces on the two groove sides")

    # --- stepped bodies, channels, T-slots -----------------------------------------------
    p = pair("pyramid_on_table", "pyramid_3", "table", "stepped pyramid (3 layers) on a table")
    A, B = p.a, p.b
    top = B.face((0, 0, 1), (0, 0, 0))
    p.seed("on its base", Pose(), [ff(A, (0, 0, -1), (0, 0, 0), B, (0, 0, 1), (0, 0, 0))], "base on the table top")
    p.rest_seed("tipped onto its steps", rot_between((3, 0, 4), (0, 0, -5)), top, (0, 0, 0),
                "turned so that (3,0,4)/5 points down: the three outer tread edges on the +x side, on the plane\n"
                "3x + 4z = 12, rest on the table together", ["e-f", "e-f", "e-f"])
    p.rest_seed("upside down", HALF_X, top, (0, 0, 0), "a half turn about x: its top face on the table", ["f-f"])

    p = pair("cube_on_pyramid", "cube", "pyramid_3", "block on the steps of a stepped pyramid")
    A, B = p.a, p.b
    p.seed("on the top", Pose(t=(-h, -h, F(9, 4))), [ff(A, (0, 0, -1), (h, h, 0), B, (0, 0, 1), (0, 0, F(9, 4)))],
           "on the top face z = 9/4")
    p.seed("on a step", Pose(t=(2, -h, F(3, 4))),
           [ff(A, (0, 0, -1), (h, h, 0), B, (0, 0, 1), (F(5, 2), 0, F(3, 4))),
            ff(A, (-1, 0, 0), (0, h, h), B, (1, 0, 0), (2, 0, 1))],
           "on the lowest tread z = 3/4 against the riser x = 2")

    p = pair("big_pyramid_on_table", "pyramid_200", "table_big", "generated stress shape: stepped pyramid of 200 layers (1001 faces)")
    A, B = p.a, p.b
    top = B.face((0, 0, 1), (0, 0, 0))
    p.seed("on its base", Pose(), [ff(A, (0, 0, -1), (0, 0, 0), B, (0, 0, 1), (0, 0, 0))], "base on the table top")
    p.rest_seed("tipped onto its steps", rot_between((3, 0, 4), (0, 0, -5)), top, (0, 0, 0),
                "turned so that (3,0,4)/5 points down: the 200 outer tread edges on the +x side rest on the table",
                ["e-f"] * 200)

    p = pair("stairs_mated", "stairs_top", "stairs", "two staircases mating (stepped bodies)")
    A, B = p.a, p.b
    treads = [ff(A, (0, 0, -1), (k + h, h, k + 1), B, (0, 0, 1), (k + h, 1, k + 1)) for k in range(3)]
    risers = [ff(A, (1, 0, 0), (k, h, k + h), B, (-1, 0, 0), (k, 1, k + h)) for k in (1, 2)]
    p.seed("on the top step", Pose(t=(F(5, 2), h, 2)),
           [ff(A, (0, 0, -1), (h, h, 1), B, (0, 0, 1), (F(11, 4), 1, 3))],
           "moved by (5/2,1/2,2): A's lowest tread on B's top tread z = 3 (overlap [5/2,3] in x)")
    p.seed("risers only", Pose(t=(0, h, h)), risers, "1/2 above the mated pose: the risers x = 1, 2 touch, treads apart")
    p.seed("treads only", Pose(t=(-h, h, 0)), treads, "1/2 toward -x from the mated pose: the three treads touch")
    p.seed("mated", Pose(t=(0, h, 0)), treads + risers, "the complement fills the stairs: three treads and two risers")

    p = pair("u_channel_over_rail", "u_channel", "rail", "U channel sliding on a rail (inverted T)")
    A, B = p.a, p.b
    legs = [ff(A, (0, 0, -1), (h, h, 0), B, (0, 0, 1), (-h, h, 0)),
            ff(A, (0, 0, -1), (F(5, 2), h, 0), B, (0, 0, 1), (F(7, 2), h, 0))]
    sides = [ff(A, (1, 0, 0), (1, h, h), B, (-1, 0, 0), (1, h, h)),
             ff(A, (-1, 0, 0), (2, h, h), B, (1, 0, 0), (2, h, h))]
    ceiling = ff(A, (0, 0, -1), (C, h, 1), B, (0, 0, 1), (C, h, 1))
    p.seed("on the rail", Pose(t=(C, h, 1)), [ff(A, (0, 0, -1), (h, h, 0), B, (0, 0, 1), (C, h, 1))],
           "moved by (3/2,1/2,1): its left leg on the rail top")
    p.seed("on the rail's sides", Pose(t=(0, h, h)), sides, "over the rail, 1/2 up: the channel walls on the rail's sides")
    p.seed("seated", Pose(t=(0, h, 0)), legs + sides + [ceiling], "down on the base: legs, channel ceiling and walls")

    p = pair("t_in_t_slot", "t_piece", "t_slot", "T-bolt in a T-slot")
    A, B = p.a, p.b
    floor = ff(A, (0, 0, -1), (C, h, 0), B, (0, 0, 1), (2, 1, 0))
    wall = ff(A, (-1, 0, 0), (0, h, h), B, (1, 0, 0), (0, 1, 1))
    p.seed("on the floor", Pose(t=(h, h, 0)), [floor], "head on the channel floor, off the walls")
    stem_wall = ff(A, (-1, 0, 0), (1, h, 2), B, (1, 0, 0), (1, 1, 3))
    ceilings = [ff(A, (0, 0, 1), (h, h, 1), B, (0, 0, -1), (h, 1, 2)),
                ff(A, (0, 0, 1), (F(5, 2), h, 1), B, (0, 0, -1), (F(7, 2), 1, 2))]
    p.seed("under the lip", Pose(t=(h, h, 1)), ceilings,
           "pulled up, centred: the head's top faces under both ceiling faces z = 2, the stem free in the neck")
    p.seed("pushed to the side", Pose(t=(0, h, 0)), [floor, wall, stem_wall],
           "head on the floor and against the wall x = 0, which puts the stem on the neck wall x = 1")
    p.seed("clamped in the corner", Pose(t=(0, h, 1)),
           [wall, stem_wall, ceilings[0],
            ("e-e-touch", A.edge((3, 0, 1), (3, 1, 1)), B.edge((3, 0, 2), (3, 2, 2)))],
           "pulled up against the left ceiling and both walls; the head's top right edge x = 3, z = 2 lies\n"
           "along the lip edge x = 3, z = 2 of the neck (the faces on either side meet in that line only)")

    # --- combs (about 100 and 1000 faces) ----------------------------------------------
    p = pair("cube_in_comb", "cube", "comb", "block between two teeth of a 1000-face comb (benchmark body)")
    A, B = p.a, p.b
    g = 201  # the gap between teeth 100 and 101
    w0 = ff(A, (-1, 0, 0), (0, h, h), B, (1, 0, 0), (g, h, 2))
    w1 = ff(A, (1, 0, 0), (1, h, h), B, (-1, 0, 0), (g + 1, h, 2))
    p.seed("on a tooth", Pose(t=(g - h, h, 3)), [ff(A, (0, 0, -1), (h, h, 0), B, (0, 0, 1), (g - h, h, 3))],
           "bottom on the top of tooth 100 (x in [200,201]), overhanging the gap")
    p.seed("between teeth", Pose(t=(g, h, C)), [w0, w1], "in the gap x in [201,202], 1/2 above its floor: both tooth sides")
    p.seed("in the gap", Pose(t=(g, h, 1)), [w0, w1, ff(A, (0, 0, -1), (h, h, 0), B, (0, 0, 1), (g + h, h, 1))],
           "down in the gap: both tooth sides and the floor z = 1")

    p = pair("combs_interlocked", "comb_25", "comb_25", "two 102-face combs: teeth on teeth, and interlocked")
    A, B = p.a, p.b

    def bar_on_teeth(first):
        return [ff(A, (0, 0, -1), (h, h, 0), B, (0, 0, 1), (2 * i + h, h, 3)) for i in range(first, 25)]

    p.seed("on one tooth", Pose(t=(F(95, 2), h, 3)), bar_on_teeth(24),
           "A's bar bottom on the top of B's last tooth only (A starts at x = 47.5)")
    p.seed("on two teeth", Pose(t=(F(91, 2), h, 3)), bar_on_teeth(23), "A's bar bottom on B's last two teeth")
    p.seed("on three teeth", Pose(t=(F(87, 2), h, 3)), bar_on_teeth(22), "A's bar bottom on B's last three teeth")
    inter = []
    for i in range(25):  # A's tooth i (x in [2i+1, 2i+2] after the motion)
        if i < 24:
            inter.append(ff(A, (0, 0, 1), (2 * i + h, h, 3), B, (0, 0, 1), (2 * i + C, h, 1)))   # on B's gap floor
            inter.append(ff(A, (0, 0, 1), (2 * i + C, h, 1), B, (0, 0, 1), (2 * i + 2 + h, h, 3)))  # bar on tooth
            inter.append(ff(A, (1, 0, 0), (2 * i + 1, h, 2), B, (-1, 0, 0), (2 * i + 2, h, 2)))  # right side
        inter.append(ff(A, (-1, 0, 0), (2 * i, h, 2), B, (1, 0, 0), (2 * i + 1, h, 2)))  # left side
    p.seed("interlocked", Pose(HALF_X, (1, 1, 4)), inter,
           "A half-turned about x and moved by (1,1,4): every tooth of each comb in a gap of the other")
    return out


# ----------------------------------------------------------------------------- main

def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(here, ".."),
                    help="directory that receives models/ and manifest.json (default: datasets/)")
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args()
    models_dir = os.path.join(args.out, "models")
    meshes = {}
    for name, (comment, points, faces, volume) in make_models.write_models(models_dir, not args.quiet).items():
        meshes[name] = Mesh(name, points, faces, volume, comment)
    for name, m in new_models().items():
        if name in meshes:
            raise SystemExit(f"model {name} defined twice")
        write_off(os.path.join(models_dir, name + ".off"), m)
        meshes[name] = m
        if not args.quiet:
            print(f"{name}.off: {len(m.points)} vertices, {len(m.faces)} input faces, {m.face_count} merged faces")
    ps = pairs(meshes)
    names = [p.name for p in ps]
    if len(set(names)) != len(names):
        raise SystemExit("pair names are not unique")
    used = sorted({p.a.name for p in ps} | {p.b.name for p in ps})
    manifest = {
        "format": "cstate-datasets/1",
        "generator": "datasets/tools/make_datasets.py",
        "pose_format": "q=W,X,Y,Z t=X,Y,Z (A's file coordinates to B's: x -> R(q) x + t)",
        "models": {n: {"file": f"models/{n}.off", "faces": meshes[n].face_count,
                       "vertices": len(meshes[n].corner_points), "edges": len(meshes[n].edge_list),
                       "convex": meshes[n].concave_edges == 0, "shape": meshes[n].comment.replace("\n", " ")}
                   for n in sorted(meshes)},
        "pairs": [{"name": p.name, "a": f"models/{p.a.name}.off", "b": f"models/{p.b.name}.off",
                   "source": p.source, "seeds": p.seeds} for p in ps],
    }
    unused = sorted(set(meshes) - set(used))
    with open(os.path.join(args.out, "manifest.json"), "w") as out:
        json.dump(manifest, out, indent=1, ensure_ascii=False)
        out.write("\n")
    if not args.quiet:
        print(f"manifest.json: {len(ps)} pairs, {sum(len(p.seeds) for p in ps)} seeds; "
              f"models in no pair: {', '.join(unused) or 'none'}")


if __name__ == "__main__":
    main()

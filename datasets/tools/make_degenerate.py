#!/usr/bin/env python3
"""Writes the degenerate scenes of cstate: small exact models (datasets/degenerate/*.off) and
the manifest of scenes (datasets/degenerate/manifest.json). Python 3 standard library only.

    python3 datasets/tools/make_degenerate.py [--out DIR] [--quiet]   (default DIR: datasets/degenerate)

Each scene is a pair of models (A moving, B fixed), an exact pose of A and the answer that
`cstate detect A B --pose POSE` must give: `separated`, `penetrating`, or `contact` with its
CF, and a one-line "why" that derives it from the construction. The scenes cover the cases
where inexact code breaks: coincident features (vertex on vertex, edge along edge, face on
face with shared boundary edges), collinear and coplanar features (several faces and input
vertices on one plane, edges on one line), symmetric objects (cubes on cubes, a 12-gon prism
on its twin), tight fits (a box filling a slot, a peg the hole's width), near misses at exact
distances 10^-k (k = 3, 6, 9, 12, 20; written as exact decimals) and decimal coordinates that
are not binary fractions (0.1, 0.3, 0.3333333333333333 next to 1/3).

The meshes are checked and their element ids derived by make_datasets.py's code (closed,
manifold, planar, outward, volume of the construction; cstate's numbering). Every contact
scene names its principal contacts geometrically; the generator turns them into ids and
checks the equalities of each contact type (make_datasets.check_pc). Separated and
penetrating scenes carry their signed gap along a named direction (computed exactly here).
tests/stress/test_stress.cpp checks every scene against cstate and runs detect, relax,
certify and grow_gcr on it, also under random rational rigid motions of the whole scene.
"""

import argparse
import json
import os
import sys
from fractions import Fraction as F

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_datasets as md  # noqa: E402  (mesh checks, element ids, poses, PC checks)

# ----------------------------------------------------------------------------- numbers

DECIMAL = set()  # id() of meshes whose coordinates are written as decimals


def decimal_text(x):
    """x as an exact finite decimal when its denominator divides a power of 10 (0.1, 1.000001),
    else as p/q; integers as integers."""
    x = F(x)
    d = x.denominator
    for p in (2, 5):
        while d % p == 0:
            d //= p
    if d != 1 or x.denominator == 1:
        return md.num(x)
    k = 0
    while (x * 10 ** k).denominator != 1:
        k += 1
    s = str(abs(x.numerator) * 10 ** k // x.denominator).rjust(k + 1, "0")
    return ("-" if x < 0 else "") + s[:-k] + "." + s[-k:]


def exp10(k):
    return F(1, 10 ** k)


def pose_text(pose, decimal=False):
    fmt = decimal_text if decimal else md.num
    return f"q={','.join(str(c) for c in pose.q)} t={','.join(fmt(c) for c in pose.t)}"


def write_off(path, m, decimal):
    md.write_off(path, m, "make_degenerate.py", decimal_text if decimal else md.num)


# ----------------------------------------------------------------------------- models

def box(name, lo, hi, comment, decimal=False):
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    m = md.prism(name, [(x0, y0), (x1, y0), (x1, y1), (x0, y1)], z0, z1, comment, convex=True)
    if decimal:
        DECIMAL.add(name)
    return m


def pyramid():
    """Apex-down square pyramid |x|, |y| <= z, z in [0,1]: apex (0,0,0), base at z = 1."""
    pts = [(0, 0, 0), (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]
    faces = [[1, 2, 3, 4], [0, 2, 1], [0, 3, 2], [0, 4, 3], [0, 1, 4]]
    return md.Mesh("pyramid", pts, faces, F(4, 3),
                   "apex-down square pyramid |x|,|y| <= z, z in [0,1]: apex (0,0,0), base square (+-1,+-1,1)",
                   convex=True)


def models():
    M = {}

    def put(m):
        M[m.name] = m

    put(box("cube", (0, 0, 0), (1, 1, 1), "unit cube [0,1]^3"))
    put(box("slab", (-1, -1, -1), (4, 3, 0), "slab [-1,4]x[-1,3]x[-1,0], top face z = 0"))
    put(pyramid())
    put(md.prism("roof", md.xz([(-1, 0), (1, 0), (0, 1)]), 0, 2,
                 "roof: triangle (x,z) (-1,0),(1,0),(0,1) extruded along y in [0,2]; ridge x = 0, z = 1",
                 "zx", convex=True))
    put(md.grid_mesh("bar2", "bar [0,2]x[0,1]x[0,1] of two unit cells: its input vertices at x = 1 lie\n"
                             "inside merged faces and straight edges (not elements)",
                     [0, 1, 2], [0, 1], [0, 1], lambda i, j, k: True))
    put(md.grid_mesh("u_block", "U block [0,3]x[0,1]x[0,2] minus the channel [1,2]x[0,1]x[1,2] (open at z = 2)",
                     [0, 1, 2, 3], [0, 1], [0, 1, 2], lambda i, j, k: not (i == 1 and k == 1)))
    twelve = md.lattice_circle(5)  # (5,0),(4,3),(3,4),(0,5),...: 12 points, a regular-ish 12-gon
    put(md.prism("gon12", twelve, 0, 2, "12-gon prism, z in [0,2]: the 12 integer points of the circle of\n"
                                        "radius 5 ((5,0),(4,3),(3,4),(0,5),...); its quarter turns about z map it onto itself",
                 convex=True))
    put(md.grid_mesh("slot", "U block [0,4]x[0,2]x[0,2] minus the slot [1,3]x[0,2]x[1,2]: 2 wide, 1 deep",
                     [0, 1, 3, 4], [0, 2], [0, 1, 2], lambda i, j, k: not (i == 1 and k == 1)))
    put(box("box2", (0, 0, 0), (2, 2, 1), "box [0,2]x[0,2]x[0,1]: the width of slot.off's slot"))
    put(box("box2_narrow", (0, 0, 0), (2 - exp10(9), 2, 1),
            "box [0,1.999999999]x[0,2]x[0,1]: 10^-9 narrower than the slot (decimals)", decimal=True))
    put(box("box2_wide", (0, 0, 0), (2 + exp10(9), 2, 1),
            "box [0,2.000000001]x[0,2]x[0,1]: 10^-9 wider than the slot (decimals)", decimal=True))
    put(md.grid_mesh("plate_hole", "plate [0,3]x[0,3]x[0,1] with the square hole [1,2]x[1,2] through it",
                     [0, 1, 2, 3], [0, 1, 2, 3], [0, 1], lambda i, j, k: not (i == 1 and j == 1)))
    put(box("peg", (0, 0, 0), (1, 1, 2), "square peg [0,1]x[0,1]x[0,2]: the hole's width exactly"))
    put(box("peg_thin", (exp10(12), exp10(12), 0), (1 - exp10(12), 1 - exp10(12), 2),
            "square peg [10^-12, 1 - 10^-12]^2 x [0,2] (decimals): 10^-12 clearance on every side in the hole",
            decimal=True))
    put(box("dec_box", (0, 0, F(1, 10)), (1, 1, F(3, 10)), "box [0,1]x[0,1]x[0.1,0.3] (decimals)", decimal=True))
    put(box("dec_base", (0, 0, 0), (1, 1, F(3, 10)), "box [0,1]x[0,1]x[0,0.3] (decimals)", decimal=True))
    put(md.prism("dec_wedge", md.xz([(0, 0), (F(3, 10), 0), (0, F(1, 10))]), 0, F(7, 10),
                 "wedge: triangle (x,z) (0,0),(0.3,0),(0,0.1) extruded along y in [0,0.7] (decimals); its\n"
                 "slanted face x + 3z = 0.3 (normal (1,0,3))", "zx", convex=True))
    DECIMAL.add("dec_wedge")
    put(box("third_base", (0, 0, -1), (1, 1, F(1, 3)), "box [0,1]x[0,1]x[-1,1/3] (top face z = 1/3, a fraction)"))
    return M


# ----------------------------------------------------------------------------- scenes

I = (1, 0, 0, 0)
HALF_X = (0, 1, 0, 0)     # (x,y,z) -> (x,-y,-z)
HALF_Y = (0, 0, 1, 0)     # (x,y,z) -> (-x,y,-z)
HALF_Z = (0, 0, 0, 1)     # (x,y,z) -> (-x,-y,z)
QUARTER_Z = (1, 0, 0, 1)  # (x,y,z) -> (-y,x,z)


def check_pc(a, b, pose, pc):
    """make_datasets.check_pc, plus the point contacts it does not cover: v-v (the placed vertex
    is B's vertex) and v-e (the placed vertex strictly inside B's edge)."""
    typ, ra, rb = pc
    if typ not in ("v-v", "v-e"):
        return md.check_pc(a, b, pose, pc)
    p = pose.apply(a.geometry(ra))
    if typ == "v-v":
        ok = ra[0] == "v" and rb[0] == "v" and p == b.geometry(rb)
    else:
        p0, p1 = b.geometry(rb)
        d, w = md.sub(p1, p0), md.sub(p, p0)
        s = md.dot(w, d) / md.dot(d, d)
        ok = ra[0] == "v" and rb[0] == "e" and md.parallel(w, d) and 0 < s < 1
    if not ok:
        raise SystemExit(f"{a.name}/{b.name} at {pose_text(pose)}: {typ}{ra}{rb} does not hold")


class Scenes:
    def __init__(self, M):
        self.M, self.out = M, []

    def add(self, name, category, a, b, pose, status, pcs, why, decimal_pose=False):
        A, B = self.M[a], self.M[b]
        for pc in pcs:
            check_pc(A, B, pose, pc)
        if (status == "contact") != bool(pcs):
            raise SystemExit(f"{name}: status {status} with {len(pcs)} PCs")
        self.out.append({"name": name, "category": category, "a": f"{a}.off", "b": f"{b}.off",
                         "pose": pose_text(pose, decimal_pose), "status": status, "cf": md.cf_text(pcs),
                         "pcs": len(set(pcs)), "why": " ".join(why.split())})

    def gap(self, name, category, a, b, pose, normal, lo_a, hi_b, why, decimal_pose=True):
        """A separated or penetrating scene: along `normal`, A's lowest point (min over A's placed
        corners) minus B's highest (max over B's corners), checked against the stated gap.
        The construction puts the bodies on the two sides of that plane (or across it)."""
        A, B = self.M[a], self.M[b]
        n = normal
        low = min(md.dot(n, pose.apply(p)) for p in A.corner_points) if lo_a is None else lo_a
        high = max(md.dot(n, p) for p in B.corner_points) if hi_b is None else hi_b
        g = low - high
        status = "separated" if g > 0 else "penetrating"
        self.add(name, category, a, b, pose, status, [], f"{why} (gap {md.num(g)} along {n})", decimal_pose)
        return g


def f(m, n, p):
    return m.face(n, p)


def v(m, p):
    return m.vertex(p)


def e(m, p, q):
    return m.edge(p, q)


def scenes(M):
    S = Scenes(M)
    h = F(1, 2)
    cube = M["cube"]
    top = f(cube, (0, 0, 1), (h, h, 1))
    bottom = f(cube, (0, 0, -1), (h, h, 0))

    # --- coincident features -------------------------------------------------------------
    S.add("cubes_vertex_on_vertex", "coincident", "cube", "cube", md.Pose(I, (1, 1, 1)), "contact",
          [("v-v", v(cube, (0, 0, 0)), v(cube, (1, 1, 1)))],
          "A = [1,2]^3 meets B = [0,1]^3 only in the point (1,1,1): A's corner (0,0,0) on B's corner (1,1,1)")
    S.add("cubes_edge_on_edge", "coincident", "cube", "cube", md.Pose(I, (1, 1, 0)), "contact",
          [("e-e-touch", e(cube, (0, 0, 0), (0, 0, 1)), e(cube, (1, 1, 0), (1, 1, 1)))],
          "A = [1,2]x[1,2]x[0,1] meets B in the segment x = y = 1, z in [0,1]: A's edge x = y = 0 and B's edge "
          "x = y = 1 coincide end to end (their end vertices coincide too, dominated)")
    S.add("cubes_edge_on_edge_half", "coincident", "cube", "cube", md.Pose(I, (1, 1, h)), "contact",
          [("e-e-touch", e(cube, (0, 0, 0), (0, 0, 1)), e(cube, (1, 1, 0), (1, 1, 1)))],
          "A = [1,2]x[1,2]x[1/2,3/2]: the two vertical edges on x = y = 1 overlap in z in [1/2,1]; A's vertex "
          "(1,1,1/2) in B's open edge and B's vertex (1,1,1) in A's are dominated by the e-e-touch")
    S.add("cubes_face_on_face", "coincident", "cube", "cube", md.Pose(I, (0, 0, 1)), "contact",
          [("f-f", bottom, top)],
          "A = [0,1]^2x[1,2] on B's top: the two unit squares coincide, with all four boundary edges and corners "
          "(dominated by the f-f)")
    S.add("cubes_face_on_face_shifted", "coincident", "cube", "cube", md.Pose(I, (h, 0, 1)), "contact",
          [("f-f", bottom, top)],
          "A = [1/2,3/2]x[0,1]x[1,2]: the squares overlap in [1/2,1]x[0,1]; the edges y = 0 and y = 1 of both "
          "lie on one line and overlap (dominated)")
    S.add("cubes_side_by_side", "coincident", "cube", "cube", md.Pose(I, (1, h, h)), "contact",
          [("f-f", f(cube, (-1, 0, 0), (0, h, h)), f(cube, (1, 0, 0), (1, h, h)))],
          "A = [1,2]x[1/2,3/2]x[1/2,3/2]: faces x = 1 (A's x = 0, B's x = 1) overlap in the square [1/2,1]^2; "
          "a corner of each on the other's face boundary")
    pyr = M["pyramid"]
    apex = v(pyr, (0, 0, 0))
    S.add("apex_on_edge", "coincident", "pyramid", "cube", md.Pose(I, (1, h, 1)), "contact",
          [("v-e", apex, e(cube, (1, 0, 1), (1, 1, 1)))],
          "the apex-down pyramid lies in z >= 1 with z = 1 only at its apex, put at (1,1/2,1), interior to B's "
          "top edge x = z = 1")
    S.add("apex_on_vertex", "coincident", "pyramid", "cube", md.Pose(I, (1, 1, 1)), "contact",
          [("v-v", apex, v(cube, (1, 1, 1)))], "the pyramid's apex on B's corner (1,1,1); the rest is above z = 1")
    S.add("apex_on_face", "coincident", "pyramid", "cube", md.Pose(I, (h, h, 1)), "contact",
          [("v-f", apex, top)], "the pyramid's apex at (1/2,1/2,1), inside B's top face; the rest above z = 1")
    roof = M["roof"]
    q_cross = md.quat_mul(QUARTER_Z, HALF_X)  # ridge upside down, then along x
    cross_pose = md.Pose(q_cross, (-1, 1, 2))
    S.add("ridges_crossing", "coincident", "roof", "roof", cross_pose, "contact",
          [("e-e-cross", e(roof, (0, 0, 1), (0, 2, 1)), e(roof, (0, 0, 1), (0, 2, 1)))],
          "A upside down (half turn about x) and turned a quarter about z: its ridge runs from (-1,1,1) to (1,1,1) "
          "below the rest of A, crossing B's ridge (0,y,1) at (0,1,1), interior to both")

    # --- collinear and coplanar features --------------------------------------------------
    u = M["u_block"]
    slab = M["slab"]
    slab_top = f(slab, (0, 0, 1), (0, 0, 0))
    S.add("u_arms_on_slab", "coplanar", "u_block", "slab", md.Pose(HALF_X, (0, 1, 2)), "contact",
          [("f-f", f(u, (0, 0, 1), (h, h, 2)), slab_top), ("f-f", f(u, (0, 0, 1), (2 + h, h, 2)), slab_top)],
          "the U upside down (half turn about x) on the slab: its two arm ends (z = 2 in the file) lie on the slab "
          "top; their edges along x lie on two lines; the channel ceiling is 1 above")
    bar = M["bar2"]
    S.add("bar_on_cube", "coplanar", "bar2", "cube", md.Pose(I, (0, 0, 1)), "contact",
          [("f-f", f(bar, (0, 0, -1), (h, h, 0)), top)],
          "the bar [0,2]x[0,1] on B's top: its bottom overlaps B's top square; its input vertex (1,0,0) lands on "
          "B's corner (1,0,1) but is not an element (inside a straight edge)")
    S.add("cube_on_bar_seam", "coplanar", "cube", "bar2", md.Pose(I, (h, 0, 1)), "contact",
          [("f-f", bottom, f(bar, (0, 0, 1), (h, h, 1)))],
          "the cube at [1/2,3/2]x[0,1] on the bar's top (one merged face of two input quads): it straddles the "
          "seam x = 1, where the bar's input vertices are not elements")

    # --- symmetric objects -----------------------------------------------------------------
    S.add("cube_on_cube_quarter_turn", "symmetric", "cube", "cube", md.Pose(QUARTER_Z, (1, 0, 1)), "contact",
          [("f-f", bottom, top)],
          "a quarter turn about z maps [0,1]^2 onto [-1,0]x[0,1]; moved by (1,0,1) A is [0,1]^2x[1,2] again: the "
          "same face on face, by a symmetry of the cube")
    g12 = M["gon12"]
    g_top = f(g12, (0, 0, 1), (0, 0, 2))
    g_bottom = f(g12, (0, 0, -1), (0, 0, 0))
    S.add("gon12_on_twin", "symmetric", "gon12", "gon12", md.Pose(I, (0, 0, 2)), "contact",
          [("f-f", g_bottom, g_top)], "the 12-gon prism stacked on its twin: bottom on top, every edge and corner coincide")
    S.add("gon12_on_twin_turned", "symmetric", "gon12", "gon12", md.Pose(QUARTER_Z, (0, 0, 2)), "contact",
          [("f-f", g_bottom, g_top)],
          "the same turned a quarter about z (a symmetry of the 12-gon): the faces coincide again, each corner on "
          "another one")
    side_a = f(g12, (-3, -1, 0), (-5, 0, 1))
    side_b = f(g12, (3, 1, 0), (5, 0, 1))
    S.add("gon12_side_to_side", "symmetric", "gon12", "gon12", md.Pose(I, (9, 3, 0)), "contact",
          [("f-f", side_a, side_b)],
          "A moved by (9,3,0): its side face (-5,0)-(-4,-3) (normal (-3,-1,0); the 12-gon is point-symmetric) lands "
          "on B's side (4,3)-(5,0) (normal (3,1,0)); the prisms lie on the two sides of that plane, edges and "
          "corners coincide")

    # --- tight fits -----------------------------------------------------------------------
    slot = M["slot"]
    floor = f(slot, (0, 0, 1), (2, 1, 1))
    wall1 = f(slot, (1, 0, 0), (1, 1, h + 1))
    wall3 = f(slot, (-1, 0, 0), (3, 1, h + 1))
    b2 = M["box2"]
    S.add("box_fills_slot", "tight", "box2", "slot", md.Pose(I, (1, 0, 1)), "contact",
          [("f-f", f(b2, (0, 0, -1), (1, 1, 0)), floor), ("f-f", f(b2, (-1, 0, 0), (0, 1, h)), wall1),
           ("f-f", f(b2, (1, 0, 0), (2, 1, h)), wall3)],
          "the 2-wide box at [1,3]x[0,2]x[1,2] fills the slot exactly: floor z = 1 and both walls x = 1, x = 3; "
          "its top is flush with the shoulders z = 2 (same normal: no contact)")
    bn = M["box2_narrow"]
    S.add("box_narrow_in_slot", "tight", "box2_narrow", "slot", md.Pose(I, (1, 0, 1)), "contact",
          [("f-f", f(bn, (0, 0, -1), (1, 1, 0)), floor), ("f-f", f(bn, (-1, 0, 0), (0, 1, h)), wall1)],
          "the box 10^-9 narrower at the same pose: on the floor and against the wall x = 1; 10^-9 from the wall "
          "x = 3 (a near miss inside a contact)")
    S.gap("box_wide_in_slot", "tight", "box2_wide", "slot", md.Pose(I, (1, 0, 1)), (-1, 0, 0),
          -(1 + 2 + exp10(9)), -3,
          "the box 10^-9 wider at the same pose reaches x = 3.000000001 past the wall x = 3: penetrating",
          decimal_pose=False)
    plate = M["plate_hole"]
    peg = M["peg"]
    S.add("peg_fills_hole", "tight", "peg", "plate_hole", md.Pose(I, (1, 1, -h)), "contact",
          [("f-f", f(peg, (-1, 0, 0), (0, h, 1)), f(plate, (1, 0, 0), (1, F(3, 2), h))),
           ("f-f", f(peg, (1, 0, 0), (1, h, 1)), f(plate, (-1, 0, 0), (2, F(3, 2), h))),
           ("f-f", f(peg, (0, -1, 0), (h, 0, 1)), f(plate, (0, 1, 0), (F(3, 2), 1, h))),
           ("f-f", f(peg, (0, 1, 0), (h, 1, 1)), f(plate, (0, -1, 0), (F(3, 2), 2, h)))],
          "the unit peg at [1,2]^2x[-1/2,3/2] through the unit hole of the plate (z in [0,1]): its four sides on "
          "the four walls, which they contain")
    S.gap("peg_thin_in_hole", "near_miss", "peg_thin", "plate_hole", md.Pose(I, (1, 1, -h)), (1, 0, 0),
          1 + exp10(12), 1,
          "the peg 2*10^-12 narrower at the same pose: 10^-12 from each of the four walls, touching nothing",
          decimal_pose=False)

    # --- near misses at 10^-k ---------------------------------------------------------------
    d = exp10(3)
    S.gap("near_vertex_vertex_1e-3", "near_miss", "cube", "cube", md.Pose(I, (1, 1, 1 + d)), (0, 0, 1), None, None,
          "A = [1,2]^2x[1.001,2.001]: corner above corner, 10^-3 apart along z")
    d = exp10(6)
    S.gap("near_edge_edge_1e-6", "near_miss", "cube", "cube", md.Pose(I, (1 + d, 1, 0)), (1, 0, 0), None, None,
          "A = [1.000001,2.000001]x[1,2]x[0,1]: the vertical edges x = y = 1 parallel, 10^-6 apart along x")
    d = exp10(9)
    S.gap("near_face_face_1e-9", "near_miss", "cube", "cube", md.Pose(I, (0, 0, 1 + d)), (0, 0, 1), None, None,
          "A = [0,1]^2x[1.000000001,2.000000001]: face above the coincident face, 10^-9 apart")
    d = exp10(12)
    S.gap("near_apex_face_1e-12", "near_miss", "pyramid", "cube", md.Pose(I, (h, h, 1 + d)), (0, 0, 1), None, None,
          "the pyramid's apex 10^-12 above the middle of B's top face")
    d = exp10(20)
    S.gap("near_ridges_1e-20", "near_miss", "roof", "roof", md.Pose(q_cross, (-1, 1, 2 + d)), (0, 0, 1),
          None, None, "the crossing ridges of ridges_crossing, A lifted by 10^-20")
    S.gap("overlap_face_face_1e-20", "near_miss", "cube", "cube", md.Pose(I, (0, 0, 1 - d)), (0, 0, 1),
          None, None, "A = [0,1]^2x[0.99999999999999999999,...]: 10^-20 into B: penetrating")

    # --- decimal coordinates that are not binary fractions ----------------------------------
    db = M["dec_box"]
    S.add("decimal_stack", "decimal", "dec_box", "dec_base", md.Pose(I, (0, 0, F(2, 10))), "contact",
          [("f-f", f(db, (0, 0, -1), (h, h, F(1, 10))), f(M["dec_base"], (0, 0, 1), (h, h, F(3, 10))))],
          "A's bottom z = 0.1 moved by 0.2 is exactly B's top z = 0.3 (in doubles 0.1 + 0.2 != 0.3)",
          decimal_pose=True)
    dw = M["dec_wedge"]
    hyp_pt = (F(3, 20), F(7, 20), F(1, 20))
    S.add("decimal_wedge_on_twin", "decimal", "dec_wedge", "dec_wedge",
          md.Pose(HALF_Y, (F(3, 10), 0, F(1, 10))), "contact",
          [("f-f", f(dw, (1, 0, 3), hyp_pt), f(dw, (1, 0, 3), hyp_pt))],
          "half turn about y then (0.3,0,0.1): A's slope x + 3z = 0.3 maps onto B's with opposite normal, corner "
          "(0.3,0,0) onto (0,0,0.1); the two wedges fill the box [0,0.3]x[0,0.7]x[0,0.1]", decimal_pose=True)
    tb = M["third_base"]
    S.add("third_exact", "decimal", "cube", "third_base", md.Pose(I, (0, 0, F(1, 3))), "contact",
          [("f-f", bottom, f(tb, (0, 0, 1), (h, h, F(1, 3))))], "the cube on B's top z = 1/3, t given as the fraction 1/3")
    t16 = F(3333333333333333, 10 ** 16)
    S.gap("third_decimal_below", "decimal", "cube", "third_base", md.Pose(I, (0, 0, t16)), (0, 0, 1), None, None,
          "t = 0.3333333333333333 is 1/(3*10^16) below 1/3: A dips into B")
    S.gap("third_decimal_above", "decimal", "cube", "third_base", md.Pose(I, (0, 0, t16 + exp10(16))), (0, 0, 1),
          None, None, "t = 0.3333333333333334 is 2/(3*10^16) above 1/3")
    return S.out


# ----------------------------------------------------------------------------- main

def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(here, "..", "degenerate"),
                    help="directory that receives the models and manifest.json (default: datasets/degenerate)")
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    M = models()
    sc = scenes(M)
    names = [s["name"] for s in sc]
    if len(set(names)) != len(names):
        raise SystemExit("scene names are not unique")
    used = {s["a"][:-4] for s in sc} | {s["b"][:-4] for s in sc}
    if used != set(M):
        raise SystemExit(f"models in no scene: {sorted(set(M) - used)}")
    for name, m in M.items():
        if m.face_count > 20:
            raise SystemExit(f"{name}: {m.face_count} faces (at most 20)")
        write_off(os.path.join(args.out, name + ".off"), m, name in DECIMAL)
        if not args.quiet:
            print(f"{name}.off: {len(m.points)} vertices, {len(m.faces)} input faces, {m.face_count} merged faces")
    manifest = {
        "format": "cstate-degenerate/1",
        "generator": "datasets/tools/make_degenerate.py",
        "pose_format": "q=W,X,Y,Z t=X,Y,Z (A's file coordinates to B's: x -> R(q) x + t)",
        "models": {n: {"file": f"{n}.off", "faces": M[n].face_count, "vertices": len(M[n].corner_points),
                       "edges": len(M[n].edge_list), "convex": M[n].concave_edges == 0,
                       "decimal": n in DECIMAL, "shape": M[n].comment.replace("\n", " ")}
                   for n in sorted(M)},
        "scenes": sc,
    }
    with open(os.path.join(args.out, "manifest.json"), "w") as out:
        json.dump(manifest, out, indent=1, ensure_ascii=False)
        out.write("\n")
    if not args.quiet:
        by = {}
        for s in sc:
            by[s["status"]] = by.get(s["status"], 0) + 1
        print(f"manifest.json: {len(sc)} scenes ({', '.join(f'{k} {v}' for k, v in sorted(by.items()))})")


if __name__ == "__main__":
    main()

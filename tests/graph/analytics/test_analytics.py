#!/usr/bin/env python3
"""Tests of graph/analytics/ (unittest), run by ctest (tests/graph/analytics/CMakeLists.txt):

    python3 test_analytics.py --scripts DIR --cube-table G.graphml --corner G.graphml [CLASS ...]

Each script runs as a program (subprocess), on two graphs grown by `cstate gcr` in the build
tree (the fixture tests) and on small graphs written here in the export's format, whose
every answer is derived by hand below:

  * cube-table: the unit cube flat on the table (f-f seed), the whole GCR graph;
  * corner: the cube in the corner (three f-f, DOF 0) to depth 1 (only the seed expanded);
  * toy: 10 states written here: a component of 7 (seed 0, free space 3, three states of
    one e-e-cross CF), a 2-cycle 7 <-> 8 and an isolated state 6 (see TOY below).

The GraphML files are also read here with xml.etree (not networkx), so that expected values
that come from the graph (ids of states of a CF, PC types) do not come from the scripts.
"""

import argparse
import collections
import contextlib
import importlib.util
import io
import json
import os
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

ARGS = None  # the command line's paths (main)

# The DOF of a single-PC CF by PC type: 6 less the constraints (DESIGN: a point on a plane
# 1, on a line 2, on a point 3; a line on a plane 2, crossing a line 1, along a line 4; a
# plane on a plane 3). Free space has all 6.
DOF_BY_TYPE = {"none": 6, "f-f": 3, "f-e": 4, "e-f": 4, "f-v": 5, "v-f": 5, "e-e-cross": 5,
               "e-v": 4, "v-e": 4, "v-v": 3, "e-e-touch": 2}
# A one-PC state of the cube on the table (convex bodies, the bottom's and the top's
# elements, contact/lcn rules) and its topological LCN CFs, free space included: f-f(F, G)
# has its 4 + 4 edges and 4 + 4 vertices against the other face (16) and none; f-e(F, e):
# f-v with e's 2 ends, F's 4 edges crossing e or along it (8), F's 4 vertices on e, none;
# f-v(F, v): F's 4 edges and 4 vertices on v, none; e-e (crossing or along): each edge's 2
# ends on the other edge, none; e-v: e's 2 ends on v, none; v-v: none. e-f, v-f and v-e mirror.
OUT_DEGREE_BY_TYPE = {"f-f": 17, "f-e": 15, "e-f": 15, "f-v": 9, "v-f": 9, "e-e-cross": 5, "e-e-touch": 5,
                      "e-v": 3, "v-e": 3, "v-v": 1, "none": 0}

# (id, cf, dof, seed, depth, not_joined); edges below. Derived by hand in the tests.
TOY = [(0, "f-f(f0,f1)", 3, True, 0, []),
       (1, "e-f(e0,f1)", 4, False, 1, []),
       (2, "v-f(v0,f1)", 5, False, 1, []),
       (3, "none", 6, False, 2, []),
       (4, "e-e-cross(e0,e1)", 5, False, 2, [5]),
       (5, "e-e-cross(e0,e1)", 5, False, 2, [4]),
       (6, "v-v(v1,v2)", 3, False, 0, []),
       (7, "v-e(v0,e2)", 4, False, 1, [8]),       # lists a state of another CF
       (8, "e-v(e1,v0)", 4, False, 1, []),
       (9, "e-e-cross(e0,e1)", 5, False, 2, [4])]  # 4 does not list it back; 5 and 9 list neither
TOY_EDGES = [(0, 1), (0, 2), (1, 3), (2, 3), (1, 4), (1, 5), (1, 9), (4, 3), (5, 3), (9, 3), (7, 8), (8, 7)]
# TOY less state 9 (and its edges 1->9, 9->3) and edge 2->3, plus a new isolated state 9.
TOY2 = TOY[:9] + [(9, "v-v(v3,v4)", 3, False, 0, [])]
TOY2_EDGES = [e for e in TOY_EDGES if 9 not in e and e != (2, 3)]


def write_graphml(path, states, edges):
    """A graph in the format of cstate's GraphML export (graph/src/io.cpp, to_graphml)."""
    keys = [("cf", "node", "string"), ("dof", "node", "int"), ("pcs", "node", "int"), ("seed", "node", "boolean"),
            ("depth", "node", "int"), ("not_joined", "node", "string"), ("relation", "edge", "string"),
            ("segments", "edge", "int")]
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', '<graphml xmlns="http://graphml.graphdrawing.org/xmlns">']
    lines += [f'  <key id="{k}" for="{f}" attr.name="{k}" attr.type="{t}"/>' for k, f, t in keys]
    lines.append('  <graph id="gcr" edgedefault="directed">')
    for v, cf, dof, seed, depth, nj in states:
        pcs = 0 if cf == "none" else cf.count(" + ") + 1
        lines.append(f'    <node id="n{v}"><data key="cf">{cf}</data><data key="dof">{dof}</data>'
                     f'<data key="pcs">{pcs}</data><data key="seed">{"true" if seed else "false"}</data>'
                     f'<data key="depth">{depth}</data><data key="not_joined">{" ".join(map(str, nj))}</data></node>')
    lines += [f'    <edge source="n{u}" target="n{v}"><data key="relation">lcn</data>'
              '<data key="segments">1</data></edge>' for u, v in edges]
    lines += ["  </graph>", "</graphml>", ""]
    with open(path, "w") as out:
        out.write("\n".join(lines))


def read_graphml(path):
    """({id: {cf, dof, seed}}, [(u, v)]) with xml.etree, independently of the scripts."""
    ns = {"g": "http://graphml.graphdrawing.org/xmlns"}
    root = ET.parse(path).getroot()
    nodes = {}
    for n in root.iterfind(".//g:node", ns):
        d = {x.get("key"): (x.text or "") for x in n.iterfind("g:data", ns)}
        nodes[int(n.get("id")[1:])] = {"cf": d["cf"], "dof": int(d["dof"]), "seed": d["seed"] == "true"}
    edges = [(int(e.get("source")[1:]), int(e.get("target")[1:])) for e in root.iterfind(".//g:edge", ns)]
    return nodes, edges


def pc_type(cf):
    return " + ".join(pc.split("(")[0] for pc in cf.split(" + "))


def run(script, *args):
    """The script as a program: (exit status, stdout, stderr)."""
    p = subprocess.run([sys.executable, os.path.join(ARGS.scripts, script)] + [str(a) for a in args],
                       capture_output=True, text=True, timeout=60, cwd=tempfile.gettempdir())
    return p.returncode, p.stdout, p.stderr


_modules = {}


def invoke(script, *args):
    """The script run in this process, as its `__main__` block runs it (cstate_graph.run(main)
    with sys.argv set): (exit status, stdout, stderr). One interpreter and one networkx
    import for all the calls keep the tests fast; BadInput.test_programs runs each script
    as a program too."""
    if script not in _modules:
        spec = importlib.util.spec_from_file_location(script[:-3], os.path.join(ARGS.scripts, script))
        _modules[script] = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(_modules[script])
    m = _modules[script]
    out, err, argv = io.StringIO(), io.StringIO(), sys.argv
    sys.argv = [os.path.join(ARGS.scripts, script)] + [str(a) for a in args]
    code = 0
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            m.cg.run(m.main)
    except SystemExit as e:
        code = e.code if isinstance(e.code, int) else 1
    finally:
        sys.argv = argv
    return code, out.getvalue(), err.getvalue()


class Case(unittest.TestCase):
    tmp = None

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="cstate_analytics_")
        cls.toy = os.path.join(cls.tmp.name, "toy.graphml")
        cls.toy2 = os.path.join(cls.tmp.name, "toy2.graphml")
        write_graphml(cls.toy, TOY, TOY_EDGES)
        write_graphml(cls.toy2, TOY2, TOY2_EDGES)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def ok(self, script, *args):
        """Runs a script that must succeed; its stdout (stderr empty)."""
        code, out, err = invoke(script, *args)
        self.assertEqual(code, 0, f"{script} {args}: {err}")
        self.assertEqual(err, "", f"{script} {args}: nothing on stderr when it works")
        return out

    def json(self, script, *args):
        return json.loads(self.ok(script, *args, "--json"))

    def hist(self, d):
        """A JSON histogram ({"3": 5}) with int keys."""
        return {int(k): n for k, n in d.items()}


class Degrees(Case):
    def test_cube_table(self):
        r = self.json("degrees.py", ARGS.cube_table)
        nodes, edges = read_graphml(ARGS.cube_table)
        # graph/README.md: the whole graph, 106 states (98 CFs; 4 e-e-cross and 4 e-e-touch CFs
        # reached in both of their senses, contact/regions.hpp) and 521 edges: every state has
        # an edge to each of its topological LCN CFs (every hypothesis is found), so the edges
        # are, by the states' PC types (the LCN CFs listed by hand in OUT_DEGREE_BY_TYPE):
        # f-f 1·17 + f-e, e-f 4·15 each + f-v, v-f 4·9 each + e-e-cross, e-e-touch 20·5 each
        # + e-v, v-e 16·3 each + v-v 16·1 = 17 + 120 + 72 + 200 + 96 + 16 = 521.
        self.assertEqual(r["states"], 106)
        self.assertEqual(r["edges"], 521)
        out_degree = collections.Counter(e[0] for e in edges)
        for v, d in nodes.items():
            self.assertEqual(out_degree[v], OUT_DEGREE_BY_TYPE[pc_type(d["cf"])], d["cf"])
        self.assertEqual(r["seeds"], [0])  # one seed, state 0 (ids in order of discovery)
        # The seed relaxes to its 16 LCN contacts (the bottom face's 4 edges and 4 corners on
        # the table top, the top's 4 edges and 4 corners on the bottom face) and free space.
        self.assertEqual(r["max_out_degree"], {"value": 17, "states": [0]})
        # Only free space has out-degree 0: the graph is complete (every state expanded) and
        # every contact state can at least lift off.
        self.assertEqual(self.hist(r["out_degree"])[0], 1)
        # Only the seed has in-degree 0: every state is a single PC and none relaxes to f-f.
        self.assertEqual(self.hist(r["in_degree"])[0], 1)
        # Free space is entered from each of the 105 contact states (each lifts off).
        free = [v for v, d in nodes.items() if d["cf"] == "none"]
        self.assertEqual(r["max_in_degree"], {"value": 105, "states": free})
        # Convex A and B touch in one convex set: every CF is a single PC (and free space none).
        self.assertEqual(self.hist(r["pcs"]), {0: 1, 1: 105})
        # Each state's DOF is that of its PC type (DOF_BY_TYPE, by hand).
        expected = collections.Counter(DOF_BY_TYPE[pc_type(d["cf"])] for d in nodes.values())
        self.assertEqual(self.hist(r["dof"]), dict(sorted(expected.items())))
        # The seed at depth 0, the 17 states it relaxes to at 1, the other 88 at 2.
        self.assertEqual(self.hist(r["depth"]), {0: 1, 1: 17, 2: 88})
        # Degree sums: every edge counts once in and once out.
        self.assertEqual(sum(k * n for k, n in self.hist(r["in_degree"]).items()), 521)
        self.assertEqual(sum(k * n for k, n in self.hist(r["degree"]).items()), 2 * 521)
        self.assertAlmostEqual(r["mean_out_degree"], 521 / 106, places=3)

    def test_corner(self):
        r = self.json("degrees.py", ARGS.corner)
        # All of the seed's 183 LCN states, which its search reaches (derived by hand in
        # tests/graph/test_gcr.cpp, BoxInACornerSeedLcnStatesByHand), one edge each.
        self.assertEqual((r["states"], r["edges"]), (184, 183))
        self.assertEqual(self.hist(r["out_degree"]), {0: 183, 183: 1})  # only the seed is expanded (depth 1)
        self.assertEqual(self.hist(r["in_degree"]), {0: 1, 1: 183})  # each LCN state is entered from the seed
        self.assertEqual(self.hist(r["depth"]), {0: 1, 1: 183})  # --max-depth 1
        self.assertEqual(self.hist(r["dof"])[0], 1)  # three f-f fix the seed; each LCN state drops a constraint
        # 3 PCs: the seed; for each of its 3 f-f the cube turned either way about that face's
        # normal, two of its edges on the other two walls (f-f + e-f + e-f); the turns about
        # the 8 diagonals (±1, ±1, ±1) and the 12 bisectors (±1, ±1, 0), ..., a vertex on each
        # wall; and the 24 compound turns that keep one edge flush with its wall and put a
        # vertex on each other wall (e-f + v-f + v-f: 6 edge-wall surfaces, 4 senses each):
        # 1 + 3 * 2 + 8 + 12 + 24.
        self.assertEqual(self.hist(r["pcs"])[3], 51)

    def test_toy(self):
        r = self.json("degrees.py", self.toy)
        self.assertEqual((r["states"], r["edges"], r["seeds"]), (10, 12, [0]))  # TOY by construction
        self.assertEqual(self.hist(r["in_degree"]), {0: 2, 1: 7, 5: 1})  # 0 and 6 none; free space 3 from 1, 2, 4, 5, 9
        self.assertEqual(self.hist(r["out_degree"]), {0: 2, 1: 6, 2: 1, 4: 1})  # 3, 6 none; 0 two; 1 four
        self.assertEqual(self.hist(r["degree"]), {0: 1, 2: 7, 5: 2})  # 6 isolated; 1 and 3 five each
        self.assertEqual(self.hist(r["dof"]), {3: 2, 4: 3, 5: 4, 6: 1})  # the DOF column of TOY
        self.assertEqual(self.hist(r["pcs"]), {0: 1, 1: 9})  # free space none, the others one PC
        self.assertEqual(self.hist(r["depth"]), {0: 2, 1: 4, 2: 4})  # the depth column of TOY
        self.assertEqual(r["max_degree"], {"value": 5, "states": [1, 3]})

    def test_text(self):
        out = self.ok("degrees.py", ARGS.cube_table)
        self.assertTrue(out.startswith("states 106, edges 521, seeds 0"), out[:200])
        for header in ("in-degree", "out-degree", "degree", "DOF", "PCs", "depth"):
            self.assertRegex(out, rf"(?m)^{header} +states +%$")


class Components(Case):
    def test_cube_table(self):
        r = self.json("components.py", ARGS.cube_table)
        # One weak component: every contact state has an edge to free space.
        self.assertEqual([(c["size"], c["seeds"]) for c in r["weak"]], [(106, [0])])
        # Each relaxation lowers the dimension of the touching elements: no cycle, so every
        # strong component is one state.
        self.assertTrue(r["acyclic"])
        self.assertEqual(self.hist(r["strong_sizes"]), {1: 106})
        # Free space: entered from the 105 contact states, relaxes to nothing.
        self.assertEqual([(f["in_degree"], f["out_degree"], f["weak_component"]) for f in r["free_space"]],
                         [(105, 0, 0)])
        self.assertEqual(r["isolated"], [])  # every state has its lift-off edge

    def test_corner(self):
        r = self.json("components.py", ARGS.corner)
        self.assertEqual([c["size"] for c in r["weak"]], [184])  # a star: every edge at the seed
        self.assertEqual(self.hist(r["strong_sizes"]), {1: 184})  # a star has no cycle
        # Free space: the seed lifts off; free space is never expanded.
        self.assertEqual([(f["in_degree"], f["out_degree"]) for f in r["free_space"]], [(1, 0)])
        self.assertEqual(r["isolated"], [])

    def test_toy(self):
        r = self.json("components.py", self.toy)
        # {0,1,2,3,4,5,9} with the seed, the cycle {7,8}, the isolated 6.
        self.assertEqual([(c["members"], c["seeds"]) for c in r["weak"]],
                         [([0, 1, 2, 3, 4, 5, 9], [0]), ([7, 8], []), ([6], [])])
        self.assertFalse(r["acyclic"])  # 7 -> 8 -> 7
        self.assertEqual(self.hist(r["strong_sizes"]), {1: 8, 2: 1})  # {7,8}, the other 8 alone
        self.assertEqual(r["strong"][0]["members"], [7, 8])  # largest first
        self.assertEqual(r["free_space"], [{"id": 3, "in_degree": 5, "out_degree": 0, "weak_component": 0}])
        self.assertEqual(r["isolated"], [{"id": 6, "cf": "v-v(v1,v2)", "dof": 3}])

    def test_text(self):
        out = self.ok("components.py", self.toy, "--members")
        self.assertIn("weakly connected components: 3", out)
        self.assertIn("  {7 8}", out)  # --members lists the strong component of two
        self.assertRegex(out, r"(?m)^6 +v-v\(v1,v2\) +3$")  # the isolated state's row


class Paths(Case):
    def test_cube_table(self):
        nodes, _ = read_graphml(ARGS.cube_table)
        r = self.json("paths.py", ARGS.cube_table)
        # Diameter 2: free space is adjacent to every state (so <= 2); the seed is adjacent
        # to its 17 successors only (in-degree 0), not to the depth-2 states (so >= 2).
        self.assertEqual(r["components"], [{"component": 0, "size": 106, "diameter": 2}])
        s = r["seeds"][0]
        self.assertEqual((s["id"], s["eccentricity"], s["unreachable"]), (0, 2, 0))  # as above
        self.assertEqual(self.hist(s["distances"]), {0: 1, 1: 17, 2: 88})  # its successors, then the rest
        # The two states of one e-e-cross CF (two crossing senses): not adjacent (a CF is not
        # its own LCN), so 2 steps, through a state adjacent to both; free space is one such.
        by_cf = collections.defaultdict(list)
        for v, d in sorted(nodes.items()):
            by_cf[d["cf"]].append(v)
        a, b = next(vs for cf, vs in by_cf.items() if cf.startswith("e-e-cross") and len(vs) == 2)
        free = by_cf["none"][0]
        p = self.json("paths.py", ARGS.cube_table, "--from", a, "--to", f"n{b}", "--all")["path"]
        self.assertEqual(p["length"], 2)
        self.assertIn(free, [path[1]["id"] for path in p["paths"]])
        for path in p["paths"]:
            self.assertEqual([x["id"] for x in (path[0], path[2])], [a, b])
            self.assertEqual(path[0]["step"], None)  # the start is entered by no step
        via_free = next(path for path in p["paths"] if path[1]["id"] == free)
        self.assertEqual([x["step"] for x in via_free[1:]], ["relax", "contact"])  # lift off, touch again
        # Directed: the seed lifts off in one relaxation; free space relaxes to nothing.
        self.assertEqual(self.json("paths.py", ARGS.cube_table, "--from", 0, "--to", free, "--directed")
                         ["path"]["length"], 1)
        back = self.json("paths.py", ARGS.cube_table, "--from", free, "--to", 0, "--directed")["path"]
        self.assertEqual((back["length"], back["paths"]), (None, []))

    def test_corner(self):
        r = self.json("paths.py", ARGS.corner, "--from", 1, "--to", 2, "--all")
        self.assertEqual([c["diameter"] for c in r["components"]], [2])  # a star of 183 leaves
        self.assertEqual((r["seeds"][0]["eccentricity"], self.hist(r["seeds"][0]["distances"])),
                         (1, {0: 1, 1: 183}))  # the centre of the star
        # Two leaves: the one path through the seed, making contact back to it, relaxing again.
        self.assertEqual([[(x["id"], x["step"]) for x in path] for path in r["path"]["paths"]],
                         [[(1, None), (0, "contact"), (2, "relax")]])

    def test_toy(self):
        r = self.json("paths.py", self.toy, "--from", 2, "--to", 4, "--all")
        # Component {0..5,9}: 2 and 4 (or 0 and 3) are 2 apart, none farther; {7,8}: 1; {6}: 0.
        self.assertEqual([(c["size"], c["diameter"]) for c in r["components"]], [(7, 2), (2, 1), (1, 0)])
        s = r["seeds"][0]
        self.assertEqual((s["eccentricity"], s["unreachable"]), (2, 3))  # 6, 7, 8 in other components
        self.assertEqual(self.hist(s["distances"]), {0: 1, 1: 2, 2: 4})  # 1, 2; then 3, 4, 5, 9
        # 2 and 4 share one neighbour, 3: relax 2 -> 3, then contact against 4 -> 3.
        self.assertEqual([[(x["id"], x["step"]) for x in path] for path in r["path"]["paths"]],
                         [[(2, None), (3, "relax"), (4, "contact")]])
        p = self.json("paths.py", self.toy, "--from", 0, "--to", 3, "--all", "--directed")["path"]
        self.assertEqual([[x["id"] for x in path] for path in p["paths"]], [[0, 1, 3], [0, 2, 3]])  # via 1 or 2
        p = self.json("paths.py", self.toy, "--from", 0, "--to", 7)["path"]
        self.assertIsNone(p["length"])  # other component
        r = self.json("paths.py", self.toy, "--seed", 7)
        self.assertEqual([(s["id"], s["eccentricity"], s["unreachable"]) for s in r["seeds"]], [(7, 1, 8)])

    def test_text(self):
        out = self.ok("paths.py", self.toy, "--from", 0, "--to", 7)
        self.assertIn("no contact-state path from 0 to 7 (relax or make contact)", out)
        out = self.ok("paths.py", self.toy, "--from", 2, "--to", 4)
        self.assertIn("1 shortest path from 2 to 4 (relax or make contact), 2 steps", out)
        self.assertRegex(out, r"(?m)^contact +4 +e-e-cross\(e0,e1\) +5$")


class Regions(Case):
    def test_cube_table(self):
        r = self.json("regions.py", ARGS.cube_table)
        # graph/README.md: 98 CFs; only e-e-cross and e-e-touch CFs have two states (their two
        # crossing senses; parallel edges running the same way or opposite ways), each proved
        # distinct from the other (contact/regions.hpp), none not joined.
        self.assertEqual((r["states"], r["cfs"]), (106, 98))
        self.assertEqual((r["cfs_with_several_states"], r["states_in_them"], r["states_marked_not_joined"],
                          r["states_proved_distinct"]), (8, 16, 0, 16))
        self.assertEqual([(t["type"], t["cfs"], t["states"]) for t in r["by_type"]],
                         [("e-e-cross", 4, 8), ("e-e-touch", 4, 8)])
        for t in r["by_type"]:
            for c in t["entries"]:
                (a, na), (b, nb) = [(s["id"], s["distinct"]) for s in c["states"]]
                self.assertEqual((na, nb), ([b], [a]))  # each lists the other
        self.assertEqual((r["inconsistent"], r["unmarked_pairs"]), ([], []))

    def test_corner(self):
        r = self.json("regions.py", ARGS.corner)
        # The seed's LCN CFs are distinct, one state each (184 CFs, 184 states).
        self.assertEqual((r["cfs"], r["cfs_with_several_states"], r["by_type"]), (184, 0, []))

    def test_toy(self):
        r = self.json("regions.py", self.toy)
        self.assertEqual((r["cfs"], r["cfs_with_several_states"], r["states_in_them"]), (8, 1, 3))  # 4, 5, 9
        self.assertEqual(r["states_marked_not_joined"], 4)  # 4, 5, 7, 9
        self.assertEqual([[(s["id"], s["not_joined"]) for s in c["states"]] for c in r["by_type"][0]["entries"]],
                         [[(4, [5]), (5, [4]), (9, [4])]])
        self.assertEqual(r["inconsistent"], [{"state": 7, "lists": 8, "problem": "another CF"},
                                             {"state": 9, "lists": 4, "problem": "not listed back"}])
        self.assertEqual(r["unmarked_pairs"], [[5, 9]])  # neither lists the other

    def test_pc_types(self):
        sys.path.insert(0, ARGS.scripts)
        import cstate_graph
        self.assertEqual(cstate_graph.pc_types("f-f(f0,f4) + e-f(e1,f8)"), "f-f + e-f")  # elements dropped, order kept
        self.assertEqual(cstate_graph.pc_types("none"), "none")  # free space

    def test_text(self):
        out = self.ok("regions.py", self.toy)
        self.assertTrue(out.startswith("states 10, CFs 8: 1 CFs with several states (3 states)"), out[:200])
        self.assertRegex(out, r"(?m)^7 +8 +another CF$")  # the inconsistent lists' table
        self.assertIn("same-CF pairs marked by neither state: 5-9", out)


class Compare(Case):
    def counts(self, r):
        return {c["what"]: (c["first"], c["second"], c["difference"]) for c in r["counts"]}

    def test_same_graph(self):
        r = self.json("compare.py", ARGS.cube_table, ARGS.cube_table)
        self.assertTrue(r["identical_cfs"])  # a graph against itself
        self.assertTrue(all(c["difference"] == 0 for c in r["counts"]))
        for key in ("cfs_only_in_first", "cfs_only_in_second", "cfs_with_different_state_counts",
                    "transitions_only_in_first", "transitions_only_in_second"):
            self.assertEqual(r[key], [], key)
        for key in ("pc_types", "in_degree", "out_degree", "degree", "dof", "pcs", "depth"):
            self.assertTrue(all(x["difference"] == 0 for x in r[key]), key)

    def test_cube_table_and_corner(self):
        r = self.json("compare.py", ARGS.cube_table, ARGS.corner)
        c = self.counts(r)
        self.assertEqual(c["states"], (106, 184, 78))  # the two graphs' states (README, --max-depth 1)
        self.assertEqual(c["cfs"], (98, 184, 86))
        self.assertEqual(c["edges"], (521, 183, -338))
        self.assertEqual((c["seeds"], c["free_space"]), ((1, 1, 0), (1, 1, 0)))  # one seed, one free space each
        # Free space ("none") is the one CF text certainly in both; the other texts name
        # elements of different models.
        self.assertNotIn("none", [x["cf"] for x in r["cfs_only_in_first"] + r["cfs_only_in_second"]])
        self.assertEqual(next(x for x in r["pc_types"] if x["value"] == "f-f + f-f + f-f"),
                         {"value": "f-f + f-f + f-f", "first": 0, "second": 1, "difference": 1})  # the corner's seed

    def test_toy(self):
        r = self.json("compare.py", self.toy, self.toy2)
        c = self.counts(r)
        self.assertEqual(c["states"], (10, 10, 0))  # state 9 replaced
        self.assertEqual(c["cfs"], (8, 9, 1))  # e-e-cross(e0,e1) keeps two states; v-v(v3,v4) is new
        self.assertEqual(c["edges"], (12, 9, -3))  # 1->9, 9->3, 2->3 removed
        self.assertEqual(r["cfs_only_in_first"], [])
        self.assertEqual(r["cfs_only_in_second"], [{"cf": "v-v(v3,v4)", "states": [9]}])
        self.assertEqual(r["cfs_with_different_state_counts"], [{"cf": "e-e-cross(e0,e1)", "first": 3, "second": 2}])
        # 2 -> 3 was the only v-f -> none edge; e-f -> e-e-cross keeps 1->4, 1->5.
        self.assertEqual(r["transitions_only_in_first"], [{"from": "v-f(v0,f1)", "to": "none", "edges": 1}])
        self.assertEqual(r["transitions_only_in_second"], [])
        self.assertFalse(r["identical_cfs"])
        # In-degrees: free space 5 -> 3 (from 1, 4, 5), the new 9 has 0 (0, 6 too).
        self.assertEqual([(x["value"], x["first"], x["second"]) for x in r["in_degree"]],
                         [(0, 2, 3), (1, 7, 6), (3, 0, 1), (5, 1, 0)])

    def test_text(self):
        out = self.ok("compare.py", self.toy, self.toy2)
        self.assertRegex(out, r"(?m)^CFs +8 +9 +\+1$")
        self.assertIn("CFs only in the second: 1", out)
        only = len(self.json("compare.py", ARGS.cube_table, ARGS.corner)["cfs_only_in_first"])
        out = self.ok("compare.py", ARGS.cube_table, ARGS.corner, "--limit", "3")
        self.assertIn(f"CFs only in the first: {only}\n", out)
        self.assertIn(f"... {only - 3} more", out)  # text lists stop after --limit rows


class BadInput(Case):
    def fails(self, args, code, message, how=invoke):
        got, out, err = how(*args)
        self.assertEqual(got, code, f"{args}: {err}")
        self.assertEqual(out, "", "nothing on stdout")
        if code == 1:
            self.assertEqual(len(err.splitlines()), 1, err)  # one line
            self.assertRegex(err, rf"^{args[0]}: error: .*{message}")
        else:
            self.assertIn(message, err)

    def test_programs(self):
        # Scripts as programs (their own interpreter, started from another working
        # directory): exit 0, 1 (one line on stderr) and 2 as in the process.
        self.fails(("degrees.py", os.path.join(self.tmp.name, "missing.graphml")), 1, "no such file", run)
        self.fails(("compare.py", self.toy), 2, "usage:", run)
        code, out, err = run("paths.py", self.toy, "--json")
        self.assertEqual((code, err, json.loads(out)["states"]), (0, "", 10))

    def test_files(self):
        d = self.tmp.name
        text = os.path.join(d, "text.txt")
        with open(text, "w") as f:
            f.write("hello\n")
        json_graph = os.path.join(d, "graph.json")
        with open(json_graph, "w") as f:
            f.write('{"format": "cstate-graph/1", "nodes": [], "edges": []}\n')
        other_xml = os.path.join(d, "other.xml")
        with open(other_xml, "w") as f:
            f.write("<a><b/></a>\n")
        plain = os.path.join(d, "plain.graphml")  # a GraphML graph that is not a cstate export
        with open(plain, "w") as f:
            f.write('<?xml version="1.0"?>\n<graphml xmlns="http://graphml.graphdrawing.org/xmlns">'
                    '<graph edgedefault="directed"><node id="n0"/><node id="n1"/><edge source="n0" target="n1"/>'
                    '</graph></graphml>\n')
        undirected = os.path.join(d, "undirected.graphml")
        with open(undirected, "w") as f:
            f.write('<?xml version="1.0"?>\n<graphml xmlns="http://graphml.graphdrawing.org/xmlns">'
                    '<graph edgedefault="undirected"><node id="a"/></graph></graphml>\n')
        missing = os.path.join(d, "missing.graphml")
        for script in ("degrees.py", "components.py", "paths.py", "regions.py"):
            self.fails((script, missing), 1, "no such file")
        self.fails(("degrees.py", text), 1, "is not GraphML")
        self.fails(("components.py", json_graph), 1, "is not GraphML")  # the JSON export, not the GraphML one
        self.fails(("regions.py", other_xml), 1, "is not GraphML")
        self.fails(("paths.py", plain), 1, "is not a cstate graph.*has no cf, dof, pcs, seed, depth attribute")
        self.fails(("degrees.py", undirected), 1, "is not a cstate graph.*undirected")
        self.fails(("degrees.py", d), 1, "is a directory")
        self.fails(("compare.py", self.toy, missing), 1, "missing.graphml': no such file")  # either graph
        self.fails(("compare.py", text, self.toy), 1, "is not GraphML")

    def test_state_ids(self):
        self.fails(("paths.py", self.toy, "--from", 0, "--to", 10), 1, r"no state '10' in the graph \(ids are 0..9\)")
        self.fails(("paths.py", self.toy, "--seed", "x"), 1, "no state 'x'")

    def test_usage(self):
        for script in ("degrees.py", "components.py", "paths.py", "regions.py", "compare.py"):
            self.fails((script,), 2, "usage:")  # no graph
            code, out, _ = invoke(script, "--help")
            self.assertEqual((code, out.startswith("usage: " + script)), (0, True))
        self.fails(("compare.py", self.toy), 2, "usage:")  # one graph of two
        self.fails(("paths.py", self.toy, "--from", 0), 2, "--from and --to go together")
        self.fails(("paths.py", self.toy, "--all"), 2, "--all and --directed need --from and --to")
        self.fails(("degrees.py", self.toy, "--bogus"), 2, "unrecognized arguments")
        self.fails(("compare.py", self.toy, self.toy, "--limit", "0"), 2, "--limit must be at least 1")


def main():
    global ARGS
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scripts", required=True, help="graph/analytics/")
    ap.add_argument("--cube-table", required=True, help="GraphML of the cube flat on the table, whole graph")
    ap.add_argument("--corner", required=True, help="GraphML of the cube in the corner, --max-depth 1")
    ARGS, rest = ap.parse_known_args()
    ARGS.scripts = os.path.abspath(ARGS.scripts)  # the programs run from another directory
    try:
        import networkx  # noqa: F401  (the scripts need it; say so once, clearly)
    except ImportError:
        sys.exit("test_analytics.py: networkx is missing (install the Debian package python3-networkx)")
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)


if __name__ == "__main__":
    main()

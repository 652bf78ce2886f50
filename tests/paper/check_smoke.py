#!/usr/bin/env python3
"""Checks the output of the paper smoke run (tests/paper/CMakeLists.txt): one row, the cube flat
on the table (cube.off f4 on table.off f5, the top z = 0) grown to depth 1.

Hand count: the seed f-f(f4,f5) has DOF 3; its LCN CFs are the four bottom edges of the cube on
the table top (e-f, DOF 4), the four bottom corners on it (v-f, DOF 5), the bottom face on the
four edges of the table top (f-e, DOF 4) and on its four corners (f-v, DOF 5): 16, and free
space (DOF 6): 17 hypotheses, each reached by a motion search (nothing to prune: the cube is
convex and the seed's region is 3-dimensional), 17 new states and edges, 18 states of 18 CFs;
only the seed is expanded (depth 1), so the graph is partial.
"""
import csv
import json
import os
import sys

out = sys.argv[1]
fail = []


def check(what, got, want):
    if got != want:
        fail.append(f"{what}: got {got!r}, want {want!r}")


with open(os.path.join(out, "figure5.csv")) as f:
    rows = list(csv.DictReader(f))
with open(os.path.join(out, "figure5.json")) as f:
    doc = json.load(f)
check("CSV rows", len(rows), 1)
check("JSON rows", len(doc["rows"]), 1)
check("JSON format", doc["format"], "cstate-figure5/1")
want = {"pair": "cube_on_table", "a": "cube.off", "b": "table.off", "a_faces": 6, "b_faces": 6, "faces": 12,
        "seed": "flat", "seed_cf": "f-f(f4,f5)", "pcs": 1, "dof": 3, "status": "ok", "states": 18, "cfs": 18,
        "edges": 17, "expanded": 1, "partial": True, "not_joined": 0, "max_depth_reached": 1, "hypotheses": 17,
        "pruned": 0, "pruned_convexity": 0, "pruned_isolated": 0, "pruned_unreachable": 0,
        "pruned_orientation": 0,
        "motion_searches": 17, "found": 17, "proved_infeasible": 0, "not_found": 0, "budget_stops": 0,
        "joins_tried": 0, "joins_proved": 0, "max_depth": 1}
if rows and doc["rows"]:
    c, j = rows[0], doc["rows"][0]
    for k, v in want.items():
        check(f"JSON {k}", j.get(k), v)
        check(f"CSV {k}", c.get(k), str(v).lower() if isinstance(v, bool) else str(v))
    if not (isinstance(j.get("time_s"), float) and j["time_s"] >= 0):
        fail.append(f"time_s: {j.get('time_s')!r}")
    if j.get("ms_per_state") != round(1000 * j["time_s"] / 18, 3) and abs(j["ms_per_state"] - 1000 * j["time_s"] / 18) > 0.01:
        fail.append(f"ms_per_state {j.get('ms_per_state')} for time {j.get('time_s')} s and 18 states")
    if "--max-depth 1" not in j.get("command", ""):
        fail.append(f"command: {j.get('command')!r}")
with open(os.path.join(out, "figure5.md")) as f:
    md = f.read()
if "| cube_on_table | 6+6 | `f-f(f4,f5)` | 1 | 3 | 18 | 18 | 17 | 1 of 18 (partial) |" not in md:
    fail.append("figure5.md lacks the expected row")

try:
    import matplotlib  # noqa: F401
    have_mpl = True
except ImportError:
    have_mpl = False
if have_mpl:
    for name in ("figure3.png", "figure4.png", "figure_cost.png"):
        p = os.path.join(out, name)
        if not os.path.isfile(p):
            fail.append(f"{name} missing")
            continue
        with open(p, "rb") as f:
            if f.read(8) != b"\x89PNG\r\n\x1a\n":
                fail.append(f"{name} is not a PNG")
    graphs = sorted(os.listdir(os.path.join(out, "graphs"))) if os.path.isdir(os.path.join(out, "graphs")) else []
    check("graphs", graphs, ["figure3_cube_on_table_0.json", "figure4_cube_on_table_0.json",
                             "figure4_cube_on_table_1.json", "figure4_cube_on_table_merged.json"])
    f4 = doc["environment"].get("figures", {}).get("figure4", {})
    # G1 (18 states) and G2 (the edge seed to depth 1) share states: the merge must be smaller than the sum
    if not f4 or not (f4["merged"] < f4["g1"] + f4["g2"] and f4["shared"] > 0 and f4["g1"] == 18):
        fail.append(f"figure 4 merge record: {f4!r}")
else:
    print("check_smoke: matplotlib absent: figures not checked")

if fail:
    print("check_smoke: FAILED\n  " + "\n  ".join(fail))
    sys.exit(1)
print("check_smoke: ok" + (" (tables and figures)" if have_mpl else " (tables)"))

#!/usr/bin/env python3
"""Compares two cstate graphs (GraphML exports): counts, CFs, transitions, distributions.

    python3 graph/analytics/compare.py G1.graphml G2.graphml [--limit N] [--json]

CFs are compared by their text, whose element ids are those of the models: for graphs of
the same models (two seeds, two budgets, before and after a merge) the CF lists say which
contact formations one graph found and the other did not; for different models only the
counts, the states by PC type (CF text without elements) and the distributions compare.
Prints both graphs' counts (states, CFs, edges, seeds, free-space states, CFs with several
states) with their difference (second minus first); the CFs in one graph only, the CFs
with different state counts, the transitions (CF -> CF of an edge) in one graph only; then
side by side the states by PC type and the in-, out- and total degree, DOF, PC-count and
depth distributions. Text lists stop after --limit entries (default 20; JSON lists all).
Always exits 0 once both graphs are read: differences are the answer, not an error.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cstate_graph as cg  # noqa: E402


LABELS = {"states": "states", "cfs": "CFs", "edges": "edges", "seeds": "seeds", "free_space": "free-space states",
          "cfs_with_several_states": "CFs with several states"}


def counts(g):
    by_cf = cg.cf_states(g)
    return {"states": g.number_of_nodes(), "cfs": len(by_cf), "edges": g.number_of_edges(),
            "seeds": len(cg.seeds(g)), "free_space": len(cg.free_space(g)),
            "cfs_with_several_states": sum(1 for vs in by_cf.values() if len(vs) > 1)}


def transitions(g):
    """{(CF of u, CF of v): edges} over the edges u -> v."""
    t = {}
    for u, v in g.edges():
        key = (g.nodes[u]["cf"], g.nodes[v]["cf"])
        t[key] = t.get(key, 0) + 1
    return t


def side_by_side(h1, h2):
    """[{value, first, second, difference}] over the values of either histogram."""
    return [{"value": k, "first": h1.get(k, 0), "second": h2.get(k, 0), "difference": h2.get(k, 0) - h1.get(k, 0)}
            for k in sorted(set(h1) | set(h2), key=lambda k: (isinstance(k, str), k))]


def analyse(g1, g2):
    c1, c2 = counts(g1), counts(g2)
    s1, s2 = cg.cf_states(g1), cg.cf_states(g2)
    t1, t2 = transitions(g1), transitions(g2)
    d1, d2 = cg.distributions(g1), cg.distributions(g2)
    r = {"counts": [{"what": k, "first": c1[k], "second": c2[k], "difference": c2[k] - c1[k]} for k in c1],
         "cfs_only_in_first": [{"cf": cf, "states": vs} for cf, vs in s1.items() if cf not in s2],
         "cfs_only_in_second": [{"cf": cf, "states": vs} for cf, vs in s2.items() if cf not in s1],
         "cfs_with_different_state_counts": [{"cf": cf, "first": len(vs), "second": len(s2[cf])}
                                             for cf, vs in s1.items() if cf in s2 and len(vs) != len(s2[cf])],
         "transitions_only_in_first": [{"from": a, "to": b, "edges": n} for (a, b), n in sorted(t1.items())
                                       if (a, b) not in t2],
         "transitions_only_in_second": [{"from": a, "to": b, "edges": n} for (a, b), n in sorted(t2.items())
                                        if (a, b) not in t1],
         "pc_types": side_by_side(cg.histogram(cg.pc_types(cf) for _, cf in g1.nodes(data="cf")),
                                  cg.histogram(cg.pc_types(cf) for _, cf in g2.nodes(data="cf")))}
    r["identical_cfs"] = not (r["cfs_only_in_first"] or r["cfs_only_in_second"] or r["cfs_with_different_state_counts"])
    for key, _ in cg.QUANTITIES:
        r[key] = side_by_side(cg.histogram(d1[key].values()), cg.histogram(d2[key].values()))
    return r


def limited(rows, limit):
    """rows, cut to limit with a last row saying how many were left out."""
    if len(rows) <= limit:
        return rows
    return rows[:limit] + [[f"... {len(rows) - limit} more"] + [""] * (len(rows[0]) - 1)]


def text(r, names, limit):
    diff = lambda n: f"{n:+d}" if n else "0"  # noqa: E731
    out = [f"first:  {names[0]}", f"second: {names[1]}", "",
           cg.table(["", "first", "second", "difference"],
                    [[LABELS[c["what"]], c["first"], c["second"], diff(c["difference"])] for c in r["counts"]])]
    out += ["", "same CFs with the same state counts" if r["identical_cfs"] else "CFs differ:"]
    for key, title in (("cfs_only_in_first", "CFs only in the first"),
                       ("cfs_only_in_second", "CFs only in the second")):
        if r[key]:
            out += ["", f"{title}: {len(r[key])}",
                    cg.table(["CF", "states"], limited([[c["cf"], cg.ids_text(c["states"])] for c in r[key]], limit))]
    if r["cfs_with_different_state_counts"]:
        out += ["", f"CFs with different state counts: {len(r['cfs_with_different_state_counts'])}",
                cg.table(["CF", "first", "second"],
                         limited([[c["cf"], c["first"], c["second"]] for c in r["cfs_with_different_state_counts"]],
                                 limit))]
    for key, title in (("transitions_only_in_first", "transitions only in the first"),
                       ("transitions_only_in_second", "transitions only in the second")):
        if r[key]:
            out += ["", f"{title}: {len(r[key])}",
                    cg.table(["from CF", "to CF", "edges"], limited([[t["from"], t["to"], t["edges"]] for t in r[key]],
                                                                   limit))]
    for key, name in (("pc_types", "PC type"),) + cg.QUANTITIES:
        out += ["", cg.table([name, "first", "second", "difference"],
                             [[x["value"], x["first"], x["second"], diff(x["difference"])] for x in r[key]])]
    return "\n".join(out)


def main():
    ap = cg.parser(__doc__, graphs=2)
    ap.add_argument("--limit", type=int, default=20, metavar="N", help="rows per list in the text output (default 20)")
    args = ap.parse_args()
    if args.limit < 1:
        ap.error("--limit must be at least 1")
    g1, g2 = cg.read_graph(args.graph1), cg.read_graph(args.graph2)
    cg.emit(args, analyse(g1, g2), lambda r: text(r, (args.graph1, args.graph2), args.limit))


if __name__ == "__main__":
    cg.run(main)

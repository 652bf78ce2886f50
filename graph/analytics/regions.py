#!/usr/bin/env python3
"""The same-CF states that are not joined in a cstate graph, grouped by PC type.

    python3 graph/analytics/regions.py G.graphml [--json]

A CF reached again is one state only when `connect` certifies a CF-compliant path between
the two poses; otherwise it is a second state of that CF and both are marked not joined
(graph/README.md, "Identity"): they may be two regions of the CF (e.g. the two crossing
senses of an e-e-cross contact) or one region `connect` could not cross. Prints the CFs
with several states grouped by PC type (the CF text without its elements: "e-f + v-f"),
each state with its DOF, depth and `not_joined` list; then anything inconsistent in those
lists (an unknown state, a state of another CF, a list that is not returned) and the pairs
of same-CF states that neither lists.
"""

import itertools
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cstate_graph as cg  # noqa: E402


def analyse(g):
    by_cf = cg.cf_states(g)
    several = {cf: vs for cf, vs in by_cf.items() if len(vs) > 1}
    types = {}
    for cf, vs in several.items():
        types.setdefault(cg.pc_types(cf), []).append(
            {"cf": cf, "states": [{"id": v, "dof": g.nodes[v]["dof"], "depth": g.nodes[v]["depth"],
                                   "not_joined": g.nodes[v]["not_joined"],
                                   "distinct": g.nodes[v]["distinct"]} for v in vs]})
    by_type = [{"type": t, "cfs": len(cfs), "states": sum(len(c["states"]) for c in cfs), "entries": cfs}
               for t, cfs in types.items()]
    by_type.sort(key=lambda t: (-t["states"], t["type"]))
    inconsistent = []
    for key in ("not_joined", "distinct"):
        tag = "" if key == "not_joined" else "distinct: "
        for v in sorted(g):
            for w in g.nodes[v][key]:
                if w not in g:
                    inconsistent.append({"state": v, "lists": w, "problem": f"{tag}no such state"})
                elif g.nodes[w]["cf"] != g.nodes[v]["cf"]:
                    inconsistent.append({"state": v, "lists": w, "problem": f"{tag}another CF"})
                elif v not in g.nodes[w][key]:
                    inconsistent.append({"state": v, "lists": w, "problem": f"{tag}not listed back"})

    def marked(v, w):
        return any(w in g.nodes[v][k] or v in g.nodes[w][k] for k in ("not_joined", "distinct"))
    unmarked = [[v, w] for vs in several.values() for v, w in itertools.combinations(vs, 2) if not marked(v, w)]
    return {"states": g.number_of_nodes(), "cfs": len(by_cf), "cfs_with_several_states": len(several),
            "states_in_them": sum(len(vs) for vs in several.values()),
            "states_marked_not_joined": sum(1 for v in g if g.nodes[v]["not_joined"]),
            "states_proved_distinct": sum(1 for v in g if g.nodes[v]["distinct"]),
            "by_type": by_type, "inconsistent": inconsistent, "unmarked_pairs": unmarked}


def text(r):
    out = [f"states {r['states']}, CFs {r['cfs']}: {r['cfs_with_several_states']} CFs with several states "
           f"({r['states_in_them']} states), {r['states_marked_not_joined']} states marked not joined, "
           f"{r['states_proved_distinct']} proved distinct regions"]
    if r["by_type"]:
        out += ["", cg.table(["PC type", "CFs", "states"], [[t["type"], t["cfs"], t["states"]] for t in r["by_type"]])]
    for t in r["by_type"]:
        out += ["", f"{t['type']}:",
                cg.table(["CF", "state", "DOF", "depth", "not joined with", "proved distinct from"],
                         [[c["cf"] if i == 0 else "", s["id"], s["dof"], s["depth"],
                           cg.ids_text(s["not_joined"]), cg.ids_text(s["distinct"])]
                          for c in t["entries"] for i, s in enumerate(c["states"])])]
    if r["inconsistent"]:
        out += ["", "inconsistent not_joined / distinct lists:",
                cg.table(["state", "lists", "problem"],
                         [[x["state"], x["lists"], x["problem"]] for x in r["inconsistent"]])]
    if r["unmarked_pairs"]:
        out += ["", "same-CF pairs marked by neither state: " + ", ".join(f"{v}-{w}" for v, w in r["unmarked_pairs"])]
    return "\n".join(out)


def main():
    args = cg.parser(__doc__).parse_args()
    cg.emit(args, analyse(cg.read_graph(args.graph)), text)


if __name__ == "__main__":
    cg.run(main)

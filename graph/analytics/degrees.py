#!/usr/bin/env python3
"""Degree, DOF, PC-count and depth distributions of a cstate graph (GraphML export).

    python3 graph/analytics/degrees.py G.graphml [--json]

Edges run in the direction of relaxation (u -> v: v's CF is an LCN CF of u's), so a state's
out-degree counts the transitions found from it (0 for free space, and for states a budget
left unexpanded) and its in-degree the states that relax to it. Prints the number of states
and edges, then one table per distribution: in-degree, out-degree, total degree (in + out),
DOF, PC count, depth (relaxations from the seed at discovery), and the states of largest
in-, out- and total degree.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cstate_graph as cg  # noqa: E402


def analyse(g):
    values = cg.distributions(g)
    n = g.number_of_nodes()
    result = {"states": n, "edges": g.number_of_edges(), "seeds": cg.seeds(g)}
    for key, _ in cg.QUANTITIES:
        result[key] = cg.histogram(values[key].values())
    for key in ("in_degree", "out_degree", "degree"):
        top = max(values[key].values())
        result["max_" + key] = {"value": top, "states": sorted(v for v, d in values[key].items() if d == top)}
    result["mean_out_degree"] = round(g.number_of_edges() / n, 3)  # = mean in-degree
    return result


def text(r):
    out = [f"states {r['states']}, edges {r['edges']}, seeds {cg.ids_text(r['seeds'])}, "
           f"mean in/out-degree {r['mean_out_degree']}"]
    for key, name in cg.QUANTITIES:
        out += ["", cg.histogram_table(name, r[key], r["states"])]
    out += ["", cg.table(["largest", "value", "states"],
                         [[name, r["max_" + key]["value"], cg.ids_text(r["max_" + key]["states"], 10)]
                          for key, name in cg.QUANTITIES[:3]])]
    return "\n".join(out)


def main():
    args = cg.parser(__doc__).parse_args()
    cg.emit(args, analyse(cg.read_graph(args.graph)), text)


if __name__ == "__main__":
    cg.run(main)

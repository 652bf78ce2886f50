#!/usr/bin/env python3
"""Connected components, the free-space state and the isolated states of a cstate graph.

    python3 graph/analytics/components.py G.graphml [--members] [--json]

Weakly connected components (edges taken both ways: contact-state paths may relax or make
contact) and strongly connected components (edges followed in their direction only, that
is by relaxations; a graph without cycles has only single-state ones), both by decreasing
size, with the seeds each weak component holds. Then the free-space state(s) (CF "none"):
id, in- and out-degree, component; and the isolated states (no edge at all). --members also
lists the states of every weak component and of every strong component of two or more.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cstate_graph as cg  # noqa: E402
import networkx as nx  # noqa: E402


def ordered(components):
    """Components as sorted id lists, largest first, ties by smallest id."""
    return sorted((sorted(c) for c in components), key=lambda c: (-len(c), c[0]))


def analyse(g):
    weak = ordered(nx.weakly_connected_components(g))
    strong = ordered(nx.strongly_connected_components(g))
    weak_of = {v: i for i, c in enumerate(weak) for v in c}
    seeds = set(cg.seeds(g))
    return {
        "states": g.number_of_nodes(),
        "edges": g.number_of_edges(),
        "acyclic": nx.is_directed_acyclic_graph(g),
        "weak": [{"size": len(c), "seeds": [v for v in c if v in seeds], "members": c} for c in weak],
        "strong": [{"size": len(c), "members": c} for c in strong],
        "strong_sizes": cg.histogram(len(c) for c in strong),
        "free_space": [{"id": v, "in_degree": g.in_degree(v), "out_degree": g.out_degree(v),
                        "weak_component": weak_of[v]} for v in cg.free_space(g)],
        "isolated": [{"id": v, "cf": g.nodes[v]["cf"], "dof": g.nodes[v]["dof"]}
                     for v in sorted(g) if g.degree(v) == 0],
    }


def text(r, members=False):
    out = [f"states {r['states']}, edges {r['edges']}, "
           f"{'acyclic' if r['acyclic'] else 'with cycles'}",
           "", f"weakly connected components: {len(r['weak'])}",
           cg.table(["#", "states", "seeds"] + (["members"] if members else []),
                    [[i, c["size"], cg.ids_text(c["seeds"])]
                     + ([cg.ids_text(c["members"])] if members else [])
                     for i, c in enumerate(r["weak"])]),
           "", f"strongly connected components: {len(r['strong'])}",
           cg.table(["size", "components"], list(r["strong_sizes"].items()))]
    if members:
        out += [f"  {{{' '.join(map(str, c['members']))}}}" for c in r["strong"] if c["size"] > 1]
    out += ["", "free space:" + ("" if r["free_space"] else " no free-space state")]
    if r["free_space"]:
        out.append(cg.table(["state", "in-degree", "out-degree", "weak component"],
                            [[f["id"], f["in_degree"], f["out_degree"], f["weak_component"]]
                             for f in r["free_space"]]))
    out += ["", f"isolated states: {len(r['isolated']) or 'none'}"]
    if r["isolated"]:
        out.append(cg.table(["state", "CF", "DOF"], [[s["id"], s["cf"], s["dof"]] for s in r["isolated"]]))
    return "\n".join(out)


def main():
    ap = cg.parser(__doc__)
    ap.add_argument("--members", action="store_true", help="list the states of every component")
    args = ap.parse_args()
    cg.emit(args, analyse(cg.read_graph(args.graph)), lambda r: text(r, args.members))


if __name__ == "__main__":
    cg.run(main)

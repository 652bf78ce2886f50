#!/usr/bin/env python3
"""Diameters, the seed's eccentricity and distances, and shortest contact-state paths.

    python3 graph/analytics/paths.py G.graphml [--seed ID] [--from ID --to ID [--all] [--directed]] [--json]

Distances count edges of the undirected view (a contact-state path may relax, along an
edge, or make contact, against it), as `cstate plan` searches. Prints the diameter of each
weakly connected component; for each seed (or the --seed state) its eccentricity in its
component and the histogram of its distance to every state (states of other components are
counted as unreachable). With --from and --to: a shortest contact-state path between the
two states (every one with --all), each step marked "relax" (along an edge) or "contact"
(against one); --directed follows edges in their direction only (relaxations). No path is
reported as such (exit 0). State ids are those of cstate (`12` or `n12`).
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cstate_graph as cg  # noqa: E402
import networkx as nx  # noqa: E402


def diameters(u):
    """[{component, size, diameter}] of the undirected graph u, largest component first."""
    comps = sorted((sorted(c) for c in nx.connected_components(u)), key=lambda c: (-len(c), c[0]))
    return [{"component": i, "size": len(c), "diameter": nx.diameter(u.subgraph(c)) if len(c) > 1 else 0}
            for i, c in enumerate(comps)]


def from_seed(g, u, s):
    dist = nx.single_source_shortest_path_length(u, s)
    return {"id": s, "cf": g.nodes[s]["cf"], "eccentricity": max(dist.values()),
            "distances": cg.histogram(dist.values()), "unreachable": g.number_of_nodes() - len(dist)}


def steps(g, path):
    """A path of state ids as [{id, cf, dof, step}], step: how it was entered."""
    out = []
    for i, v in enumerate(path):
        step = None if i == 0 else ("relax" if g.has_edge(path[i - 1], v) else "contact")
        out.append({"id": v, "cf": g.nodes[v]["cf"], "dof": g.nodes[v]["dof"], "step": step})
    return out


def shortest(g, u, a, b, all_paths, directed):
    h = g if directed else u
    r = {"from": a, "to": b, "directed": directed, "length": None, "paths": []}
    try:
        found = list(nx.all_shortest_paths(h, a, b)) if all_paths else [nx.shortest_path(h, a, b)]
    except nx.NetworkXNoPath:
        return r
    r["length"] = len(found[0]) - 1
    r["paths"] = [steps(g, p) for p in sorted(found)]
    return r


def analyse(g, seed, a, b, all_paths, directed):
    u = g.to_undirected(as_view=True)
    r = {"states": g.number_of_nodes(), "edges": g.number_of_edges(), "components": diameters(u),
         "seeds": [from_seed(g, u, s) for s in ([seed] if seed is not None else cg.seeds(g))]}
    if a is not None:
        r["path"] = shortest(g, u, a, b, all_paths, directed)
    return r


def text(r):
    out = [f"states {r['states']}, edges {r['edges']}; distances in edges of the undirected view", "",
           cg.table(["component", "states", "diameter"],
                    [[c["component"], c["size"], c["diameter"]] for c in r["components"]])]
    for s in r["seeds"]:
        out += ["", f"from state {s['id']} ({s['cf']}): eccentricity {s['eccentricity']}"
                + (f", {s['unreachable']} states unreachable" if s["unreachable"] else ""),
                cg.histogram_table("distance", s["distances"], r["states"])]
    if "path" in r:
        p = r["path"]
        how = "relaxations only" if p["directed"] else "relax or make contact"
        out.append("")
        if p["length"] is None:
            out.append(f"no contact-state path from {p['from']} to {p['to']} ({how})")
        else:
            out.append(f"{len(p['paths'])} shortest path{'s' if len(p['paths']) > 1 else ''} "
                       f"from {p['from']} to {p['to']} ({how}), {p['length']} steps")
            for i, path in enumerate(p["paths"]):
                out += ([""] if i else []) + [cg.table(["step", "state", "CF", "DOF"],
                                                      [[s["step"] or "start", s["id"], s["cf"], s["dof"]]
                                                       for s in path])]
    return "\n".join(out)


def main():
    ap = cg.parser(__doc__)
    ap.add_argument("--seed", metavar="ID", help="the state to measure distances from (default: each seed)")
    ap.add_argument("--from", dest="source", metavar="ID", help="first state of a shortest path")
    ap.add_argument("--to", dest="target", metavar="ID", help="last state of a shortest path")
    ap.add_argument("--all", action="store_true", help="every shortest path, not one")
    ap.add_argument("--directed", action="store_true", help="follow edges in their direction only (relaxations)")
    args = ap.parse_args()
    if (args.source is None) != (args.target is None):
        ap.error("--from and --to go together")
    if (args.all or args.directed) and args.source is None:
        ap.error("--all and --directed need --from and --to")
    g = cg.read_graph(args.graph)
    seed = cg.state_id(g, args.seed) if args.seed is not None else None
    a = cg.state_id(g, args.source) if args.source is not None else None
    b = cg.state_id(g, args.target) if args.target is not None else None
    cg.emit(args, analyse(g, seed, a, b, args.all, args.directed), text)


if __name__ == "__main__":
    cg.run(main)

"""Shared reading and printing for the graph analytics scripts of cstate (graph/analytics/).

A GraphML export of `cstate gcr` (graph/README.md, "GraphML") is read with
networkx.read_graphml and checked: a directed graph whose every node carries `cf` (the CF
text, "none" for free space), `dof`, `pcs`, `seed`, `depth` and `not_joined` (the ids of
the same-CF states it was not joined with, space separated). Nodes are relabelled to the
integer state ids of cstate (GraphML node "n12" is state 12, as `cstate plan --from 12`
names it); attribute values are converted to int, bool and a list of ints.

Every script uses `run(main)`: a bad input (missing file, not GraphML, not a cstate graph,
an unknown state id) raises `InputError`, printed as one line on stderr
("SCRIPT: error: ...") with exit status 1; argparse exits 2 on bad usage.

Python 3 standard library and networkx (Debian: python3-networkx) only.
"""

import argparse
import collections
import json
import os
import sys
import xml.etree.ElementTree as ET

try:
    import networkx as nx
except ImportError:  # pragma: no cover - depends on the machine
    sys.stderr.write(f"{os.path.basename(sys.argv[0])}: error: networkx is missing "
                     "(install the Debian package python3-networkx)\n")
    sys.exit(1)

FREE_SPACE = "none"  # the CF text of free space (the empty CF)
NODE_ATTRIBUTES = ("cf", "dof", "pcs", "seed", "depth", "not_joined")


class InputError(Exception):
    """A bad input: the script prints it on stderr and exits 1."""


# ----------------------------------------------------------------------------- reading

def _state_id(node):
    """The state id of a GraphML node id: "n12" -> 12."""
    if isinstance(node, str) and node.startswith("n") and node[1:].isdigit():
        return int(node[1:])
    raise ValueError(node)


def _boolean(value):
    if isinstance(value, bool):
        return value
    if str(value).lower() in ("true", "1"):
        return True
    if str(value).lower() in ("false", "0"):
        return False
    raise ValueError(value)


def _ids(value):
    """The not_joined text ("3 17", or empty) as a list of ints."""
    if value is None:
        return []
    return [int(x) for x in str(value).split()]


def read_graph(path):
    """The cstate graph in the GraphML file at path, as a networkx DiGraph (MultiDiGraph if
    the file has parallel edges) on integer state ids. Raises InputError."""
    if not os.path.exists(path):
        raise InputError(f"'{path}': no such file")
    if os.path.isdir(path):
        raise InputError(f"'{path}' is a directory, not a GraphML file")
    try:
        raw = nx.read_graphml(path)
    except ET.ParseError as e:
        raise InputError(f"'{path}' is not GraphML (not XML: {e})")
    except (nx.NetworkXError, KeyError, ValueError, TypeError) as e:
        raise InputError(f"'{path}' is not GraphML ({e or type(e).__name__})")
    except OSError as e:
        raise InputError(f"cannot read '{path}': {e.strerror or e}")
    not_cstate = f"'{path}' is not a cstate graph (a GraphML export of `cstate gcr --graphml`)"
    if not raw.is_directed():
        raise InputError(f"{not_cstate}: the graph is undirected")
    if raw.number_of_nodes() == 0:
        raise InputError(f"{not_cstate}: it has no states")
    mapping = {}
    for node, data in raw.nodes(data=True):
        try:
            mapping[node] = _state_id(node)
        except ValueError:
            raise InputError(f"{not_cstate}: node id '{node}' is not n<state id>")
        # An empty <data key="not_joined"></data> may be read as a missing attribute.
        missing = [a for a in NODE_ATTRIBUTES if a not in data and a != "not_joined"]
        if missing:
            s = "s" if len(missing) > 1 else ""
            raise InputError(f"{not_cstate}: node '{node}' has no {', '.join(missing)} attribute{s}")
    g = nx.relabel_nodes(raw, mapping, copy=True)
    for v, data in g.nodes(data=True):
        try:
            data["cf"] = str(data["cf"])
            data["dof"] = int(data["dof"])
            data["pcs"] = int(data["pcs"])
            data["seed"] = _boolean(data["seed"])
            data["depth"] = int(data["depth"])
            data["not_joined"] = _ids(data.get("not_joined"))
            # Optional (newer exports): same-CF states proved other regions; unexpanded states.
            data["distinct"] = _ids(data.get("distinct"))
            data["expanded"] = _boolean(data["expanded"]) if "expanded" in data else True
        except (TypeError, ValueError):
            raise InputError(f"{not_cstate}: state {v} has an attribute of the wrong type")
    return g


# ----------------------------------------------------------------------------- facts

def seeds(g):
    """The seed states' ids, increasing (one per grown seed; several after merging)."""
    return sorted(v for v, s in g.nodes(data="seed") if s)


def free_space(g):
    """The free-space states' ids (CF "none"), increasing: one in a grown graph."""
    return sorted(v for v, cf in g.nodes(data="cf") if cf == FREE_SPACE)


def pc_types(cf_text):
    """The PC types of a CF text, in the CF's order: "f-f(f0,f4) + e-f(e1,f8)" -> "f-f + e-f"
    ("none" for free space). CFs of the same types differ only in their elements."""
    if cf_text == FREE_SPACE:
        return FREE_SPACE
    return " + ".join(pc.split("(")[0].strip() for pc in cf_text.split(" + "))


def cf_states(g):
    """{CF text: [state ids]} in increasing id order, the CFs in order of first state."""
    by_cf = {}
    for v in sorted(g.nodes):
        by_cf.setdefault(g.nodes[v]["cf"], []).append(v)
    return by_cf


# The per-state quantities of distributions(): key, name in tables.
QUANTITIES = (("in_degree", "in-degree"), ("out_degree", "out-degree"), ("degree", "degree"),
              ("dof", "DOF"), ("pcs", "PCs"), ("depth", "depth"))


def distributions(g):
    """{key of QUANTITIES: {state: value}}: in-degree (states relaxing to it), out-degree
    (transitions found from it), degree (in + out), DOF, PC count, depth."""
    return {
        "in_degree": {v: g.in_degree(v) for v in g},
        "out_degree": {v: g.out_degree(v) for v in g},
        "degree": {v: g.in_degree(v) + g.out_degree(v) for v in g},
        "dof": dict(g.nodes(data="dof")),
        "pcs": dict(g.nodes(data="pcs")),
        "depth": dict(g.nodes(data="depth")),
    }


def histogram(values):
    """{value: count} in increasing value order."""
    c = collections.Counter(values)
    return {k: c[k] for k in sorted(c)}


def state_id(g, text):
    """A state id given on the command line ("12" or "n12"); InputError if it is not a state."""
    t = text[1:] if text.startswith("n") else text
    if not t.isdigit() or int(t) not in g:
        raise InputError(f"no state '{text}' in the graph (ids are 0..{max(g.nodes)})")
    return int(t)


def describe(g, v):
    """One state in a line: "12: f-f(f0,f4), DOF 3"."""
    d = g.nodes[v]
    return f"{v}: {'free space' if d['cf'] == FREE_SPACE else d['cf']}, DOF {d['dof']}"


# ----------------------------------------------------------------------------- printing

def parser(doc, graphs=1):
    """An ArgumentParser with the graph argument(s) and --json; --help prints doc (the
    script's docstring) as it is written."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    if graphs == 1:
        ap.add_argument("graph", help="GraphML export of a cstate graph (cstate gcr --graphml FILE)")
    else:
        ap.add_argument("graph1", help="first GraphML export (cstate gcr --graphml FILE)")
        ap.add_argument("graph2", help="second GraphML export")
    ap.add_argument("--json", action="store_true", help="print one JSON object instead of text tables")
    return ap


def table(headers, rows):
    """Text table: columns left aligned, a rule under the headers."""
    rows = [[str(x) for x in r] for r in rows]
    widths = [max([len(h)] + [len(r[i]) for r in rows]) for i, h in enumerate(headers)]
    line = lambda cells: "  ".join(c.ljust(w) for c, w in zip(cells, widths)).rstrip()  # noqa: E731
    return "\n".join([line(headers), line(["-" * w for w in widths])] + [line(r) for r in rows])


def ids_text(ids, limit=None):
    """State ids separated by spaces, "-" for none; beyond limit: "... (N in all)"."""
    ids = list(ids)
    if not ids:
        return "-"
    if limit is not None and len(ids) > limit:
        return " ".join(map(str, ids[:limit])) + f" ... ({len(ids)} in all)"
    return " ".join(map(str, ids))


def histogram_table(name, hist, total=None):
    """A histogram as a table: value, count (and percent of total)."""
    total = total if total is not None else sum(hist.values())
    return table([name, "states", "%"], [[k, n, f"{100 * n / total:.1f}"] for k, n in hist.items()])


def json_keys(obj):
    """obj with every dict key turned into a string (histograms have int keys)."""
    if isinstance(obj, dict):
        return {str(k): json_keys(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [json_keys(x) for x in obj]
    return obj


def emit(args, result, text):
    """Prints result as JSON (--json) or text(result)."""
    if args.json:
        json.dump(json_keys(result), sys.stdout, indent=1)
        sys.stdout.write("\n")
    else:
        sys.stdout.write(text(result).rstrip("\n") + "\n")


def run(main):
    """Calls main(); InputError -> one line on stderr, exit 1."""
    prog = os.path.basename(sys.argv[0])
    try:
        main()
    except InputError as e:
        sys.stderr.write(f"{prog}: error: {e}\n")
        sys.exit(1)
    except BrokenPipeError:  # `script | head`
        sys.stderr.close()
        sys.exit(0)

#!/usr/bin/env python3
"""Xiao & Ji §4 with cstate: the Figure 5 table for every pair and seed of datasets/manifest.json,
Figures 3 and 4 and a cost plot, written into paper/results/.

    python3 paper/run_experiments.py                       # everything, default budgets
    python3 paper/run_experiments.py --pairs cube_on_table --seeds 1 --max-depth 1

Python 3 standard library; matplotlib (Debian: python3-matplotlib) only for the figures
(--no-figures, or matplotlib absent: the tables are still written). See paper/README.md.
"""

import argparse
import concurrent.futures
import csv
import datetime
import json
import os
import platform
import re
import signal
import shutil
import subprocess
import sys
import tempfile
import threading
import zlib
import time
from fractions import Fraction

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

# Defaults: chosen so that the whole default run (93 seeds, figures included) takes at most
# about 20 minutes on one core of the development machine (paper/REPRODUCTION.md).
DEFAULT_MAX_DEPTH = 2
DEFAULT_MAX_STATES = 100
# Motion searches (relax calls) per run: a deterministic budget, so that a run that would
# take long (tight fits, whose states have thousands of LCN hypotheses that are not found)
# ends with a partial graph the same on every machine, not at the CPU limit.
DEFAULT_MAX_MOTION_SEARCHES = 3000
DEFAULT_CPU_LIMIT = 20  # CPU seconds per cstate run; a run beyond it is stopped and reported "cpu-limit"
DEFAULT_TIMEOUT = 600  # wall seconds per cstate run (a safety net on a loaded machine): "timeout"
DEFAULT_FIGURE3 = "wedge_on_table:0"
DEFAULT_FIGURE4 = "cube_in_corner:0,1"

CSV_COLUMNS = [
    "pair", "a", "b", "a_faces", "b_faces", "faces", "seed", "seed_cf", "pcs", "dof",
    "status", "states", "cfs", "edges", "expanded", "partial", "not_joined", "max_depth_reached",
    "hypotheses", "pruned", "pruned_convexity", "pruned_isolated", "pruned_unreachable", "pruned_orientation",
    "element_lps", "motion_searches", "found", "proved_infeasible", "not_found", "budget_stops",
    "joins_tried", "joins_proved", "certifications",
    "time_s", "ms_per_state", "time_pruning_s", "time_motion_s", "time_joining_s", "time_certifying_s",
    "wall_s", "cpu_s", "max_depth", "max_states", "max_motion_searches", "cpu_limit_s", "message",
]

TIME_RE = re.compile(r"time ([0-9.]+) s \(pruning ([0-9.]+) s, motion search ([0-9.]+) s, joining ([0-9.]+) s; "
                     r"of the last two, (\d+) certifications ([0-9.]+) s\)")


def log(msg):
    print(msg, file=sys.stderr, flush=True)


# ---------------------------------------------------------------------------------------------
# Selection


def parse_pcs_filter(text):
    """'1,2,3,4+' -> predicate on a seed's PC count."""
    if not text:
        return lambda n: True
    exact, at_least = set(), None
    for tok in text.split(","):
        tok = tok.strip()
        if not tok:
            continue
        if tok.endswith("+"):
            k = int(tok[:-1])
            at_least = k if at_least is None else min(at_least, k)
        else:
            exact.add(int(tok))
    return lambda n: n in exact or (at_least is not None and n >= at_least)


def select(manifest, pairs, pcs_filter, seed_names):
    by_name = {p["name"]: p for p in manifest["pairs"]}
    if pairs:
        unknown = [n for n in pairs if n not in by_name]
        if unknown:
            raise SystemExit("run_experiments: unknown pair(s): " + ", ".join(unknown)
                             + " (see datasets/manifest.json)")
        chosen = [by_name[n] for n in pairs]
    else:
        chosen = manifest["pairs"]
    jobs = []
    for p in chosen:
        for k, s in enumerate(p["seeds"]):
            if not pcs_filter(s["pcs"]):
                continue
            if seed_names and s["name"] not in seed_names:
                continue
            jobs.append((p, k, s))
    return jobs


def parse_pick(text, n_seeds_wanted):
    """'pair:i' or 'pair:i,j' -> (pair, [i, j])."""
    pair, _, idx = text.partition(":")
    ids = [int(x) for x in idx.split(",") if x.strip()] if idx else list(range(n_seeds_wanted))
    if len(ids) != n_seeds_wanted:
        raise SystemExit(f"run_experiments: '{text}' must name {n_seeds_wanted} seed index(es): PAIR:I[,J]")
    return pair, ids


# ---------------------------------------------------------------------------------------------
# Running cstate


class Runner:
    def __init__(self, args, workdir):
        self.args = args
        self.workdir = workdir
        self.cache = {}
        self.lock = threading.Lock()

    def model(self, rel):
        return os.path.join(self.args.datasets, rel)

    def gcr_command(self, pair, seed, out_json):
        cmd = [self.args.cstate, "gcr", self.model(pair["a"]), self.model(pair["b"]), "--seed", seed["pose"],
               "-o", out_json, "--max-depth", str(self.args.max_depth), "--max-states", str(self.args.max_states),
               "--max-motion-searches", str(self.args.max_motion_searches)]
        return cmd

    def gcr(self, pair, k):
        """Grows the GCR graph of seed k of pair; returns a dict (graph path, summary, times)."""
        key = (pair["name"], k)
        with self.lock:
            if key in self.cache:
                return self.cache[key]
        seed = pair["seeds"][k]
        out_json = os.path.join(self.workdir, f"{pair['name']}.{k}.json")
        cmd = self.gcr_command(pair, seed, out_json)
        res = run(cmd, (self.args.cpu_limit, self.args.timeout), label=f"{pair['name']} / {seed['name']}")
        res["graph"] = out_json if res["status"] == "ok" else None
        res["command"] = display_command(cmd).replace(out_json, "G.json")
        with self.lock:
            self.cache[key] = res
        return res


def run(cmd, limits, label=None):
    """Runs cmd under limits = (cpu seconds or None, wall seconds or None); cstate's own progress
    lines (stderr, every 5 s) are forwarded, prefixed by label. Returns status ok / error /
    cpu-limit / timeout, the wall and CPU seconds, cstate's stdout and its error message."""
    cpu_limit, wall_limit = limits

    if cpu_limit:  # through the shell's ulimit (preexec_fn is unsafe with threads); exec keeps the pid
        cmd = ["sh", "-c", 'ulimit -S -t "$0" && exec "$@"', str(max(1, int(round(cpu_limit))))] + list(cmd)
    t0 = time.monotonic()
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    with LIVE_LOCK:
        LIVE.add(p)
    out, err = [], []
    killed = threading.Event()

    def read_out():
        out.append(p.stdout.read())

    def read_err():
        for line in p.stderr:
            err.append(line)
            if label and line.startswith("cstate: ") and "error" not in line:
                log(f"    {label}: {line.rstrip()}  [{time.monotonic() - t0:.0f} s]")

    def watchdog():
        if not done.wait(wall_limit):
            killed.set()
            p.kill()

    done = threading.Event()
    threads = [threading.Thread(target=read_out, daemon=True), threading.Thread(target=read_err, daemon=True)]
    if wall_limit:
        threading.Thread(target=watchdog, daemon=True).start()
    for t in threads:
        t.start()
    _, status, usage = os.wait4(p.pid, 0)  # the child's own CPU time (safe with several jobs)
    done.set()
    with LIVE_LOCK:
        LIVE.discard(p)
    p.returncode = os.waitstatus_to_exitcode(status)
    for t in threads:
        t.join()
    wall = time.monotonic() - t0
    cpu = usage.ru_utime + usage.ru_stime
    stdout, stderr = "".join(out), "".join(err)
    base = {"wall_s": wall, "cpu_s": cpu, "stdout": stdout}
    if killed.is_set():
        return dict(base, status="timeout", message=f"killed after {wall_limit:g} s of wall time (--timeout)")
    if p.returncode in (-signal.SIGXCPU, -signal.SIGKILL) and cpu_limit and cpu >= 0.9 * cpu_limit:
        return dict(base, status="cpu-limit", message=f"stopped after {cpu_limit:g} s of CPU time (--cpu-limit)")
    if p.returncode != 0:
        lines = [l for l in stderr.splitlines() if l.startswith("cstate: error") or "internal error" in l]
        msg = lines[-1] if lines else (stderr.strip().splitlines() or [""])[-1]
        return dict(base, status="error", message=f"exit {p.returncode}: {msg}")
    return dict(base, status="ok", message="")


LIVE, LIVE_LOCK = set(), threading.Lock()  # running cstate processes, killed if the script is stopped


def kill_live():
    with LIVE_LOCK:
        for p in LIVE:
            try:
                p.kill()
            except OSError:
                pass


def display_command(cmd):
    rel = []
    for c in cmd:
        if os.path.isabs(c) and c.startswith(ROOT + os.sep):
            c = os.path.relpath(c, ROOT)
        rel.append(c if re.fullmatch(r"[A-Za-z0-9_./=,:+-]+", c) else "'" + c.replace("'", "'\\''") + "'")
    return " ".join(rel)


def parse_times(summary):
    m = TIME_RE.search(summary)
    if not m:
        return None
    return {"time_s": float(m.group(1)), "time_pruning_s": float(m.group(2)), "time_motion_s": float(m.group(3)),
            "time_joining_s": float(m.group(4)), "time_certifying_s": float(m.group(6))}


def row_of(pair, k, seed, res, manifest, args):
    faces = face_counts(manifest)
    row = {c: "" for c in CSV_COLUMNS}
    row.update({
        "pair": pair["name"], "a": os.path.basename(pair["a"]), "b": os.path.basename(pair["b"]),
        "a_faces": faces[pair["a"]], "b_faces": faces[pair["b"]], "faces": faces[pair["a"]] + faces[pair["b"]],
        "seed": seed["name"], "seed_cf": seed["cf"], "pcs": seed["pcs"], "status": res["status"],
        "wall_s": round(res["wall_s"], 3), "cpu_s": round(res["cpu_s"], 3), "max_depth": args.max_depth, "max_states": args.max_states,
        "max_motion_searches": args.max_motion_searches,
        "cpu_limit_s": args.cpu_limit, "message": res["message"],
    })
    row["command"] = res.get("command", "")
    if res["status"] != "ok":
        return row
    with open(res["graph"]) as f:
        g = json.load(f)
    nodes, st = g["nodes"], g["stats"]
    seed_nodes = [n for n in nodes if n.get("seed")]
    row["dof"] = seed_nodes[0]["dof"] if seed_nodes else ""
    row["states"] = len(nodes)
    row["cfs"] = len({n["text"] for n in nodes})
    row["edges"] = len(g["edges"])
    row["expanded"] = sum(1 for n in nodes if n.get("expanded"))
    row["partial"] = row["expanded"] < row["states"]
    row["not_joined"] = sum(1 for n in nodes if n.get("not_joined"))
    row["max_depth_reached"] = max((n.get("depth", 0) for n in nodes), default=0)
    for key in ["hypotheses", "pruned_convexity", "pruned_isolated", "pruned_unreachable", "pruned_orientation", "element_lps",
                "motion_searches", "found", "proved_infeasible", "not_found", "budget_stops", "joins_tried",
                "joins_proved", "certifications"]:
        row[key] = st.get(key, "")
    row["pruned"] = (st["pruned_convexity"] + st["pruned_isolated"] + st["pruned_unreachable"] +
                     st.get("pruned_orientation", 0))
    times = parse_times(res["stdout"])
    if times is None:
        row["status"] = "error"
        row["message"] = "no 'time ... s' line in the summary"
        return row
    row.update({k2: round(v, 3) for k2, v in times.items()})
    row["ms_per_state"] = round(1000.0 * times["time_s"] / max(1, row["states"]), 3)
    return row


_faces_cache = {}


def face_counts(manifest):
    if not _faces_cache:
        for m in manifest["models"].values():
            _faces_cache[m["file"]] = m["faces"]
    return _faces_cache


# ---------------------------------------------------------------------------------------------
# Environment (for the JSON, the Markdown and REPRODUCTION.md)


def sh(cmd):
    try:
        return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
                              cwd=ROOT).stdout.strip()
    except OSError:
        return ""


def environment(args, argv):
    cpu = ""
    for line in sh(["lscpu"]).splitlines():
        if line.startswith("Model name:"):
            cpu = line.split(":", 1)[1].strip()
    cgal = ""
    try:
        with open("/usr/include/CGAL/version.h") as f:
            m = re.search(r'#define CGAL_VERSION\s+(\S+)', f.read())
            cgal = m.group(1) if m else ""
    except OSError:
        pass
    debian = ""
    try:
        with open("/etc/debian_version") as f:
            debian = f.read().strip()
    except OSError:
        pass
    commit = sh(["git", "rev-parse", "HEAD"])
    dirty = bool(sh(["git", "status", "--porcelain", "--untracked-files=no"]))
    return {
        "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        "git_commit": commit + (" (with uncommitted changes)" if dirty else ""),
        "gxx": (sh(["g++", "--version"]).splitlines() or [""])[0],
        "cgal": cgal,
        "debian": debian,
        "cpu": cpu,
        "cores": os.cpu_count(),
        "python": platform.python_version(),
        "command": "python3 paper/run_experiments.py" + ("" if not argv else " " + " ".join(argv)),
        "budgets": {"max_depth": args.max_depth, "max_states": args.max_states,
                    "max_motion_searches": args.max_motion_searches, "cpu_limit_s": args.cpu_limit,
                    "timeout_s": args.timeout,
                    "jobs": args.jobs},
    }


# ---------------------------------------------------------------------------------------------
# Outputs: CSV, JSON, Markdown


def write_tables(rows, env, out):
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "figure5.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_COLUMNS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: (str(v).lower() if isinstance(v, bool) else v) for k, v in r.items()})
    with open(os.path.join(out, "figure5.json"), "w") as f:
        json.dump({"format": "cstate-figure5/1", "environment": env, "columns": CSV_COLUMNS, "rows": rows}, f,
                  indent=1)
        f.write("\n")
    with open(os.path.join(out, "figure5.md"), "w") as f:
        f.write(markdown(rows, env))


def md_table(rows):
    head = ("| pair | faces A+B | seed CF | #PC | DOF | states | CFs | edges | expanded | hyp. | pruned conv/iso/unr/ori "
            "| searches found/infeas/not | joins tried/proved | time s | ms/state |\n")
    head += "|" + "---|" * 15 + "\n"
    lines = []
    for r in rows:
        if r["status"] != "ok":
            lines.append(f"| {r['pair']} | {r['a_faces']}+{r['b_faces']} | `{r['seed_cf']}` | {r['pcs']} | "
                         f"| **{r['status']}** | | | | | | | | {r['cpu_s']:.1f} (CPU) | |")
            continue
        exp = f"{r['expanded']} of {r['states']}" + (" (partial)" if r["partial"] else "")
        cf = r["seed_cf"] if len(r["seed_cf"]) <= 40 else r["seed_cf"][:37] + "..."
        lines.append(
            f"| {r['pair']} | {r['a_faces']}+{r['b_faces']} | `{cf}` | {r['pcs']} | {r['dof']} | {r['states']} | "
            f"{r['cfs']} | {r['edges']} | {exp} | {r['hypotheses']} | {r['pruned_convexity']}/{r['pruned_isolated']}/"
            f"{r['pruned_unreachable']}/{r['pruned_orientation']} | {r['found']}/{r['proved_infeasible']}/{r['not_found']} | "
            f"{r['joins_tried']}/{r['joins_proved']} | {r['time_s']:.2f} | {r['ms_per_state']:.1f} |")
    return head + "\n".join(lines) + "\n"


def pc_group(n):
    return str(n) if n <= 3 else "4+"


def group_summary(rows):
    """Per PC group of the seed: count, min / median / max of states and time."""
    out = "| seed #PC | runs | states min / median / max | time s min / median / max | partial | failed |\n"
    out += "|---|---|---|---|---|---|\n"
    for grp in ["1", "2", "3", "4+"]:
        rs = [r for r in rows if pc_group(r["pcs"]) == grp]
        if not rs:
            continue
        ok = [r for r in rs if r["status"] == "ok"]
        def mmm(key):
            v = sorted(r[key] for r in ok)
            if not v:
                return "-"
            med = v[len(v) // 2] if len(v) % 2 else (v[len(v) // 2 - 1] + v[len(v) // 2]) / 2
            fmt = (lambda x: f"{x:g}") if key == "states" else (lambda x: f"{x:.2f}")
            return f"{fmt(v[0])} / {fmt(med)} / {fmt(v[-1])}"
        out += (f"| {grp} | {len(rs)} | {mmm('states')} | {mmm('time_s')} | "
                f"{sum(1 for r in ok if r['partial'])} | {len(rs) - len(ok)} |\n")
    return out


def markdown(rows, env):
    ok = [r for r in rows if r["status"] == "ok"]
    total = sum(r["time_s"] for r in ok)
    s = "# Figure 5 with cstate (generated by paper/run_experiments.py)\n\n"
    s += f"- command: `{env['command']}`\n"
    b = env["budgets"]
    s += (f"- budgets: `--max-depth {b['max_depth']} --max-states {b['max_states']} "
          f"--max-motion-searches {b.get('max_motion_searches')}` per seed, "
          f"{b['cpu_limit_s']:g} s of CPU time per run ({b['timeout_s']:g} s wall)\n")
    s += f"- date {env['date']}, commit {env['git_commit']}\n"
    s += f"- {env['cpu']} ({env['cores']} cores), {env['gxx']}, CGAL {env['cgal']}, Debian {env['debian']}\n"
    s += (f"- {len(rows)} runs, {len(ok)} ok; growth time {total:.1f} s in all; "
          f"{sum(1 for r in ok if r['partial'])} graphs partial (a budget stopped them: "
          "\"expanded X of Y\" with X < Y)\n\n")
    s += ("Columns: states and CFs in the GCR graph (free space included), certified edges, states expanded, "
          "hypotheses, pruned by the convexity / isolated-region / unreachable filters, motion searches "
          "found / proved infeasible / not found, identity checks tried / proved, growth time (the summary's "
          "`time X s`) and ms per state.\n\n")
    s += group_summary(rows) + "\n"
    s += md_table(rows)
    bad = [r for r in rows if r["status"] != "ok"]
    if bad:
        s += "\nRuns that did not finish:\n\n"
        for r in bad:
            s += f"- {r['pair']} / {r['seed']}: {r['status']}: {r['message']}\n  `{r['command']}`\n"
    return s


def update_reproduction(path, rows, env):
    """Rewrites the generated block of REPRODUCTION.md (between the two markers)."""
    begin, end = "<!-- BEGIN GENERATED by paper/run_experiments.py -->", "<!-- END GENERATED -->"
    try:
        with open(path) as f:
            text = f.read()
    except OSError:
        return False
    i, j = text.find(begin), text.find(end)
    if i < 0 or j < i:
        return False
    b = env["budgets"]
    ok = [r for r in rows if r["status"] == "ok"]
    block = (f"{begin}\n\n"
             f"Run {env['date']}: `{env['command']}` — commit {env['git_commit']}; {env['cpu']}, {env['cores']} "
             f"cores; {env['gxx']}; CGAL {env['cgal']}; Debian {env['debian']}; Python {env['python']}. Budgets "
             f"`--max-depth {b['max_depth']} --max-states {b['max_states']} --max-motion-searches "
             f"{b.get('max_motion_searches')}`, {b['cpu_limit_s']:g} s CPU per run, "
             f"{b['jobs']} job(s). {len(ok)} of {len(rows)} runs finished; growth time "
             f"{sum(r['time_s'] for r in ok):.1f} s, wall time of the whole run {env.get('total_wall_s', 0):.0f} s.\n\n"
             + group_summary(rows) + "\n" + md_table(rows) + f"\n{end}")
    with open(path, "w") as f:
        f.write(text[:i] + block + text[j + len(end):])
    return True


# ---------------------------------------------------------------------------------------------
# Geometry for the figures (floats only for drawing)


def read_off(path):
    with open(path) as f:
        toks = []
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line:
                toks.append(line.split())
    assert toks[0][0] == "OFF"
    nv, nf = int(toks[1][0]), int(toks[1][1])
    verts = [tuple(float(Fraction(x)) for x in toks[2 + i][:3]) for i in range(nv)]
    faces = []
    for i in range(nf):
        t = toks[2 + nv + i]
        k = int(t[0])
        faces.append([int(x) for x in t[1:1 + k]])
    return verts, faces


def rotate(q, p):
    w, x, y, z = q
    n = (w * w + x * x + y * y + z * z) ** 0.5
    w, x, y, z = w / n, x / n, y / n, z / n
    # R(q) p for the unit quaternion (w, x, y, z)
    px, py, pz = p
    r = [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
         [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
         [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]
    return tuple(r[i][0] * px + r[i][1] * py + r[i][2] * pz for i in range(3))


def place(verts, pose):
    q = [float(Fraction(v)) for v in pose["q"]]
    t = [float(Fraction(v)) for v in pose["t"]]
    return [tuple(a + b for a, b in zip(rotate(q, v), t)) for v in verts]


def clip_polygon(poly, lo, hi):
    """Sutherland-Hodgman against the box [lo, hi] (for drawing large B faces near A only)."""
    for axis in range(3):
        for bound, keep in ((lo[axis], lambda v, b: v >= b), (hi[axis], lambda v, b: v <= b)):
            out = []
            n = len(poly)
            for i in range(n):
                p, c = poly[i - 1], poly[i]
                pin, cin = keep(p[axis], bound), keep(c[axis], bound)
                if cin:
                    if not pin:
                        out.append(intersect(p, c, axis, bound))
                    out.append(c)
                elif pin:
                    out.append(intersect(p, c, axis, bound))
            poly = out
            if not poly:
                return []
    return poly


def intersect(p, c, axis, bound):
    s = (bound - p[axis]) / (c[axis] - p[axis])
    return tuple(p[i] + s * (c[i] - p[i]) for i in range(3))


def draw_scene(ax, a_mesh, b_mesh, pose, title):
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    av = place(a_mesh[0], pose)
    a_polys = [[av[i] for i in f] for f in a_mesh[1]]
    lo = [min(p[i] for p in av) for i in range(3)]
    hi = [max(p[i] for p in av) for i in range(3)]
    size = max(h - l for l, h in zip(lo, hi))
    c = [(l + h) / 2 for l, h in zip(lo, hi)]
    half = 0.5 * size + 0.6 * size
    blo, bhi = [x - half for x in c], [x + half for x in c]
    b_polys = [p for p in (clip_polygon([b_mesh[0][i] for i in f], blo, bhi) for f in b_mesh[1]) if len(p) >= 3]
    ax.add_collection3d(Poly3DCollection(b_polys, facecolor=(0.75, 0.75, 0.78, 0.55), edgecolor=(0.4, 0.4, 0.45),
                                         linewidth=0.3))
    ax.add_collection3d(Poly3DCollection(a_polys, facecolor=(0.95, 0.55, 0.2, 0.9), edgecolor=(0.3, 0.15, 0.0),
                                         linewidth=0.4))
    ax.set_xlim(blo[0], bhi[0])
    ax.set_ylim(blo[1], bhi[1])
    ax.set_zlim(blo[2], bhi[2])
    ax.set_box_aspect((1, 1, 1), zoom=1.35)
    ax.view_init(elev=22, azim=-58)
    ax.set_axis_off()
    ax.set_title(title, fontsize=6.5, pad=-2)


# ---------------------------------------------------------------------------------------------
# Figures


def layered_positions(ids, layer_of, order_key=None):
    layers = {}
    for v in ids:
        layers.setdefault(layer_of[v], []).append(v)
    pos = {}
    for d, vs in layers.items():
        vs.sort(key=order_key or (lambda v: v))
        n = len(vs)
        for i, v in enumerate(vs):
            pos[v] = ((i + 0.5) / n, -d)
    return pos


def pick_states(nodes, count):
    """The seed and states spread over depths and PC counts (distinct CF types first)."""
    chosen = [n["id"] for n in nodes if n.get("seed")][:1]
    seen_types = set()
    by_depth = {}
    for n in nodes:
        if n["id"] not in chosen and n["cf"]:
            by_depth.setdefault(n["depth"], []).append(n)
    order = []
    for d in sorted(by_depth):
        for n in by_depth[d]:
            sig = (d, len(n["cf"]), tuple(sorted(pc["type"] for pc in n["cf"])))
            if sig not in seen_types:
                seen_types.add(sig)
                order.append(n["id"])
    # round robin over depths
    per_depth = {}
    for v in order:
        per_depth.setdefault(nodes[v]["depth"], []).append(v)
    while len(chosen) < count and any(per_depth.values()):
        for d in sorted(per_depth):
            if per_depth[d] and len(chosen) < count:
                chosen.append(per_depth[d].pop(0))
    free = [n["id"] for n in nodes if not n["cf"]]
    if free and len(chosen) < count + 1:
        chosen.append(free[0])
    return chosen


def figure3(graph_path, pair, datasets, out_path, pics=8):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    with open(graph_path) as f:
        g = json.load(f)
    nodes = g["nodes"]
    a_mesh = read_off(os.path.join(datasets, pair["a"]))
    b_mesh = read_off(os.path.join(datasets, pair["b"]))
    ids = [n["id"] for n in nodes]
    depth = {n["id"]: n["depth"] for n in nodes}
    pos = layered_positions(ids, depth, order_key=lambda v: (len(nodes[v]["cf"]) == 0, nodes[v]["text"]))
    chosen = pick_states(nodes, pics - 1)
    fig = plt.figure(figsize=(12, 8.5))
    ax = fig.add_axes([0.07, 0.04, 0.88, 0.56])
    for e in g["edges"]:
        (x1, y1), (x2, y2) = pos[e["from"]], pos[e["to"]]
        ax.plot([x1, x2], [y1, y2], color=(0.55, 0.6, 0.7), linewidth=0.35, alpha=0.6, zorder=1)
    cmap = plt.get_cmap("viridis")
    dofs = [n["dof"] for n in nodes]
    sc = ax.scatter([pos[v][0] for v in ids], [pos[v][1] for v in ids], c=dofs, cmap=cmap, vmin=0, vmax=6,
                    s=[90 if nodes[v].get("seed") else 18 for v in ids],
                    marker="o", edgecolors=["red" if nodes[v].get("seed") else "none" for v in ids], zorder=2)
    for k, v in enumerate(chosen):
        ax.annotate(str(k + 1), pos[v], xytext=(4, 4), textcoords="offset points", fontsize=8, color="crimson",
                    weight="bold", zorder=3)
        ax.scatter([pos[v][0]], [pos[v][1]], s=60, facecolors="none", edgecolors="crimson", zorder=3)
    ax.set_yticks(sorted({-d for d in depth.values()}))
    ax.set_yticklabels([f"depth {-y:g}" for y in sorted({-d for d in depth.values()})])
    ax.set_xticks([])
    ax.set_xlim(-0.02, 1.02)
    for s in ("top", "right", "bottom"):
        ax.spines[s].set_visible(False)
    cb = fig.colorbar(sc, ax=ax, fraction=0.02, pad=0.01)
    cb.set_label("DOF")
    expanded = sum(1 for n in nodes if n.get("expanded"))
    ax.set_title(f"GCR graph of {os.path.basename(pair['a'])} on {os.path.basename(pair['b'])} from the seed "
                 f"{nodes[0]['text']}: {len(nodes)} states, {len(g['edges'])} edges, {expanded} expanded "
                 "(seed ringed red; numbered states drawn above)", fontsize=9)
    n = len(chosen)
    w = 0.94 / max(n, 1)
    for k, v in enumerate(chosen):
        sub = fig.add_axes([0.03 + k * w, 0.64, w, 0.33], projection="3d")
        txt = nodes[v]["text"] or "none (free space)"
        if len(txt) > 34:
            txt = txt[:31] + "..."
        draw_scene(sub, a_mesh, b_mesh, nodes[v]["pose"], f"{k + 1}: state {v}\n{txt}\nDOF {nodes[v]['dof']}")
    fig.savefig(out_path, dpi=110)
    plt.close(fig)


def merge_map(g1, g2, m):
    """For each node of the merged graph m: 'g1', 'g2' or 'both' (cstate merge appends g2's copies in order)."""
    n1 = len(g1["nodes"])
    origin = {v: "g1" for v in range(n1)}
    k = n1
    for s in g2["nodes"]:
        if k < len(m["nodes"]) and m["nodes"][k]["text"] == s["text"] and m["nodes"][k]["pose"] == s["pose"]:
            origin[k] = "g2"
            k += 1
            continue
        # joined to a g1 state of the same CF (all of them if several: cstate merge does not print which)
        for v in range(n1):
            if m["nodes"][v]["text"] == s["text"]:
                origin[v] = "both"
    for v in range(k, len(m["nodes"])):
        origin.setdefault(v, "g2")
    return origin


def figure4(runner, pair, k1, k2, out_path, graphs_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    r1, r2 = runner.gcr(pair, k1), runner.gcr(pair, k2)
    if r1["status"] != "ok" or r2["status"] != "ok":
        log(f"run_experiments: figure 4 skipped: a growth failed ({r1['message'] or r2['message']})")
        return None
    merged = os.path.join(runner.workdir, f"{pair['name']}.merged.json")
    cmd = [runner.args.cstate, "merge", runner.model(pair["a"]), runner.model(pair["b"]), r1["graph"], r2["graph"],
           "-o", merged]
    res = run(cmd, (runner.args.cpu_limit, runner.args.timeout), label="merge")
    if res["status"] != "ok":
        log(f"run_experiments: figure 4 skipped: merge failed: {res['message']}\n  {display_command(cmd)}")
        return None
    with open(r1["graph"]) as f:
        g1 = json.load(f)
    with open(r2["graph"]) as f:
        g2 = json.load(f)
    with open(merged) as f:
        m = json.load(f)
    origin = merge_map(g1, g2, m)
    nodes = m["nodes"]
    n = len(nodes)
    adj = {v: set() for v in range(n)}
    for e in m["edges"]:
        adj[e["from"]].add(e["to"])
        adj[e["to"]].add(e["from"])
    seeds = [v for v in range(n) if nodes[v].get("seed")]

    def bfs(src):
        d = {src: 0}
        frontier = [src]
        while frontier:
            nxt = []
            for u in frontier:
                for w in adj[u]:
                    if w not in d:
                        d[w] = d[u] + 1
                        nxt.append(w)
            frontier = nxt
        return d
    dist = [bfs(s) for s in seeds]
    inf = 10 ** 6
    layer = {v: min(d.get(v, inf) for d in dist) if dist else 0 for v in range(n)}
    maxl = max([l for l in layer.values() if l < inf], default=0)
    for v in layer:
        if layer[v] >= inf:
            layer[v] = maxl + 1
    side = {"g1": 0, "both": 1, "g2": 2}
    pos = layered_positions(range(n), layer, order_key=lambda v: (side[origin[v]], nodes[v]["text"]))
    fig, ax = plt.subplots(figsize=(12, 6.5))
    for e in m["edges"]:
        (x1, y1), (x2, y2) = pos[e["from"]], pos[e["to"]]
        ax.plot([x1, x2], [y1, y2], color=(0.6, 0.6, 0.65), linewidth=0.3, alpha=0.5, zorder=1)
    colours = {"g1": "tab:blue", "g2": "tab:orange", "both": "tab:green"}
    labels = {"g1": f"only in G1 (seed {g1['nodes'][0]['text']})", "g2": f"only in G2 (seed {g2['nodes'][0]['text']})",
              "both": "shared (a G2 state joined to a G1 state by a certified CF-compliant path)"}
    for o in ("g1", "g2", "both"):
        vs = [v for v in range(n) if origin[v] == o]
        ax.scatter([pos[v][0] for v in vs], [pos[v][1] for v in vs], c=colours[o], s=30 if o == "both" else 14,
                   edgecolors="black" if o == "both" else "none", linewidths=0.5, zorder=2,
                   label=f"{labels[o]}: {len(vs)}")
    ax.scatter([pos[v][0] for v in seeds], [pos[v][1] for v in seeds], marker="*", s=260, c="red", zorder=3,
               label="the two seeds")
    ax.set_yticks(sorted({-l for l in layer.values()}))
    ax.set_yticklabels([f"{-y:g}" for y in sorted({-l for l in layer.values()})])
    ax.set_ylabel("distance from the nearer seed")
    ax.set_xticks([])
    ax.legend(loc="lower center", fontsize=7.5, bbox_to_anchor=(0.5, -0.2), ncol=2, frameon=False)
    ax.set_title(f"Merging two GCR graphs of {os.path.basename(pair['a'])} / {os.path.basename(pair['b'])}: "
                 f"G1 {len(g1['nodes'])} states + G2 {len(g2['nodes'])} states -> {n} states, "
                 f"{len(m['edges'])} edges (cstate merge)", fontsize=9)
    fig.tight_layout()
    fig.savefig(out_path, dpi=110)
    plt.close(fig)
    os.makedirs(graphs_dir, exist_ok=True)
    for src, name in ((r1["graph"], f"figure4_{pair['name']}_{k1}.json"),
                      (r2["graph"], f"figure4_{pair['name']}_{k2}.json"),
                      (merged, f"figure4_{pair['name']}_merged.json")):
        shutil.copyfile(src, os.path.join(graphs_dir, name))
    return {"pair": pair["name"], "seeds": [k1, k2], "g1": len(g1["nodes"]), "g2": len(g2["nodes"]), "merged": n,
            "shared": sum(1 for v in origin.values() if v == "both"),
            "merge_command": display_command(cmd).replace(r1["graph"], "G1.json").replace(r2["graph"], "G2.json")
                                                 .replace(merged, "G.json"),
            "merge_wall_s": round(res["wall_s"], 3)}


def figure_cost(rows, out_path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ok = [r for r in rows if r["status"] == "ok"]
    stopped = [r for r in rows if r["status"] in ("cpu-limit", "timeout")]
    groups = ["1", "2", "3", "4+"]
    fig, axs = plt.subplots(2, 2, figsize=(11, 8))
    colours = {"1": "tab:blue", "2": "tab:orange", "3": "tab:green", "4+": "tab:red"}

    def xof(r, xkey):
        if xkey == "faces":
            return r["faces"]
        # PC groups side by side, spread a little so that the points do not hide each other
        return groups.index(pc_group(r["pcs"])) + 1 + 0.25 * (((zlib.crc32((r["pair"] + r["seed"]).encode()) % 1000) / 1000) - 0.5)

    for col, (xkey, xlabel) in enumerate((("faces", "faces of A + B"), ("pcs", "PCs of the seed CF"))):
        for row_i, (ykey, ylabel) in enumerate((("time_s", "growth time (s)"), ("ms_per_state", "ms per state"))):
            ax = axs[row_i][col]
            for grp, c in colours.items():
                rs = [r for r in ok if pc_group(r["pcs"]) == grp]
                if not rs:
                    continue
                full = [r for r in rs if not r["partial"]]
                part = [r for r in rs if r["partial"]]
                ax.scatter([xof(r, xkey) for r in full], [max(r[ykey], 1e-3) for r in full], c=c, s=22,
                           label=f"{grp} PC, complete")
                ax.scatter([xof(r, xkey) for r in part], [max(r[ykey], 1e-3) for r in part], facecolors="none",
                           edgecolors=c, s=22, label=f"{grp} PC, partial (budget)")
            if ykey == "time_s" and stopped:
                ax.scatter([xof(r, xkey) for r in stopped], [r["cpu_s"] for r in stopped], marker="x", c="grey",
                           s=22, label="stopped by the CPU limit (its CPU s)")
            if xkey == "faces":
                ax.set_xscale("log")
            else:
                ax.set_xticks(range(1, len(groups) + 1))
                ax.set_xticklabels(groups)
            ax.set_yscale("log")
            ax.set_xlabel(xlabel)
            ax.set_ylabel(ylabel)
            ax.grid(True, which="both", alpha=0.25)
    axs[0][0].legend(fontsize=7)
    fig.suptitle("cstate GCR growth cost per seed (budgets: see figure5.md; runs that stopped with an error are not shown)", fontsize=10)
    fig.tight_layout()
    fig.savefig(out_path, dpi=110)
    plt.close(fig)


def have_matplotlib():
    try:
        import matplotlib  # noqa: F401
        from mpl_toolkits.mplot3d import Axes3D  # noqa: F401
        return True
    except ImportError:
        return False


# ---------------------------------------------------------------------------------------------


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cstate", default=os.path.join(ROOT, "build", "app", "cstate"), help="the cstate program")
    ap.add_argument("--datasets", default=os.path.join(ROOT, "datasets"), help="folder of manifest.json")
    ap.add_argument("--out", default=os.path.join(HERE, "results"), help="output folder (default paper/results)")
    ap.add_argument("--pairs", default="", help="comma-separated pair names (default: every pair)")
    ap.add_argument("--seeds", default="", help="PC counts of the seeds to run, e.g. 1,2,3 or 4+ (default: all)")
    ap.add_argument("--seed-names", default="", help="comma-separated seed names (e.g. flat)")
    ap.add_argument("--max-depth", type=int, default=DEFAULT_MAX_DEPTH, help="cstate gcr --max-depth")
    ap.add_argument("--max-states", type=int, default=DEFAULT_MAX_STATES, help="cstate gcr --max-states")
    ap.add_argument("--max-motion-searches", type=int, default=DEFAULT_MAX_MOTION_SEARCHES,
                    help="cstate gcr --max-motion-searches (a deterministic budget per run)")
    ap.add_argument("--cpu-limit", type=float, default=DEFAULT_CPU_LIMIT,
                    help="CPU seconds per cstate run (0: none); beyond it the run is reported 'cpu-limit'")
    ap.add_argument("--timeout", type=float, default=DEFAULT_TIMEOUT,
                    help="wall seconds per cstate run (0: none); beyond it the run is reported 'timeout'")
    ap.add_argument("--jobs", type=int, default=1, help="cstate runs at once")
    ap.add_argument("--no-figures", action="store_true", help="tables only")
    ap.add_argument("--figure3", default=DEFAULT_FIGURE3, help="PAIR:SEED_INDEX of the Figure 3 graph")
    ap.add_argument("--figure4", default=DEFAULT_FIGURE4, help="PAIR:I,J: the two seeds merged in Figure 4")
    ap.add_argument("--reproduction", default=None,
                    help="REPRODUCTION.md whose generated block to rewrite (default: paper/REPRODUCTION.md when "
                         "--out is the default and every pair and seed ran)")
    args = ap.parse_args(argv)
    args.cstate = os.path.abspath(args.cstate)
    args.datasets = os.path.abspath(args.datasets)
    args.out = os.path.abspath(args.out)
    if not os.access(args.cstate, os.X_OK):
        raise SystemExit(f"run_experiments: no cstate program at {args.cstate} (build the 'cstate' target)")
    with open(os.path.join(args.datasets, "manifest.json")) as f:
        manifest = json.load(f)
    pairs = [p for p in args.pairs.split(",") if p.strip()]
    seed_names = {s for s in args.seed_names.split(",") if s.strip()}
    jobs = select(manifest, pairs, parse_pcs_filter(args.seeds), seed_names)
    if not jobs:
        raise SystemExit("run_experiments: no seed selected")
    figures = not args.no_figures
    if figures and not have_matplotlib():
        log("run_experiments: matplotlib is not installed (Debian: python3-matplotlib): figures skipped")
        figures = False

    env = environment(args, argv)
    t0 = time.monotonic()
    by_name = {p["name"]: p for p in manifest["pairs"]}
    with tempfile.TemporaryDirectory(prefix="cstate-paper-") as work:
        runner = Runner(args, work)
        rows = [None] * len(jobs)
        done = [0]
        lock = threading.Lock()
        pair_names = []
        for p, _, _ in jobs:
            if p["name"] not in pair_names:
                pair_names.append(p["name"])

        def one(i):
            p, k, s = jobs[i]
            res = runner.gcr(p, k)
            r = row_of(p, k, s, res, manifest, args)
            with lock:
                done[0] += 1
                el = time.monotonic() - t0
                extra = (f"{r['states']} states, {r['expanded']} expanded, {r['time_s']} s" if r["status"] == "ok"
                         else f"{r['status'].upper()}: {r['message']}")
                log(f"[{done[0]}/{len(jobs)}] pair {pair_names.index(p['name']) + 1} of {len(pair_names)} "
                    f"{p['name']} / {s['name']} ({s['pcs']} PC): {extra}  [elapsed {el:.0f} s]")
            rows[i] = r

        log(f"run_experiments: {len(jobs)} seeds of {len(pair_names)} pairs, --max-depth {args.max_depth} "
            f"--max-states {args.max_states} --max-motion-searches {args.max_motion_searches}, "
            f"{args.cpu_limit:g} s CPU per run, {args.jobs} job(s)")
        if args.jobs <= 1:
            for i in range(len(jobs)):
                one(i)
        else:
            with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as ex:
                list(ex.map(one, range(len(jobs))))

        os.makedirs(args.out, exist_ok=True)
        graphs_dir = os.path.join(args.out, "graphs")
        env["figures"] = {}
        if figures:
            if os.path.isdir(graphs_dir):
                shutil.rmtree(graphs_dir)
            try:
                name3, (k3,) = parse_pick(args.figure3, 1)
                p3 = by_name[name3]
                r3 = runner.gcr(p3, k3)
                if r3["status"] == "ok":
                    figure3(r3["graph"], p3, args.datasets, os.path.join(args.out, "figure3.png"))
                    os.makedirs(graphs_dir, exist_ok=True)
                    shutil.copyfile(r3["graph"], os.path.join(graphs_dir, f"figure3_{name3}_{k3}.json"))
                    env["figures"]["figure3"] = {"pair": name3, "seed": k3, "command": r3["command"]}
                    log("run_experiments: figure3.png")
                else:
                    log(f"run_experiments: figure 3 skipped: {r3['message']}")
                name4, (k1, k2) = parse_pick(args.figure4, 2)
                f4 = figure4(runner, by_name[name4], k1, k2, os.path.join(args.out, "figure4.png"), graphs_dir)
                if f4:
                    env["figures"]["figure4"] = f4
                    log("run_experiments: figure4.png")
                figure_cost(rows, os.path.join(args.out, "figure_cost.png"))
                log("run_experiments: figure_cost.png")
            except KeyError as e:
                raise SystemExit(f"run_experiments: unknown pair {e} in --figure3 / --figure4")
        env["total_wall_s"] = round(time.monotonic() - t0, 1)
        write_tables(rows, env, args.out)
        repro = args.reproduction
        if repro is None and args.out == os.path.join(HERE, "results") and not pairs and not args.seeds \
                and not seed_names:
            repro = os.path.join(HERE, "REPRODUCTION.md")
        if repro and update_reproduction(repro, rows, env):
            log(f"run_experiments: updated the generated block of {repro}")
    bad = [r for r in rows if r["status"] != "ok"]
    log(f"run_experiments: {len(rows) - len(bad)} of {len(rows)} runs ok, {env['total_wall_s']:.0f} s; "
        f"results in {args.out}")
    return 0


if __name__ == "__main__":
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))
    try:
        sys.exit(main())
    finally:
        kill_live()

#!/usr/bin/python3
"""The speed table of docs/speed-targets.md: every benchmarked row, for one or
more builds of eigenhand, run one after the other on the same machine.

    /usr/bin/python3 tools/bench/speed_table.py [--label NAME=TREE ...] [--out F.md]

Each TREE is a source tree with its Release build in TREE/build (the
`eigenhand` binary). Without --label the current tree is measured alone.
Rows (each printed as it finishes, the markdown table at the end):

  analyze     `bench analyze --seconds 2 --threads 1`: per-grasp QPs per second
  candidates  `bench candidates -n 100 --threads 1`: ms per candidate, all objects
  sweep       `sweep examples/sweep-sdm4f.yaml --threads 2 --no-search`: wall seconds
  pool-load   `bench pool-load`: MB/s and peak RSS over the file size
  optimize    `bench optimize --sizes 20000 --backends ipm`: build + solve seconds
  main job    `optimize` (no arguments): wall seconds with its plot and with --no-plot
  anneal      `bench anneal`: CPU microseconds per iteration over the five objects
  validate    `validate --table -n 20 --threads 2 --timings`: MuJoCo over analysis,
              the sums of their per-candidate times over the touched candidates

Nothing here asserts: it reports. Wall times move with whatever else runs.
"""
import argparse
import csv
import os
import re
import subprocess
import sys
import tempfile
import time


def run(binary, args, cwd):
    """Runs the binary; returns (stdout + stderr, wall seconds). Exits on failure."""
    t0 = time.monotonic()
    p = subprocess.run([binary] + args, cwd=cwd, capture_output=True, text=True)
    wall = time.monotonic() - t0
    if p.returncode != 0:
        sys.exit(f"speed_table: {binary} {' '.join(args)} failed ({p.returncode}):\n{p.stderr[-2000:]}")
    return p.stdout + p.stderr, wall


def table_rows(text, header_word):
    """The whitespace-split rows of the table whose header line starts with header_word."""
    lines = text.splitlines()
    for i, line in enumerate(lines):
        if line.split()[:1] == [header_word]:
            out = []
            for row in lines[i + 1:]:
                cells = row.split()
                if not cells or not re.match(r"^[\w.-]+$", cells[0]):
                    break
                out.append(cells)
            return out
    sys.exit(f"speed_table: no table headed '{header_word}' in:\n{text[-2000:]}")


def analyze(b, tree, tmp):
    rows = {r[0]: r for r in table_rows(run(b, ["bench", "analyze", "--seconds", "2", "--threads", "1"], tree)[0], "model")}
    p, s = rows["pcwf"], rows["soft"]
    us = lambda r: 1e6 / float(r)
    return (f"pcwf {int(p[3]):,}/s ({us(p[3]):.1f} us), blocks + QP {int(p[4]):,}/s; "
            f"soft {int(s[3]):,}/s ({us(s[3]):.1f} us), blocks + QP {int(s[4]):,}/s")


def candidates(b, tree, tmp):
    rows = {r[0]: r for r in table_rows(run(b, ["bench", "candidates", "-n", "100", "--threads", "1"], tree)[0], "object")}
    a = rows["all"]
    return f"{float(a[3]):.2f} ms mean, median {float(a[4]):.2f}, stable {float(a[6]):.2f}"


def sweep(b, tree, tmp):
    out = os.path.join(tmp, "sweep")
    _, wall = run(b, ["sweep", "examples/sweep-sdm4f.yaml", "--threads", "2", "--no-search", "--no-plots", "-q", "-o", out], tree)
    return f"{wall:.1f} s"


def pool_load(b, tree, tmp):
    r = table_rows(run(b, ["bench", "pool-load"], tree)[0], "grasps")[0]
    return f"{float(r[2]):.2f} s, {float(r[3]):.1f} MB/s, peak {float(r[4]):.0f} MB ({float(r[6]):.2f}x the file)"


def optimize(b, tree, tmp):
    r = table_rows(run(b, ["bench", "optimize", "--sizes", "20000", "--backends", "ipm"], tree)[0], "grasps")[0]
    build, solve = float(r[3]), float(r[4])
    return f"{build:.2f} s build + {solve:.2f} s solve = {build + solve:.2f} s ({r[7]} iterations, {r[8]})"


def main_job(b, tree, tmp):
    _, with_plot = run(b, ["optimize", "-q", "-o", os.path.join(tmp, "main1")], tree)
    _, no_plot = run(b, ["optimize", "-q", "--no-plot", "-o", os.path.join(tmp, "main2")], tree)
    return f"{with_plot:.3f} s with its plot, {no_plot:.3f} s with --no-plot"


def anneal(b, tree, tmp):
    text = run(b, ["bench", "anneal"], tree)[0]
    values = []
    for line in text.splitlines():
        cells = line.split()
        if len(cells) in (7, 8) and re.match(r"^[a-z][\w-]*$", cells[0]) and cells[-1].endswith("%"):
            values.append(float(cells[4]))
    if not values:
        sys.exit(f"speed_table: no annealing rows in:\n{text[-2000:]}")
    return f"{min(values):.1f}-{max(values):.1f} CPU us per iteration"


def validate(b, tree, tmp):
    path = os.path.join(tmp, "validate.csv")
    run(b, ["validate", "--table", "-n", "20", "--threads", "2", "--timings", "-q", "--csv", path], tree)
    qs = mj = 0.0
    with open(path) as f:
        for r in csv.DictReader(f):
            if r["touched"] == "1" and r["mujoco_seconds"]:
                qs += float(r["quasistatic_seconds"])
                mj += float(r["mujoco_seconds"])
    return f"{mj / qs:.0f}x (analysis {qs:.2f} s, MuJoCo {mj:.1f} s)"


ROWS = [
    ("per-grasp equilibrium QP, 4 contacts, k = 8 (`bench analyze`, 1 thread)", analyze),
    ("closing + analysis per candidate, SDM hand (`bench candidates`, 1 thread)", candidates),
    ("sweep, 50 cells x 2,000 candidates, `--threads 2 --no-search`", sweep),
    ("pool parsing, 50 MB pool (`bench pool-load`)", pool_load),
    ("design QP, 20,000 grasps, IPM (`bench optimize`)", optimize),
    ("main job (`optimize`, default backend)", main_job),
    ("SA planner iteration (`bench anneal`)", anneal),
    ("analysis vs MuJoCo rollout (`validate --table -n 20`)", validate),
]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--label", action="append", default=[], help="NAME=TREE: a build to measure (repeat; in order)")
    ap.add_argument("--rows", nargs="*", help="only these rows (analyze candidates sweep pool-load optimize main anneal validate)")
    ap.add_argument("--out", help="also write the markdown table to this file")
    a = ap.parse_args()
    builds = [tuple(l.split("=", 1)) for l in a.label] or [("this tree", os.getcwd())]
    keys = ["analyze", "candidates", "sweep", "pool-load", "optimize", "main", "anneal", "validate"]
    wanted = set(a.rows or keys)
    unknown = wanted - set(keys)
    if unknown:
        sys.exit(f"speed_table: unknown rows {sorted(unknown)}; known: {' '.join(keys)}")
    load_before = os.getloadavg()[0]
    results = {}
    with tempfile.TemporaryDirectory(prefix="eigenhand-speed-") as tmp:
        for key, (title, fn) in zip(keys, ROWS):
            if key not in wanted:
                continue
            for name, tree in builds:
                binary = os.path.join(os.path.abspath(tree), "build", "eigenhand")
                work = os.path.join(tmp, f"{key}-{len(results)}")
                os.mkdir(work)
                results[(key, name)] = fn(binary, os.path.abspath(tree), work)
                print(f"{key:10s} {name:12s} {results[(key, name)]}", flush=True)
    lines = ["| work | " + " | ".join(n for n, _ in builds) + " |", "|---" * (len(builds) + 1) + "|"]
    for key, (title, _) in zip(keys, ROWS):
        if key in wanted:
            lines.append(f"| {title} | " + " | ".join(results[(key, n)] for n, _ in builds) + " |")
    text = "\n".join(lines) + f"\n\n({os.cpu_count()} cores, load average {load_before:.1f} when the run began)\n"
    print(text)
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Per-grasp analysis through Python against the C++ call on the same grasps.

  PYTHONPATH=build/python /usr/bin/python3 tools/bench/python_analyze.py [--grasps 10000] [--threads 1] [--repeats 3]
      [--pool pools/household-2f.yaml]

The pool is a shipped gripper2f pool's grasps (--pool) repeated (fresh ids) up to
--grasps, built in memory with eigenhand.Pool.from_arrays. Three times are
reported, each the best of --repeats runs: the C++ pool analysis alone
(analysis::analyze_pool, timed inside the extension), eigenhand.analyze (the
same call plus the result's arrays), and building the pool from arrays. A
benchmark, not a test: nothing fails when a figure moves.
"""
import argparse
import os
import pathlib
import sys
import time

import numpy as np

import eigenhand
from eigenhand import _eigenhand

ROOT = pathlib.Path(__file__).resolve().parents[2]


def repeated_arrays(design, path, grasps):
    pool = eigenhand.load_pool(path, design)
    copies = -(-grasps // len(pool))
    counts = np.diff(pool.contact_offsets)
    n = len(pool)
    keep = grasps
    per = np.tile(counts, copies)[:keep]
    contacts = int(per.sum())
    return dict(
        joints=np.tile(pool.postures, (copies, 1))[:keep],
        contact_offsets=np.concatenate([[0], np.cumsum(per)]),
        links=(pool.contact_links * copies)[:contacts],
        positions=np.tile(pool.contact_positions, (copies, 1))[:contacts],
        normals=np.tile(pool.contact_normals, (copies, 1))[:contacts],
        friction=np.tile(pool.contact_friction, copies)[:contacts],
        model=(pool.contact_models * copies)[:contacts],
        torsion=np.tile(pool.contact_torsion, copies)[:contacts],
        object_origins=np.tile(pool.object_origins, (copies, 1))[:keep],
        ids=[f"{i}-{c}" for c in range(copies) for i in pool.ids][:keep],
        objects=(pool.objects * copies)[:keep],
        friction_edges=pool.friction_edges,
    ), n


def best_of(repeats, f):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        value = f()
        times.append(time.perf_counter() - t0)
    return min(times), value


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--grasps", type=int, default=10000)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--pool", default=str(ROOT / "pools" / "household-2f.yaml"), help="a gripper2f pool to repeat")
    a = ap.parse_args()
    design = eigenhand.load_design(ROOT / "designs" / "gripper2f")
    arrays, n = repeated_arrays(design, a.pool, a.grasps)
    build, pool = best_of(a.repeats, lambda: eigenhand.Pool.from_arrays(design, **arrays))
    cxx = min(_eigenhand._analyze_seconds(design, pool, a.threads) for _ in range(a.repeats))
    py, result = best_of(a.repeats, lambda: eigenhand.analyze(design, pool, threads=a.threads))
    print(f"python_analyze: {len(pool)} grasps ({int(pool.contact_offsets[-1])} contacts; the {n} of {os.path.basename(a.pool)} "
          f"repeated), {a.threads} thread(s), best of {a.repeats}, {os.cpu_count()} cores")
    print(f"  C++ analyze_pool        {cxx:8.3f} s  {1e6 * cxx / len(pool):7.1f} us/grasp")
    print(f"  eigenhand.analyze       {py:8.3f} s  {1e6 * py / len(pool):7.1f} us/grasp  ({py / cxx:.2f}x the C++ call)")
    print(f"  Pool.from_arrays        {build:8.3f} s  {1e6 * build / len(pool):7.1f} us/grasp")
    print(f"  verdicts: {result.counts}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Plots per_grasp.csv of `eigenhand optimize` as the thesis' Figure 6.7:
each grasp's unbalanced joint torque, optimized against baseline.

usage: tools/plot_per_grasp.py PER_GRASP.csv OUT_STEM   (writes OUT_STEM.png and OUT_STEM.svg)
Needs python3-matplotlib (Debian); installed by tools/setup.sh.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
matplotlib.rcParams["svg.hashsalt"] = "eigenhand"  # stable ids in the SVG
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["used"] == "yes"]
    # Sort by baseline residual so that the two curves read as in the thesis.
    rows.sort(key=lambda r: float(r["baseline_residual"]))
    x = range(len(rows))
    fig, ax = plt.subplots(figsize=(9, 4))
    ax.plot(x, [float(r["baseline_residual"]) for r in rows], "o-", ms=3, lw=1, label="baseline (ad hoc)")
    ax.plot(x, [float(r["optimized_residual"]) for r in rows], "s-", ms=3, lw=1, label="optimized")
    ax.set_xlabel("grasp (sorted by baseline residual)")
    ax.set_ylabel("unbalanced joint torque [N m]")
    ax.set_title("Per-grasp equilibrium residual: optimized vs baseline design")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    stem = sys.argv[2]
    # Fixed metadata keeps the files identical for identical input.
    fig.savefig(stem + ".png", dpi=120, metadata={"Software": None})
    fig.savefig(stem + ".svg", metadata={"Date": None, "Creator": None})
    plt.close(fig)


if __name__ == "__main__":
    os.environ.setdefault("SOURCE_DATE_EPOCH", "0")
    main()

#!/usr/bin/python3
"""Plots per_grasp.csv of `eigenhand optimize` as the thesis's Figure 6.7:
each grasp's unbalanced joint torque, optimized against baseline, grouped by
object, with the grasps each design holds marked and counted in the title.

usage: tools/plot_per_grasp.py PER_GRASP.csv OUT_STEM [DESIGN [OBJECTIVE]]
(writes OUT_STEM.png and OUT_STEM.svg)
Needs python3-matplotlib (Debian); installed by tools/setup.sh.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
matplotlib.rcParams["svg.hashsalt"] = "eigenhand"  # stable ids in the SVG
import matplotlib.pyplot as plt  # noqa: E402


def status_column(rows, design):
    """The status column that ranks designs: at the actuator force if judged, else tension free."""
    fixed = design + "_status_fixed"
    if rows and fixed in rows[0] and any(r[fixed] for r in rows):
        return fixed, "at the actuator force"
    return design + "_status_free", "tension free"


def main():
    if len(sys.argv) not in (3, 4, 5) or sys.argv[1].startswith("-"):
        sys.stderr.write(__doc__)
        sys.exit(2)
    design = sys.argv[3] if len(sys.argv) > 3 else "the design"
    objective = sys.argv[4] if len(sys.argv) > 4 else "squares"
    with open(sys.argv[1], newline="") as f:
        every = list(csv.DictReader(f))
    rows = [r for r in every if r["used"] == "yes"]
    # Objects in order of first appearance; inside each, by baseline residual.
    objects = []
    for r in rows:
        if r["object"] not in objects:
            objects.append(r["object"])
    rows.sort(key=lambda r: (objects.index(r["object"]), float(r["baseline_residual"])))
    base_col, mode = status_column(every, "baseline")
    opt_col, _ = status_column(every, "optimized")
    held_base = sum(r.get(base_col) == "stable" for r in every)
    held_opt = sum(r.get(opt_col) == "stable" for r in every)

    x = list(range(len(rows)))
    fig, ax = plt.subplots(figsize=(10, 5.2))
    base = [float(r["baseline_residual"]) for r in rows]
    opt = [float(r["optimized_residual"]) for r in rows]
    ax.plot(x, base, "o-", ms=3, lw=1, color="tab:blue", label="baseline")
    ax.plot(x, opt, "s-", ms=3, lw=1, color="tab:orange", label="optimized (%s)" % objective)
    sb = [i for i, r in enumerate(rows) if r.get(base_col) == "stable"]
    so = [i for i, r in enumerate(rows) if r.get(opt_col) == "stable"]
    if sb:
        ax.plot(sb, [base[i] for i in sb], "o", ms=8, mfc="none", mec="tab:blue", label="stable, baseline")
    if so:
        ax.plot(so, [opt[i] for i in so], "*", ms=10, color="tab:green", label="stable, optimized")
    # Object groups: separators and names along the top.
    start = 0
    for name in objects:
        n = sum(r["object"] == name for r in rows)
        if start:
            ax.axvline(start - 0.5, color="0.6", lw=0.8)
        ax.text(start + (n - 1) / 2.0, 1.01, name, transform=ax.get_xaxis_transform(), ha="left", va="bottom", fontsize=7,
                rotation=45, rotation_mode="anchor")
        start += n
    ax.set_xlim(-1, max(len(rows), 1))
    ax.set_xlabel("grasp (grouped by object, sorted by baseline residual)")
    ax.set_ylabel("unbalanced joint torque [N m]")
    ax.set_title("%s: stable grasps %s: baseline %d, optimized %d of %d" % (design, mode, held_base, held_opt, len(every)),
                 pad=52)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    stem = sys.argv[2]
    # Fixed metadata keeps the files identical for identical input.
    fig.savefig(stem + ".png", dpi=120, metadata={"Software": None})
    fig.savefig(stem + ".svg", metadata={"Date": None, "Creator": None})
    plt.close(fig)


if __name__ == "__main__":
    os.environ.setdefault("SOURCE_DATE_EPOCH", "0")
    main()

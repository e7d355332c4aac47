#!/usr/bin/python3
"""Plots per_grasp.csv of `eigenhand optimize` as the thesis's Figure 6.7:
each grasp's unbalanced joint torque, optimized against baseline, grouped by
object, with the grasps each design holds marked and counted in the title, and
under it each grasp's status (stable, unbalanced, slip, ...) for both designs as a
strip of coloured cells, with every status counted in the legend.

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
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Patch, Rectangle  # noqa: E402

# The viewer's colours (tools/view/viewer.html); any other status is grey.
STATUS_COLOURS = {"stable": "#2e8b3e", "unbalanced": "#d08a0e", "slip": "#c2332b"}
OTHER_COLOUR = "#9a9a9a"


def status_strip(ax, rows, columns, names, mode):
    """One row of cells per design (columns[k], named names[k]), one cell per grasp coloured by
    its status; the legend counts every status per design."""
    seen = []
    for r in rows:
        for c in columns:
            st = r.get(c) or "(none)"
            if st not in seen:
                seen.append(st)
    order = [st for st in STATUS_COLOURS if st in seen] + sorted(st for st in seen if st not in STATUS_COLOURS)
    for k, (c, name) in enumerate(zip(columns, names)):
        cells = [Rectangle((i - 0.5, k - 0.42), 1.0, 0.84) for i in range(len(rows))]
        colours = [STATUS_COLOURS.get(r.get(c) or "(none)", OTHER_COLOUR) for r in rows]
        ax.add_collection(PatchCollection(cells, facecolors=colours, edgecolors="white", linewidths=0.3,
                                          gid="status-" + name))
    ax.set_ylim(-0.6, len(columns) - 0.4)
    ax.set_yticks(range(len(columns)))
    ax.set_yticklabels(names, fontsize=8)
    ax.invert_yaxis()
    ax.tick_params(axis="x", labelbottom=True)
    handles = []
    for st in order:
        counts = ", ".join("%s %d" % (n, sum((r.get(c) or "(none)") == st for r in rows))
                           for c, n in zip(columns, names))
        handles.append(Patch(facecolor=STATUS_COLOURS.get(st, OTHER_COLOUR), label="%s: %s" % (st, counts)))
    ax.legend(handles=handles, title="status (%s)" % mode, fontsize=7, title_fontsize=7, loc="upper left",
              bbox_to_anchor=(1.005, 1.0), borderaxespad=0.0)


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
    fig, (ax, strip) = plt.subplots(2, 1, figsize=(10, 6.2), sharex=True, gridspec_kw={"height_ratios": [5, 1]})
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
            strip.axvline(start - 0.5, color="black", lw=1.0)
        ax.text(start + (n - 1) / 2.0, 1.01, name, transform=ax.get_xaxis_transform(), ha="left", va="bottom", fontsize=7,
                rotation=45, rotation_mode="anchor")
        start += n
    ax.set_xlim(-1, max(len(rows), 1))
    status_strip(strip, rows, [base_col, opt_col], ["baseline", "optimized"], mode)
    strip.set_xlabel("grasp (grouped by object, sorted by baseline residual)")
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

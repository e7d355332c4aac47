#!/usr/bin/python3
"""Plot the thesis' Figure 4.4 from the traces tools/planning/figure_4_4.sh
writes: the best quality Q against iterations, one line per subspace
dimension, averaged over every run of every object (OUT/trace-dK-OBJECT.csv).

    /usr/bin/python3 tools/planning/plot_figure_4_4.py OUT

Writes OUT/figure_4_4.csv (iteration, then the mean best Q for each
dimension) and OUT/figure_4_4.svg (matplotlib, deterministic: no dates or
random ids in the file). Python 3 with numpy and matplotlib.
"""
import csv
import glob
import os
import re
import sys
from collections import defaultdict


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    # dimension -> iteration -> [best quality of each (object, run)]
    series = defaultdict(lambda: defaultdict(list))
    files = sorted(glob.glob(os.path.join(out, "trace-d*-*.csv")))
    if not files:
        sys.exit("plot_figure_4_4: no trace-dK-OBJECT.csv in " + out)
    for path in files:
        k = int(re.match(r"trace-d(\d+)-", os.path.basename(path)).group(1))
        with open(path) as f:
            for row in csv.DictReader(f):
                series[k][int(row["iteration"])].append(float(row["best_quality"]))
    dims = sorted(series)
    iterations = sorted(set().union(*[set(series[k]) for k in dims]))
    table = os.path.join(out, "figure_4_4.csv")
    with open(table + ".tmp", "w", newline="\n") as f:
        f.write("iteration," + ",".join("d%d" % k for k in dims) + "\n")
        for it in iterations:
            cells = []
            for k in dims:
                v = series[k].get(it)
                cells.append("%.6g" % (sum(v) / len(v)) if v else "")
            f.write("%d,%s\n" % (it, ",".join(cells)))
    os.replace(table + ".tmp", table)

    import matplotlib
    matplotlib.use("Agg")
    matplotlib.rcParams["svg.hashsalt"] = "figure_4_4"
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for k in dims:
        its = sorted(series[k])
        ax.plot(its, [sum(series[k][i]) / len(series[k][i]) for i in its], label="%d eigengrasp%s" % (k, "s" if k > 1 else ""))
    runs = {k: len(series[k][max(series[k])]) for k in dims}
    ax.set_xlabel("annealing iterations")
    ax.set_ylabel("best quality Q (mean over %s object-runs)" % "/".join(str(runs[k]) for k in dims))
    ax.set_title("Best quality against iterations by subspace dimension (thesis Figure 4.4)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    svg = os.path.join(out, "figure_4_4.svg")
    fig.savefig(svg + ".tmp", format="svg", metadata={"Date": None})
    os.replace(svg + ".tmp", svg)
    print(table)
    print(svg)


if __name__ == "__main__":
    main()

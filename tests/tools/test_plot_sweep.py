#!/usr/bin/python3
"""Test of tools/plot-sweep: re-plotting a sweep's tidy CSV.

usage: /usr/bin/python3 tests/tools/test_plot_sweep.py TOOLS/plot-sweep

A 3 x 4 grid (torque_ratio x stiffness_ratio: flat cells, raw counts), two objects with known best
cells (one a tie, which goes to the first cell in cell order) and one failed
cell: every image is written, the titles name the best cells, best and failed
cells are drawn, two runs give byte-identical SVG and PNG files and leave no
temporary file. A 5 x 5 grid with search.csv beside it: contours, counts and the
search's evaluations and best. A 1-D sweep gives its line plots. Malformed CSVs exit with
code 2 and FILE:LINE on stderr and write nothing, nor touch earlier outputs.
Exit code 0 when every check passes, 1 otherwise (each failure is printed).
"""
import os
import re
import subprocess
import sys
import tempfile

PYTHON = "/usr/bin/python3"
HEADER2 = "cell,torque_ratio,stiffness_ratio,object,candidates,touched,stable,normalized,status,message"
HEADER1 = "cell,torque_ratio,object,candidates,touched,stable,normalized,status,message"
TORQUE = [0.2, 0.6, 1.0]
STIFFNESS = [0.1, 0.3, 0.5, 0.7]
# Cell k: torque index k // 4, stiffness index k % 4 (as lib/sweep numbers them).
CELLS = [(k, TORQUE[k // 4], STIFFNESS[k % 4]) for k in range(12)]
STABLE = {
    "glass": [3, 9, 4, 1, 6, 20, 8, 2, 2, 0, 5, 1],   # best: cell 5 (0.6, 0.3)
    "mug": [0, 2, 4, 12, 1, 3, 6, 9, 0, 0, 5, 12],    # tie: cells 3 and 11 -> cell 3 (0.2, 0.7)
}
FAILED = {9}  # (1.0, 0.3)
MESSAGE = '"design refused: torque_ratio, stiffness_ratio out of bounds"'

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def sweep_csv(cells, objects, stable, failed, params):
    best = {o: max(stable[o][c[0]] for c in cells if c[0] not in failed) for o in objects}
    lines = [HEADER2 if len(params) == 2 else HEADER1]
    averages = {}
    for c in cells:
        k, coords = c[0], ",".join(repr(v) for v in c[1:])
        if k in failed:
            lines += ["%d,%s,%s,,,,,failed,%s" % (k, coords, o, MESSAGE) for o in objects + ["average"]]
            continue
        values = [stable[o][k] / best[o] if best[o] else 0.0 for o in objects]
        for o, v in zip(objects, values):
            lines.append("%d,%s,%s,40,%d,%d,%r,ok," % (k, coords, o, stable[o][k] + 1, stable[o][k], v))
        averages[k] = sum(values) / len(values)
        lines.append("%d,%s,average,,,,%r,ok,%s" % (k, coords, averages[k], "" if k else '"a note, with a comma"'))
    return "\n".join(lines) + "\n", averages


def run(script, csv_path, stem):
    return subprocess.Popen([PYTHON, script, csv_path, stem], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)


def finish(p):
    out, err = p.communicate(timeout=120)
    return p.returncode, out, err


def write(path, text):
    with open(path, "w") as f:
        f.write(text)


def read(path):
    with open(path, "rb") as f:
        return f.read()


def main():
    script = os.path.abspath(sys.argv[1])
    check(os.access(script, os.X_OK), "%s is executable" % script)
    check(read(script).startswith(b"#!/usr/bin/python3\n"), "%s starts with #!/usr/bin/python3" % script)
    tmp = tempfile.TemporaryDirectory(prefix="plot_sweep_")
    root = tmp.name
    objects = ["glass", "mug"]
    text, averages = sweep_csv(CELLS, objects, STABLE, FAILED, ["torque_ratio", "stiffness_ratio"])
    good = os.path.join(root, "sweep.csv")
    write(good, text)
    cells1 = [(k, x) for k, x in enumerate([0.2, 0.4, 0.6, 0.8, 1.0])]
    text1, averages1 = sweep_csv(cells1, objects,
                                 {o: v[:5] for o, v in STABLE.items()}, {2}, ["torque_ratio"])
    good1 = os.path.join(root, "sweep1.csv")
    write(good1, text1)
    # A 5 x 5 grid (contours) with a search beside it, as `eigenhand sweep` writes search.csv.
    big = os.path.join(root, "big")
    for d in ("a", "b", "one", "big"):
        os.mkdir(os.path.join(root, d))
    cells5 = [(k, [0.2, 0.4, 0.6, 0.8, 1.0][k // 5], [0.1, 0.2, 0.3, 0.4, 0.5][k % 5]) for k in range(25)]
    stable5 = {"glass": [(3 * k) % 11 for k in range(25)], "mug": [(5 * k + 2) % 13 for k in range(25)]}
    text5, _ = sweep_csv(cells5, objects, stable5, set(), ["torque_ratio", "stiffness_ratio"])
    write(os.path.join(big, "sweep.csv"), text5)
    write(os.path.join(big, "search.csv"),
          "evaluation,stage,torque_ratio,stiffness_ratio,objective,average,glass_stable,mug_stable,status,message\n"
          "0,global,0.5,0.25,-0.5,0.5,4,6,ok,\n"
          "1,global,0.7,0.35,-0.75,0.75,6,9,ok,\n"
          "2,local,0.71,0.36,-0.75,0.75,6,9,ok,\n"
          "3,local,0.9,0.45,,,,,failed,\"design refused\"\n")

    # Malformed CSVs, each in its own folder.
    lines = text.splitlines()
    glass5 = next(i for i, l in enumerate(lines) if l.startswith("5,") and ",glass," in l)
    failed_glass = next(i for i, l in enumerate(lines) if l.startswith("9,") and ",glass," in l)
    last_average = len(lines) - 1

    def edit(i, old, new):
        edited = list(lines)
        check(old in edited[i], "test setup: %r in line %d" % (old, i + 1))
        edited[i] = edited[i].replace(old, new, 1)
        return "\n".join(edited) + "\n"

    bad_cases = [
        ("not a number", edit(glass5, ",1.0,ok,", ",one,ok,"), glass5 + 1, "normalized"),
        ("missing field", edit(glass5, ",ok,", ",ok"), glass5 + 1, "fields"),
        ("bad status", edit(glass5, ",ok,", ",done,"), glass5 + 1, "status"),
        ("header", text.replace("stable,normalized", "stables,normalized", 1), 1, "header"),
        ("failed with counts", edit(failed_glass, ",,,,,failed,", ",40,1,1,,failed,"), failed_glass + 1, "candidates"),
        ("normalized out of range", edit(glass5, ",1.0,ok,", ",1.5,ok,"), glass5 + 1, "normalized"),
        ("count", edit(glass5, ",40,21,20,", ",40,21,x,"), glass5 + 1, "stable"),
        ("inconsistent average", "\n".join(lines[:-1] + [",".join(lines[-1].split(",")[:7] + ["0.25", "ok", ""])])
         + "\n", last_average + 1, "normalized"),
        ("incomplete grid", "\n".join(l for l in lines if not l.startswith("11,")) + "\n", last_average - 2, "grid"),
        ("no average", "\n".join(l for i, l in enumerate(lines) if i != last_average) + "\n", last_average, "average"),
    ]
    bad_runs = []  # (what, csv, line, field, folder)
    for i, (what, bad_text, line, field) in enumerate(bad_cases):
        folder = os.path.join(root, "bad-%d" % i)
        os.mkdir(folder)
        write(os.path.join(folder, "bad.csv"), bad_text)
        bad_runs.append((what, os.path.join(folder, "bad.csv"), line, field, folder))

    # Two identical runs, the 1-D one and the malformed ones, side by side.
    procs = [run(script, good, os.path.join(root, d, "fig")) for d in ("a", "b")]
    procs.append(run(script, good1, os.path.join(root, "one", "fig")))
    big_proc = run(script, os.path.join(big, "sweep.csv"), os.path.join(big, "plots", "fig"))
    bad_procs = [run(script, r[1], os.path.join(r[4], "fig")) for r in bad_runs]
    results = [finish(p) for p in procs]

    names = [n + "." + e for n in ["fig-glass", "fig-mug", "fig-average", "fig"] for e in ("png", "svg")]
    for d, (rc, out, err) in zip(("a", "b", "one"), results):
        check(rc == 0, "run %s: exit code %d, stderr: %s" % (d, rc, err.strip()))
        listed = out.split()
        check(listed == [os.path.join(root, d, n) for n in names], "run %s prints the files written: %r" % (d, listed))
        check(sorted(os.listdir(os.path.join(root, d))) == sorted(names),
              "run %s writes exactly %s (no temporary left): %r" % (d, names, os.listdir(os.path.join(root, d))))
        for n in names:
            p = os.path.join(root, d, n)
            if not os.path.isfile(p):
                check(False, "%s exists" % p)
                continue
            head = read(p)[:8]
            check(head == b"\x89PNG\r\n\x1a\n" if n.endswith(".png") else head.startswith(b"<?xml"),
                  "%s is a %s file" % (p, n[-3:]))
    for n in names:
        a, b = os.path.join(root, "a", n), os.path.join(root, "b", n)
        if os.path.isfile(a) and os.path.isfile(b):
            check(read(a) == read(b), "%s is byte-identical over two runs" % n)

    def svg(d, n):
        p = os.path.join(root, d, n + ".svg")
        return read(p).decode() if os.path.isfile(p) else ""

    # Best cells in the titles (matplotlib keeps each text as a comment in the SVG), stars and crosses drawn.
    best_average = max(averages, key=lambda k: (averages[k], -k))
    want = {
        "glass": "best: torque ratio 0.6, stiffness ratio 0.3 (1.000)",
        "mug": "best: torque ratio 0.2, stiffness ratio 0.7 (1.000)",
        "average": "best: torque ratio %g, stiffness ratio %g (%.3f)"
                   % (CELLS[best_average][1], CELLS[best_average][2], averages[best_average]),
    }
    for o, title in want.items():
        s = svg("a", "fig-" + o)
        check("<!-- %s -->" % title in s, "fig-%s.svg title says %r" % (o, title))
        check("<!-- 1 failed cell (hatched, x) -->" in s, "fig-%s.svg title counts the failed cell" % o)
        check('id="best-cell-%s"' % o in s, "fig-%s.svg stars the best cell" % o)
        check('id="failed-cells-%s"' % o in s, "fig-%s.svg marks the failed cell" % o)
        check("<pattern" in s, "fig-%s.svg hatches the failed cell" % o)
        check("<!-- torque ratio [1] (distal / proximal moment arm) -->" in s
              and "<!-- stiffness ratio [1] (distal / proximal stiffness) -->" in s, "fig-%s.svg axis labels with units" % o)
        # A 3 x 4 grid is drawn as flat cells, with every ok grid point marked and labelled by its raw count.
        check('id="cells-%s"' % o in s and "<path d=" in s, "fig-%s.svg draws the small grid as cells" % o)
        check('id="grid-points-%s"' % o in s, "fig-%s.svg marks the grid points" % o)
        for k, _, _ in CELLS:
            if k in FAILED:
                continue
            n = sum(STABLE[m][k] for m in objects) if o == "average" else STABLE[o][k]
            total = 40 * len(objects) if o == "average" else 40
            check("<!-- %d/%d -->" % (n, total) in s, "fig-%s.svg labels cell %d with %d/%d" % (o, k, n, total))
        check("<!-- normalized stable grasps -->" in s, "fig-%s.svg color bar label" % o)
        combined = svg("a", "fig")
        check("<!-- %s -->" % title in combined and 'id="best-cell-%s"' % o in combined,
              "fig.svg has the %s panel" % o)
    best1 = max(averages1, key=lambda k: (averages1[k], -k))
    s = svg("one", "fig")
    title1 = "best: torque ratio %g (%.3f)" % (cells1[best1][1], averages1[best1])
    for o in objects + ["average"]:
        check('id="line-%s"' % o in s, "1-D fig.svg draws the %s line" % o)
        check('id="failed-cells-%s"' % o in s, "1-D fig.svg marks the failed cell of %s" % o)
    check("<!-- %s -->" % title1 in s, "1-D fig.svg title says %r" % title1)

    # The 5 x 5 grid: contours (no flat cells), grid points, counts, the search's 3 ok evaluations and its best
    # (evaluation 1, the first of the two with average 0.75) in the legend.
    rc, out, err = finish(big_proc)
    check(rc == 0, "5 x 5 run: exit code %d, stderr: %s" % (rc, err.strip()))
    p = os.path.join(big, "plots", "fig-glass.svg")
    s = read(p).decode() if os.path.isfile(p) else ""
    check('id="cells-glass"' not in s and 'id="grid-points-glass"' in s, "5 x 5 fig-glass.svg: contours, grid points")
    check("<!-- %d/40 -->" % stable5["glass"][24] in s, "5 x 5 fig-glass.svg labels the corner cell's count")
    check('id="search-evaluations"' in s and 'id="search-best"' in s, "5 x 5 fig-glass.svg draws the search")
    check("<!-- search: 3 evaluations -->" in s and "<!-- search best (average 0.750) -->" in s,
          "5 x 5 fig-glass.svg names the search's evaluations and best in its legend")
    s = svg("a", "fig-glass")
    check('id="search-evaluations"' not in s, "no search.csv beside the sweep: no search drawn")

    # Malformed CSVs (written and run side by side with the good runs above): exit 2, FILE:LINE: field,
    # nothing written; run again over the good run's outputs, they leave them as they were.
    before = {n: read(os.path.join(root, "a", n)) for n in names if os.path.isfile(os.path.join(root, "a", n))}
    again = [(bad_runs[i][0], bad_runs[i][1], run(script, bad_runs[i][1], os.path.join(root, "a", "fig")))
             for i in (0, len(bad_runs) - 1)]
    for (what, bad, line, field, folder), p in zip(bad_runs, bad_procs):
        for d, (rc, out, err) in ((folder, finish(p)),) + tuple(
                ("a", finish(q)) for w, _, q in again if w == what):
            check(rc == 2, "%s: exit code 2, got %d (stderr %r)" % (what, rc, err))
            check(re.search(r"%s:%d: .*%s" % (re.escape(bad), line, field), err) is not None,
                  "%s: stderr names %s:%d and %s: %r" % (what, bad, line, field, err))
            check(out == "", "%s: prints no file: %r" % (what, out))
        check(os.listdir(folder) == ["bad.csv"], "%s: writes nothing: %r" % (what, os.listdir(folder)))
    check(sorted(os.listdir(os.path.join(root, "a"))) == sorted(names)
          and all(read(os.path.join(root, "a", n)) == b for n, b in before.items()),
          "malformed CSVs leave the earlier outputs as they were")

    print("%d failure(s)" % len(failures) if failures else "all checks passed")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()

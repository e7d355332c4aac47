#!/usr/bin/python3
"""Test of tools/plot_per_grasp.py: the per-grasp plot of `eigenhand optimize`.

usage: /usr/bin/python3 tests/tools/test_plot_per_grasp.py TOOLS/plot_per_grasp.py

Six grasps of two objects in optimize's per_grasp.csv columns, with known statuses:
at the actuator force (the _fixed columns) baseline 1 stable, 2 unbalanced, 3 slip and
optimized 3 stable, 2 unbalanced, 1 slip; tension free (the _free columns, used when
the _fixed ones are empty) other counts. The SVG's title counts the stable grasps,
the status strip draws a row per design, and its legend counts every status per
design; two runs give identical files. Exit 0 when every check passes, 1 otherwise.
"""
import os
import subprocess
import sys
import tempfile

PYTHON = "/usr/bin/python3"
HEADER = ("id,object,weight,used,optimized_residual,baseline_residual,baseline_status_free,optimized_status_free,"
          "baseline_status_fixed,optimized_status_fixed,note")
# id, object, baseline free, optimized free, baseline fixed, optimized fixed
GRASPS = [
    ("mug-1", "mug", "stable", "stable", "stable", "stable"),
    ("mug-2", "mug", "stable", "stable", "unbalanced", "stable"),
    ("mug-3", "mug", "slip", "stable", "unbalanced", "stable"),
    ("pen-1", "pen", "slip", "slip", "slip", "unbalanced"),
    ("pen-2", "pen", "slip", "unbalanced", "slip", "unbalanced"),
    ("pen-3", "pen", "unbalanced", "slip", "slip", "slip"),
]

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def write_csv(path, fixed):
    lines = [HEADER]
    for k, (gid, obj, bf, of, bx, ox) in enumerate(GRASPS):
        lines.append("%s,%s,1,yes,%g,%g,%s,%s,%s,%s," % (gid, obj, 0.001 * (k + 1), 0.002 * (k + 1), bf, of,
                                                         bx if fixed else "", ox if fixed else ""))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def plot(script, csv_path, stem):
    p = subprocess.run([PYTHON, script, csv_path, stem, "gripper2f", "squares"], stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, text=True, timeout=120)
    check(p.returncode == 0, "%s: exit code %d, stderr %s" % (csv_path, p.returncode, p.stderr.strip()))
    path = stem + ".svg"
    return open(path, encoding="utf-8").read() if os.path.isfile(path) else ""


def main():
    script = os.path.abspath(sys.argv[1])
    tmp = tempfile.TemporaryDirectory(prefix="plot_per_grasp_")
    fixed_csv, free_csv = os.path.join(tmp.name, "fixed.csv"), os.path.join(tmp.name, "free.csv")
    write_csv(fixed_csv, True)
    write_csv(free_csv, False)

    svg = plot(script, fixed_csv, os.path.join(tmp.name, "fixed"))
    check("<!-- gripper2f: stable grasps at the actuator force: baseline 1, optimized 3 of 6 -->" in svg,
          "title counts the stable grasps at the actuator force")
    check('id="status-baseline"' in svg and 'id="status-optimized"' in svg, "a status row per design")
    for line in ("status (at the actuator force)", "stable: baseline 1, optimized 3",
                 "unbalanced: baseline 2, optimized 2", "slip: baseline 3, optimized 1"):
        check("<!-- %s -->" % line in svg, "legend: %r" % line)
    again = plot(script, fixed_csv, os.path.join(tmp.name, "fixed2"))
    check(svg == again and svg, "two runs give the same SVG")

    svg = plot(script, free_csv, os.path.join(tmp.name, "free"))
    for line in ("status (tension free)", "stable: baseline 2, optimized 3", "unbalanced: baseline 1, optimized 1",
                 "slip: baseline 3, optimized 2"):
        check("<!-- %s -->" % line in svg, "tension free legend: %r" % line)

    print("%d failure(s)" % len(failures) if failures else "all checks passed")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()

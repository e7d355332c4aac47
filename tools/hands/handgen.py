"""Shared pieces of the hand generators (make_human20.py, make_barrett3f.py):
number formatting, the URDF of box links and revolute joints, and the command
line that writes a design folder or checks one byte for byte.

Python 3 standard library only; every output is byte-identical on every run.
"""
import argparse
import filecmp
import os
import sys
import tempfile


def num(v):
    """Shortest fixed-point form to the micrometre/microradian: stable diffs."""
    s = "%.6f" % v
    s = s.rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def vec(v):
    return " ".join(num(x) for x in v)


def urdf_text(robot, comment, joints, links, limits):
    """A URDF: `comment` (lines inside <!-- -->), `links` as (name, box centre,
    box size) with size None for a link without geometry, `joints` as (name,
    kind, parent, child, origin xyz, rpy, axis), revolute, limited by
    limits[kind] = (lower, upper). Each joint follows its child link."""
    lines = ['<?xml version="1.0"?>', "<!-- " + comment[0]] + ["     " + c for c in comment[1:]]
    lines[-1] += " -->"
    lines.append('<robot name="%s">' % robot)
    by_child = {j[3]: j for j in joints}
    for name, centre, size in links:
        if size is None:
            lines.append('  <link name="%s"/>' % name)
        else:
            lines += ['  <link name="%s">' % name, "    <collision>",
                      '      <origin xyz="%s" rpy="0 0 0"/>' % vec(centre),
                      '      <geometry><box size="%s"/></geometry>' % vec(size),
                      "    </collision>", "  </link>"]
        if name in by_child:
            jn, kind, parent, child, xyz, rpy, axis = by_child[name]
            lo, hi = limits[kind]
            lines += ['  <joint name="%s" type="revolute">' % jn,
                      '    <parent link="%s"/>' % parent, '    <child link="%s"/>' % child,
                      '    <origin xyz="%s" rpy="%s"/>' % (vec(xyz), vec(rpy)),
                      '    <axis xyz="%s"/>' % vec(axis),
                      '    <limit lower="%s" upper="%s" effort="10" velocity="10"/>' % (num(lo), num(hi)),
                      "  </joint>"]
    lines.append("</robot>")
    return "\n".join(lines) + "\n"


def write_all(folder, files):
    """Writes files = [(name, text)] into folder; returns the names."""
    os.makedirs(folder, exist_ok=True)
    for name, text in files:
        with open(os.path.join(folder, name), "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
    return [name for name, _ in files]


def main(prog, description, default_folder, files):
    """The generators' command line: write into -o DIR (default the shipped
    folder), or --check DIR: regenerate into a temporary folder and compare
    byte for byte (exit 1 on a difference). `files` is a function returning
    [(name, text)]."""
    ap = argparse.ArgumentParser(prog=prog, description=description)
    ap.add_argument("-o", "--output", default=default_folder)
    ap.add_argument("--check", metavar="DIR", help="regenerate and compare with DIR byte for byte")
    a = ap.parse_args()
    if a.check:
        with tempfile.TemporaryDirectory() as tmp:
            names = write_all(tmp, files())
            bad = [n for n in names if not os.path.exists(os.path.join(a.check, n))
                   or not filecmp.cmp(os.path.join(tmp, n), os.path.join(a.check, n), shallow=False)]
            if bad:
                print("%s: differs from the generator: %s" % (prog, ", ".join(bad)), file=sys.stderr)
                return 1
        print("%s: %s up to date" % (prog, a.check))
        return 0
    for n in write_all(a.output, files()):
        print(os.path.join(a.output, n))
    return 0

#!/usr/bin/python3
"""Draw a planned grasp: the hand's collision boxes, cylinders and spheres in
the posture where the closing ended, around the object, in the object's frame.

Reads one row of the CSV `eigenhand plan --csv` writes (palm pose x, y, z,
rx, ry, rz: the palm frame in the object's frame, rotation vector in rad;
q_JOINT: the final posture), or the JSON of `eigenhand simulate --json`
(object_pose: the object in the palm frame, position and quaternion_wxyz; joints), and
writes a PNG with three views (along -z, -y and -x of the object's frame,
orthographic) and one oblique view. For looking
at what the planner found, not for measuring: the numbers are in the CSV.

    /usr/bin/python3 tools/hands/render_grasp.py --urdf designs/human20/human20.urdf \\
        --object pools/objects/glass.obj --csv plan.csv --rank 0 -o grasp.png
    /usr/bin/python3 tools/hands/render_grasp.py --urdf designs/human20/human20.urdf \
        --object pools/objects/glass.obj --json simulate.json -o grasp.png

Python 3 with numpy and matplotlib (Debian python3-numpy, python3-matplotlib).
Mesh geometry in the URDF is skipped (listed on stderr).
"""
import argparse
import csv
import json
import math
import sys
import xml.etree.ElementTree as ET

import numpy as np


def rpy_matrix(r, p, y):
    # URDF: fixed-axis roll about x, then pitch about y, then yaw about z.
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def axis_angle(axis, angle):
    a = np.asarray(axis, float)
    n = np.linalg.norm(a)
    if n == 0 or angle == 0:
        return np.eye(3)
    a = a / n
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


def transform(rot, pos):
    t = np.eye(4)
    t[:3, :3] = rot
    t[:3, 3] = pos
    return t


def numbers(text, default):
    return [float(v) for v in text.split()] if text else default


def origin_of(element):
    o = element.find("origin") if element is not None else None
    if o is None:
        return np.eye(4)
    xyz = numbers(o.get("xyz"), [0, 0, 0])
    rpy = numbers(o.get("rpy"), [0, 0, 0])
    return transform(rpy_matrix(*rpy), xyz)


def box_faces(size):
    h = np.asarray(size) / 2
    corners = np.array([[sx * h[0], sy * h[1], sz * h[2]] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    quads = [(0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6), (0, 2, 6, 4), (1, 3, 7, 5)]
    return [corners[list(q)] for q in quads]


def cylinder_faces(radius, length, n=16):
    a = np.linspace(0, 2 * math.pi, n + 1)
    ring = np.stack([radius * np.cos(a), radius * np.sin(a)], 1)
    faces = []
    for i in range(n):
        p, q = ring[i], ring[i + 1]
        faces.append(np.array([[p[0], p[1], -length / 2], [q[0], q[1], -length / 2], [q[0], q[1], length / 2],
                               [p[0], p[1], length / 2]]))
    for z in (-length / 2, length / 2):
        faces.append(np.array([[p[0], p[1], z] for p in ring[:-1]]))
    return faces


def sphere_faces(radius, n=10):
    faces = []
    for i in range(n):
        for j in range(2 * n):
            t0, t1 = math.pi * i / n, math.pi * (i + 1) / n
            p0, p1 = math.pi * j / n, math.pi * (j + 1) / n
            pts = [(t0, p0), (t0, p1), (t1, p1), (t1, p0)]
            faces.append(np.array([[radius * math.sin(t) * math.cos(p), radius * math.sin(t) * math.sin(p),
                                    radius * math.cos(t)] for t, p in pts]))
    return faces


def link_faces(urdf_file, posture):
    """Faces of every link's collision shapes in the base (palm) frame."""
    root = ET.parse(urdf_file).getroot()
    links = {l.get("name"): l for l in root.findall("link")}
    joints = root.findall("joint")
    children = {j.find("child").get("link") for j in joints}
    base = [n for n in links if n not in children][0]
    pose = {base: np.eye(4)}
    pending = list(joints)
    while pending:  # parents before children, whatever the file's order
        rest = []
        for j in pending:
            parent, child = j.find("parent").get("link"), j.find("child").get("link")
            if parent not in pose:
                rest.append(j)
                continue
            t = pose[parent] @ origin_of(j)
            value = posture.get(j.get("name"), 0.0)
            axis = numbers(j.find("axis").get("xyz") if j.find("axis") is not None else None, [1, 0, 0])
            if j.get("type") in ("revolute", "continuous"):
                t = t @ transform(axis_angle(axis, value), [0, 0, 0])
            elif j.get("type") == "prismatic":
                t = t @ transform(np.eye(3), value * np.asarray(axis) / np.linalg.norm(axis))
            pose[child] = t
        if len(rest) == len(pending):
            sys.exit("%s: joints whose parent links are never reached: %s" % (urdf_file, [j.get("name") for j in rest]))
        pending = rest
    out = []
    for name, link in links.items():
        for c in link.findall("collision"):
            g = c.find("geometry")
            shape = g[0] if g is not None and len(g) else None
            if shape is None:
                continue
            if shape.tag == "box":
                faces = box_faces(numbers(shape.get("size"), [0, 0, 0]))
            elif shape.tag == "cylinder":
                faces = cylinder_faces(float(shape.get("radius")), float(shape.get("length")))
            elif shape.tag == "sphere":
                faces = sphere_faces(float(shape.get("radius")))
            else:
                print("render_grasp: link %s: <%s> skipped" % (name, shape.tag), file=sys.stderr)
                continue
            t = pose[name] @ origin_of(c)
            out.extend((name, f @ t[:3, :3].T + t[:3, 3]) for f in faces)
    return out


def read_obj(path):
    v, f = [], []
    for line in open(path):
        w = line.split()
        if not w:
            continue
        if w[0] == "v":
            v.append([float(x) for x in w[1:4]])
        elif w[0] == "f":
            idx = [int(x.split("/")[0]) for x in w[1:]]
            idx = [i - 1 if i > 0 else len(v) + i for i in idx]
            f.extend([idx[0], idx[k], idx[k + 1]] for k in range(1, len(idx) - 1))
    return np.array(v), np.array(f)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--urdf", required=True)
    ap.add_argument("--object", required=True, help="OBJ mesh, metres")
    source = ap.add_mutually_exclusive_group(required=True)
    source.add_argument("--csv", help="the CSV of eigenhand plan --csv")
    source.add_argument("--json", help="the JSON of eigenhand simulate --json")
    ap.add_argument("--rank", type=int, default=0, help="row with this rank (default 0)")
    ap.add_argument("--run", type=int, default=1, help="row of this run (default 1)")
    ap.add_argument("-o", "--output", required=True, help="PNG to write")
    a = ap.parse_args()

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    if a.csv:
        rows = [r for r in csv.DictReader(open(a.csv)) if int(r["run"]) == a.run and int(r["rank"]) == a.rank]
        if not rows:
            sys.exit("%s: no row with run %d, rank %d" % (a.csv, a.run, a.rank))
        row = rows[0]
        posture = {k[2:]: float(v) for k, v in row.items() if k.startswith("q_")}
        if not posture:
            sys.exit("%s: no q_JOINT columns (written by eigenhand plan --csv since the posture was added)" % a.csv)
        rvec = np.array([float(row[k]) for k in ("rx", "ry", "rz")])
        palm = transform(axis_angle(rvec, np.linalg.norm(rvec)), [float(row[k]) for k in ("x", "y", "z")])
        title = "run %s rank %s: quality %s, %s, %s contacts, epsilon %s, form-closed %s" % (
            row["run"], row["rank"], row["quality"], row["status"], row["contacts"], row["epsilon"], row["form_closed"])
    else:
        d = json.load(open(a.json))
        posture = d["joints"] or {}  # none when the closing did not start (initial collision): the zero posture
        pose = d["object_pose"]
        x, y, z = (float(t) for t in pose["position"])
        qw, qx, qy, qz = (float(t) for t in pose["quaternion_wxyz"])
        q = np.array([qx, qy, qz])
        n = np.linalg.norm(q)
        rot = axis_angle(q / n, 2 * math.atan2(n, qw)) if n > 0 else np.eye(3)
        palm = np.linalg.inv(transform(rot, [x, y, z]))  # the palm in the object's frame
        contacts = d["contacts"] if isinstance(d["contacts"], int) else len(d["contacts"])
        title = "%s, %s contacts, epsilon %s" % (d["outcome"], contacts, d["epsilon"])
    hand = [(n, f @ palm[:3, :3].T + palm[:3, 3]) for n, f in link_faces(a.urdf, posture)]
    v, tri = read_obj(a.object)

    fig = plt.figure(figsize=(12, 12))
    views = [("along -z", 90, -90), ("along -y", 0, -90), ("along -x", 0, 0), ("oblique", 25, -55)]
    lo = np.minimum(v.min(0), np.min([f.min(0) for _, f in hand], 0))
    hi = np.maximum(v.max(0), np.max([f.max(0) for _, f in hand], 0))
    c, r = (lo + hi) / 2, (hi - lo).max() / 2
    for k, (view, elev, azim) in enumerate(views):
        ax = fig.add_subplot(2, 2, k + 1, projection="3d")
        ax.set_proj_type("ortho")
        ax.add_collection3d(Poly3DCollection(v[tri], facecolor=(0.6, 0.7, 0.9, 0.35), edgecolor="none"))
        colours = {}
        for name, f in hand:
            colour = colours.setdefault(name, "tab:red" if "thumb" in name else ("0.4" if name == "palm" else "tab:orange"))
            ax.add_collection3d(Poly3DCollection([f], facecolor=colour, edgecolor="k", linewidths=0.3, alpha=0.8))
        ax.set_xlim(c[0] - r, c[0] + r)
        ax.set_ylim(c[1] - r, c[1] + r)
        ax.set_zlim(c[2] - r, c[2] + r)
        ax.view_init(elev=elev, azim=azim)
        ax.set_xlabel("x")
        ax.set_ylabel("y")
        ax.set_zlabel("z")
        ax.set_title(view)
    fig.suptitle("%s, %s" % (a.object, title))
    fig.tight_layout()
    fig.savefig(a.output, dpi=70)


if __name__ == "__main__":
    main()

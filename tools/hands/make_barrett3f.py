#!/usr/bin/python3
"""Generate designs/barrett3f/: a three-finger, four-DOF hand with an adaptive
distal joint, after the Barrett hand.

The thesis' first planning hand (thesis Table 3.1, "Barrett", 4 DOFs: the
spread angle and the flexion of each finger; its distal joints keep closing
when the proximal link is stopped, Ulrich's breakaway transmission). Our own
model, sized after the published BH8 dimensions rounded to the millimetre:
finger bases 25 mm from the palm's centre, proximal links 70 mm, distal links
58 mm (knuckle to tip), fingers 24 mm wide and 20 mm deep, palm 90 x 90 x
30 mm. Links are boxes: what the planner and the closing need, not a likeness.

The four DOFs: fingers 1 and 2 turn about the palm normal by the same spread
angle in opposite directions (joints f1_spread, f2_spread, coupled by the
eigengrasps; during a closing they are held by stiff springs at the angle the
planner chose), and each finger has one flexor tendon over its proximal and
distal joints. The tendon stands for the breakaway clutch: a free finger
closes with the distal joint at one third of the proximal angle (the moment
arms and springs are chosen so), and once the proximal link is stopped by
contact the same tendon keeps closing the distal joint.

Writes barrett3f.urdf, barrett3f.yaml (eigenhand-design/1) and
eigengrasps.yaml (eigenhand-eigengrasps/1). Python 3 standard library only;
byte-identical on every run.

    /usr/bin/python3 tools/hands/make_barrett3f.py              # writes designs/barrett3f/
    /usr/bin/python3 tools/hands/make_barrett3f.py -o DIR       # writes DIR instead
    /usr/bin/python3 tools/hands/make_barrett3f.py --check DIR  # compares byte for byte (exit 1 on a difference)

Frame (base = palm): the palm's front face is the plane z = 0 with its normal
+z; finger 3 stands at (0, -0.025) and closes toward +y; fingers 1 and 2
stand at (-0.025, 0.025) and (0.025, 0.025) and, at spread 0, close toward -y
(toward finger 3); at spread pi/2 finger 1 closes toward +x and finger 2
toward -x (toward each other). Each finger link's frame has its origin at the
joint at its base, its +y along the link and its +z, the pad's normal, in the
direction the finger closes; flexion is about the link's +x. At a proximal
angle of 0 a finger leans OPEN = 0.5 rad outward from the palm normal.
"""
import math
import os
import sys

from handgen import main, num, urdf_text

PALM = (0.090, 0.090, 0.030)  # x, y, z extent: x, y in [-w/2, w/2], z in [-t, 0]
BASE = 0.025          # m from the palm's centre to each finger base, along x or y
KNUCKLE = 0.012       # m: the proximal joint's height above the palm's front face
# rad: at a proximal angle of 0 a finger leans this far outward from the palm
# normal, so that the hand opens to about 0.17 m between fingertips (the BH8's
# fingers open to straight; ours further, for the pools' larger objects).
OPEN = 0.5
LENGTHS = (0.070, 0.058)  # proximal, distal
WIDTH, DEPTH = 0.024, 0.020
GAP = 0.001           # m between a link's box and the joints at its ends

# rad: the distal joint 0-48 degrees as the BH8's; the proximal 0-140 degrees
# from straight, 0.5 more from the open lean.
LIMITS = {"spread": (0.0, math.pi / 2), "prox": (0.0, 2.44 + OPEN), "dist": (0.0, 0.84)}
PULLEY = {"prox": 0.010, "dist": 0.008}  # m, the flexor's moment arms
FLEXOR_FORCE = 10.0   # N per finger
# Springs, N m/rad. The flexor's free equilibrium is q = r F / k per joint:
# k_dist = 3 k_prox r_dist / r_prox makes the distal close at a third of the
# proximal angle, as the Barrett's coupled joints do before breakaway. The
# spread springs hold the planner's angle (the spread motor is not
# backdrivable).
STIFFNESS = {"spread": 1.0, "prox": 0.04, "dist": 3 * 0.04 * PULLEY["dist"] / PULLEY["prox"]}
# The eigengrasp origin: spread half open, fingers slightly closed.
ORIGIN = {"spread": math.pi / 4, "prox": 0.3, "dist": 0.1}

# name, base (x, y), spread axis (None: no spread joint), the prox joint's rpy
# relative to the spread link (or the palm for finger 3): the link's +y along
# the palm normal, its +z toward where the finger closes, then leaning OPEN
# outward.
FINGERS = [
    ("f1", (-BASE, BASE), (0, 0, 1), (math.pi / 2 - OPEN, 0, 0)),
    ("f2", (BASE, BASE), (0, 0, -1), (math.pi / 2 - OPEN, 0, 0)),
    ("f3", (0, -BASE), None, (math.pi / 2 - OPEN, 0, math.pi)),
]


def joints():
    """(name, kind, parent, child, origin xyz, rpy, axis), parents first."""
    out = []
    for name, (x, y), spread_axis, rpy in FINGERS:
        if spread_axis:
            out.append((name + "_spread", "spread", "palm", name + "_0", (x, y, 0), (0, 0, 0), spread_axis))
            out.append((name + "_prox", "prox", name + "_0", name + "_1", (0, 0, KNUCKLE), rpy, (1, 0, 0)))
        else:
            out.append((name + "_prox", "prox", "palm", name + "_1", (x, y, KNUCKLE), rpy, (1, 0, 0)))
        out.append((name + "_dist", "dist", name + "_1", name + "_2", (0, LENGTHS[0], 0), (0, 0, 0), (1, 0, 0)))
    return out


def links():
    """(name, box centre, box size or None), palm first."""
    out = [("palm", (0, 0, -PALM[2] / 2), PALM)]
    for name, _, spread_axis, _ in FINGERS:
        if spread_axis:
            out.append((name + "_0", None, None))
        for k, L in enumerate(LENGTHS):
            end = L if k == 1 else L - GAP
            out.append(("%s_%d" % (name, k + 1), (0, (GAP + end) / 2, 0), (WIDTH, end - GAP, DEPTH)))
    return out


def urdf():
    comment = [
        "barrett3f: a three-finger, four-DOF hand after the Barrett hand (designs/barrett3f/README.md),",
        "written by tools/hands/make_barrett3f.py: do not edit by hand. Base frame = palm frame:",
        "front face z = 0, normal +z; finger 3 at (0, -0.025) closes toward +y; fingers 1 and 2 at",
        "(-0.025, 0.025) and (0.025, 0.025) close toward -y at spread 0. Each link frame has its",
        "origin at the joint at its base, +y along the link, +z the pad's normal.",
    ]
    return urdf_text("barrett3f", comment, joints(), links(), LIMITS)


def design():
    lines = [
        "# barrett3f: a three-finger, four-DOF hand after the Barrett hand, the thesis'",
        "# first planning hand (Table 3.1). Kinematics in barrett3f.urdf; this file adds",
        "# a spring on every joint and one flexor tendon per finger over its proximal",
        "# and distal joints (pulleys), each on its own actuator: the distal joint keeps",
        "# closing when the proximal link is stopped (the breakaway). Written by",
        "# tools/hands/make_barrett3f.py; numbers: README.md.",
        "format: eigenhand-design/1",
        "name: barrett3f",
        "urdf: barrett3f.urdf",
        "length_scale: 0.05",
        "stable_tolerance: 1.0e-6",
        "grasp_force: 1.0",
        "contact_model: soft",
        "",
        "springs:  # N m/rad; rest at zero (the planner rests them at its pre-grasp)",
    ]
    for jn, kind, *_ in joints():
        lines.append("  %s: {stiffness: %s, rest: 0}" % (jn, num(STIFFNESS[kind])))
    lines += ["", "actuators:"]
    for name, *_ in FINGERS:
        lines.append("  flexor_%s: {force: %s}  # N" % (name, num(FLEXOR_FORCE)))
    lines += ["", "tendons:  # each over its finger's proximal and distal joints at constant moment arms (m)"]
    for name, *_ in FINGERS:
        lines += ["  %s_flexor:" % name, "    actuator: flexor_%s" % name, "    ratio: 1.0", "    pulleys:"]
        for jn, kind, *_ in joints():
            if jn.startswith(name + "_") and kind in PULLEY:
                lines.append("      - {joint: %s, radius: %s}" % (jn, num(PULLEY[kind])))
    return "\n".join(lines) + "\n"


def eigengrasps():
    def comp(pairs):
        return "{" + ", ".join("%s: %s" % (j, num(v)) for j, v in pairs) + "}"

    names = [f[0] for f in FINGERS]
    eg = [
        # Table 3.1, Barrett: 1 spread angle opening, 2 finger flexion (the
        # distal joints at the transmission's third of the proximal angle).
        ("spread_opening", [("f1_spread", 1), ("f2_spread", 1)], -math.pi / 4, math.pi / 4),
        ("finger_flexion", [(n + "_prox", 1) for n in names] + [(n + "_dist", 1.0 / 3.0) for n in names], -0.3, 2.0),
    ]
    lines = [
        "# Eigengrasps of barrett3f (format eigenhand-eigengrasps/1, README \"Eigengrasp",
        "# file\"), after the thesis' Table 3.1 for the Barrett hand: 1 spread angle",
        "# opening, 2 finger flexion. Origin: spread pi/4, proximal joints 0.3, distal",
        "# 0.1. Written by tools/hands/make_barrett3f.py.",
        "format: eigenhand-eigengrasps/1",
        "design: barrett3f",
        "origin: " + comp([(j[0], ORIGIN[j[1]]) for j in joints()]),
        "eigengrasps:",
    ]
    for name, pairs, lo, hi in eg:
        lines += ["  - name: %s" % name, "    joints: " + comp(pairs), "    min: %s" % num(lo), "    max: %s" % num(hi)]
    lines += [
        "# Desired contacts (thesis Figure 4.1): the middle of every link's pad and",
        "# three points on the palm's front face, each with the face's outward normal",
        "# (+z in the link frames), in the link frames.",
        "desired_contacts:",
    ]
    for x, y in ((0, -0.01), (-0.02, 0.015), (0.02, 0.015)):
        lines.append("  - {link: palm, position: [%s, %s, 0], normal: [0, 0, 1]}" % (num(x), num(y)))
    for name in names:
        for k, L in enumerate(LENGTHS):
            lines.append("  - {link: %s_%d, position: [0, %s, %s], normal: [0, 0, 1]}"
                         % (name, k + 1, num(L / 2), num(DEPTH / 2)))
    return "\n".join(lines) + "\n"


def files():
    return [("barrett3f.urdf", urdf()), ("barrett3f.yaml", design()), ("eigengrasps.yaml", eigengrasps())]


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    sys.exit(main("make_barrett3f", __doc__.split("\n")[0], os.path.join(here, "..", "..", "designs", "barrett3f"), files))

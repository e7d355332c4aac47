#!/usr/bin/python3
"""Generate designs/human20/: a twenty-DOF human-like hand.

The thesis' fourth planning hand (thesis Table 3.1, "Human", 20 DOFs, after the
hand model of its GraspIt! work): four fingers of four joints (abduction at
the metacarpophalangeal joint, then MCP, PIP and DIP flexion) and a thumb of
four (rotation and flexion at the carpometacarpal joint, MCP and IP flexion).
Our own model: every number is in the tables below, sized after an adult hand
of about 0.19 m (phalanx lengths after the averages of Buchholz, Armstrong and
Goldstein, "Anthropometric data for describing the kinematics of the human
hand", Ergonomics 35(3), 1992, rounded to the millimetre; palm 0.084 m wide,
0.095 m from wrist to the middle finger's MCP joint, 0.028 m thick). Links are
boxes: what the planner and the closing need, not a likeness.

Writes human20.urdf (kinematics, collision boxes), human20.yaml
(eigenhand-design/1: springs, one flexor tendon per finger, actuators) and
eigengrasps.yaml (eigenhand-eigengrasps/1: origin, six eigengrasps, desired
contacts). Python 3 standard library only; byte-identical on every run.

    /usr/bin/python3 tools/hands/make_human20.py              # writes designs/human20/
    /usr/bin/python3 tools/hands/make_human20.py -o DIR       # writes DIR instead
    /usr/bin/python3 tools/hands/make_human20.py --check DIR  # regenerates into a temporary
                                                              # folder, compares byte for byte
                                                              # (exit 1 on a difference)

Frame (base = palm): the palm's front (volar) face is the plane z = 0 with
its normal +z, the fingers point along +y from the wrist (y = 0), the thumb
stands on the +x side. Flexion is positive and turns a finger toward +z
(about +x); abduction is positive toward the thumb (+x, about -z). Each link's
frame has its origin at the joint at its base.
"""
import math
import os
import sys

from handgen import main, num, urdf_text, vec

# name, MCP joint centre (x, y) on the palm, phalanx lengths (proximal,
# middle, distal), link width (x), m.
FINGERS = [
    ("index", 0.029, 0.093, (0.040, 0.024, 0.019), 0.018),
    ("middle", 0.009, 0.096, (0.045, 0.028, 0.020), 0.018),
    ("ring", -0.011, 0.093, (0.042, 0.027, 0.019), 0.017),
    ("little", -0.030, 0.085, (0.033, 0.019, 0.017), 0.015),
]
FINGER_DEPTH = 0.018    # z extent of a finger link; its front face is flush with the palm's
PALM = (0.084, 0.095, 0.028)  # x, y, z extent: x in [-w/2, w/2], y in [0, l], z in [-t, 0]
# Thumb: carpometacarpal joint centre; the thumb's base frame (thumb_0 at
# rest), which stands it up out of the palm: its long axis (local +y) points
# to the front (+z), leaning THUMB_BACK toward the wrist, its flexion axis
# (local +x) is the palm's -x, so flexion curls it toward the fingers, and its
# pad (local +z) faces them (+y). A thumb lying in the palm plane, as the
# first model had it, flexed away from the fingers and never opposed them
# (its pad faced across the palm). Segment lengths (metacarpal, proximal,
# distal) after Buchholz et al. 1992 (0.251, 0.196, 0.158 of the hand length,
# 0.19 m); width.
THUMB_CMC = (0.034, 0.020, -0.004)
THUMB_BACK = 0.2
THUMB_RPY = (math.pi / 2 - THUMB_BACK, 0.0, math.pi)
# The rotation turns the thumb about its long axis; positive turns its pad
# from the fingers' front toward the palm's middle (-x), as opposition does.
THUMB_ROT_AXIS = (0, 1, 0)
THUMB = (0.048, 0.037, 0.030)
THUMB_WIDTH = 0.020
GAP = 0.001  # m between a link's box and the joints at its ends

LIMITS = {  # rad: (lower, upper)
    "ab": (-0.4, 0.4), "mcp": (-0.5, 1.6), "pip": (-0.1, 1.9), "dip": (-0.2, 1.4),
    "thumb_rot": (-0.8, 0.8), "thumb_cmc": (-0.6, 1.2), "thumb_mcp": (-0.1, 1.0), "thumb_ip": (-0.2, 1.3),
}
STIFFNESS = {"ab": 0.2, "mcp": 0.05, "pip": 0.05, "dip": 0.05,
             "thumb_rot": 0.2, "thumb_cmc": 0.05, "thumb_mcp": 0.05, "thumb_ip": 0.05}  # N m/rad
PULLEY = {"mcp": 0.010, "pip": 0.008, "dip": 0.006, "thumb_cmc": 0.010, "thumb_mcp": 0.008, "thumb_ip": 0.006}  # m
FLEXOR_FORCE = 10.0  # N per finger

# The origin of the eigengrasp subspace: a relaxed, slightly flexed hand (the
# mean posture of Santello et al. 1998 is flexed, not flat).
ORIGIN = {"ab": 0.0, "mcp": 0.3, "pip": 0.3, "dip": 0.2,
          "thumb_rot": 0.0, "thumb_cmc": 0.0, "thumb_mcp": 0.2, "thumb_ip": 0.2}


def joints():
    """(name, kind, parent, child, origin xyz, rpy, axis), parents first."""
    out = []
    t = FINGER_DEPTH / 2
    for name, x, y, lengths, _ in FINGERS:
        out.append((name + "_ab", "ab", "palm", name + "_0", (x, y, -t), (0, 0, 0), (0, 0, -1)))
        out.append((name + "_mcp", "mcp", name + "_0", name + "_1", (0, 0, 0), (0, 0, 0), (1, 0, 0)))
        out.append((name + "_pip", "pip", name + "_1", name + "_2", (0, lengths[0], 0), (0, 0, 0), (1, 0, 0)))
        out.append((name + "_dip", "dip", name + "_2", name + "_3", (0, lengths[1], 0), (0, 0, 0), (1, 0, 0)))
    # Thumb: the rotation turns it about its own long axis (local +y,
    # THUMB_ROT_AXIS); then flexion about local +x, the palm's -x at rest.
    out.append(("thumb_rot", "thumb_rot", "palm", "thumb_0", THUMB_CMC, THUMB_RPY, THUMB_ROT_AXIS))
    out.append(("thumb_cmc", "thumb_cmc", "thumb_0", "thumb_1", (0, 0, 0), (0, 0, 0), (1, 0, 0)))
    out.append(("thumb_mcp", "thumb_mcp", "thumb_1", "thumb_2", (0, THUMB[0], 0), (0, 0, 0), (1, 0, 0)))
    out.append(("thumb_ip", "thumb_ip", "thumb_2", "thumb_3", (0, THUMB[1], 0), (0, 0, 0), (1, 0, 0)))
    return out


def links():
    """(name, box centre, box size or None), palm first."""
    out = [("palm", (0, PALM[1] / 2, -PALM[2] / 2), PALM)]
    for name, _, _, lengths, width in FINGERS:
        out.append((name + "_0", None, None))
        for k, L in enumerate(lengths):
            end = L if k == 2 else L - GAP
            out.append(("%s_%d" % (name, k + 1), (0, (GAP + end) / 2, 0), (width, end - GAP, FINGER_DEPTH)))
    out.append(("thumb_0", None, None))
    for k, L in enumerate(THUMB):
        end = L if k == 2 else L - GAP
        out.append(("thumb_%d" % (k + 1), (0, (GAP + end) / 2, 0), (THUMB_WIDTH, end - GAP, THUMB_WIDTH)))
    return out


def urdf():
    comment = [
        "human20: a twenty-DOF human-like hand (designs/human20/README.md), written by",
        "tools/hands/make_human20.py: do not edit by hand. Base frame = palm frame: front",
        "(volar) face z = 0, normal +z; fingers along +y from the wrist at y = 0; thumb on",
        "the +x side. Flexion positive toward +z, abduction positive toward the thumb.",
        "Each link frame has its origin at the joint at its base.",
    ]
    return urdf_text("human20", comment, joints(), links(), LIMITS)


def design():
    lines = [
        "# human20: a twenty-DOF human-like hand, the thesis' fourth planning hand",
        "# (Table 3.1). Kinematics in human20.urdf; this file adds a spring on every",
        "# joint and one flexor tendon per finger over its flexion joints (pulleys),",
        "# each on its own actuator: closing flexes every finger until contact stops",
        "# it. Written by tools/hands/make_human20.py; numbers: README.md.",
        "format: eigenhand-design/1",
        "name: human20",
        "urdf: human20.urdf",
        "length_scale: 0.05",
        "stable_tolerance: 1.0e-6",
        "grasp_force: 1.0",
        "contact_model: soft",
        "",
        "springs:  # N m/rad; rest at the flat hand (the planner rests them at its pre-grasp)",
    ]
    for jn, kind, *_ in joints():
        lines.append("  %s: {stiffness: %s, rest: 0}" % (jn, num(STIFFNESS[kind])))
    lines += ["", "actuators:"]
    names = [f[0] for f in FINGERS] + ["thumb"]
    for n in names:
        lines.append("  flexor_%s: {force: %s}  # N" % (n, num(FLEXOR_FORCE)))
    lines += ["", "tendons:  # each over its finger's flexion joints at constant moment arms (m)"]
    for n in names:
        lines += ["  %s_flexor:" % n, "    actuator: flexor_%s" % n, "    ratio: 1.0", "    pulleys:"]
        for jn, kind, *_ in joints():
            if jn.startswith(n + "_") and kind in PULLEY:
                lines.append("      - {joint: %s, radius: %s}" % (jn, num(PULLEY[kind])))
    return "\n".join(lines) + "\n"


def eigengrasps():
    js = joints()
    finger_names = [f[0] for f in FINGERS]

    def comp(pairs):
        return "{" + ", ".join("%s: %s" % (j, num(v)) for j, v in pairs) + "}"

    eg = [
        # Table 3.1, human hand, eigengrasp 1: thumb rotation, thumb flexion,
        # MCP flexion, index abduction.
        ("thumb_rotation_mcp_flexion",
         [("thumb_rot", 0.4), ("thumb_cmc", 0.6), ("thumb_mcp", 0.3)] + [(f + "_mcp", 1) for f in finger_names]
         + [("index_ab", 0.3)], -0.3, 1.0),
        # Eigengrasp 2: thumb flexion, MCP extension, PIP flexion.
        ("mcp_extension_pip_flexion",
         [(f + "_mcp", -1) for f in finger_names] + [(f + "_pip", 1) for f in finger_names]
         + [(f + "_dip", 0.6) for f in finger_names] + [("thumb_mcp", 0.6), ("thumb_ip", 0.8)], -0.3, 0.5),
        # 3-6: ours (the thesis tabulates two), for subspaces of higher dimension
        # (Figure 4.4): finger spread, thumb opposition, distal curl, ulnar flexion.
        ("finger_spread", [("index_ab", 1), ("middle_ab", 0.3), ("ring_ab", -0.5), ("little_ab", -1)], -0.3, 0.3),
        ("thumb_opposition", [("thumb_rot", 1), ("thumb_cmc", 1)], -0.4, 0.6),
        ("distal_curl", [(f + "_pip", 1) for f in finger_names] + [(f + "_dip", 1) for f in finger_names], -0.3, 0.9),
        ("ulnar_flexion", [("index_mcp", -0.5), ("ring_mcp", 1), ("little_mcp", 1)], -0.3, 0.8),
    ]
    lines = [
        "# Eigengrasps of human20 (format eigenhand-eigengrasps/1, README \"Eigengrasp",
        "# file\"). The first two after the thesis' Table 3.1 for the human hand (the",
        "# two dominant ones of Santello et al. 1998): 1 thumb rotation, thumb",
        "# flexion, MCP flexion, index abduction; 2 thumb flexion, MCP extension, PIP",
        "# flexion. 3-6 are ours, for subspaces of dimension up to 6 (Figure 4.4):",
        "# finger spread, thumb opposition, distal curl, ulnar flexion. Origin: a",
        "# relaxed, slightly flexed hand. Written by tools/hands/make_human20.py.",
        "format: eigenhand-eigengrasps/1",
        "design: human20",
        "origin: " + comp([(j[0], ORIGIN[j[1]]) for j in js]),
        "eigengrasps:",
    ]
    for name, pairs, lo, hi in eg:
        lines += ["  - name: %s" % name, "    joints: " + comp(pairs), "    min: %s" % num(lo), "    max: %s" % num(hi)]
    lines += [
        "# Desired contacts (thesis Figure 4.1): the middle of the front face of every",
        "# phalanx and of the thumb's metacarpal, and three on the palm, each with the",
        "# face's outward normal (+z in the link frames at rest), in the link frames.",
        "desired_contacts:",
    ]
    for x in (0.02, 0.0, -0.02):
        lines.append("  - {link: palm, position: [%s, 0.06, 0], normal: [0, 0, 1]}" % num(x))
    for name, _, _, lengths, _ in FINGERS:
        for k, L in enumerate(lengths):
            lines.append("  - {link: %s_%d, position: [0, %s, %s], normal: [0, 0, 1]}"
                         % (name, k + 1, num(L / 2), num(FINGER_DEPTH / 2)))
    for k, L in enumerate(THUMB):
        lines.append("  - {link: thumb_%d, position: [0, %s, %s], normal: [0, 0, 1]}"
                     % (k + 1, num(L / 2), num(THUMB_WIDTH / 2)))
    return "\n".join(lines) + "\n"


def files():
    return [("human20.urdf", urdf()), ("human20.yaml", design()), ("eigengrasps.yaml", eigengrasps())]


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    sys.exit(main("make_human20", __doc__.split("\n")[0], os.path.join(here, "..", "..", "designs", "human20"), files))

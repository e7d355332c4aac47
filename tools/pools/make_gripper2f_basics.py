#!/usr/bin/python3
"""Generate pools/gripper2f-basics.yaml, the shipped hand-made grasp pool of
designs/gripper2f (format eigenhand-pool/1, docs/conventions.md).

Run from anywhere with the system Python (numpy; scipy for the LP check):

    /usr/bin/python3 tools/pools/make_gripper2f_basics.py            # writes pools/gripper2f-basics.yaml
    /usr/bin/python3 tools/pools/make_gripper2f_basics.py --check    # only prints, writes nothing
    /usr/bin/python3 tools/pools/make_gripper2f_basics.py -o FILE    # writes FILE instead

Everything here is independent of the C++ code: the forward kinematics of the
gripper (left finger base at (-0.03, 0, 0), right at (+0.03, 0, 0), fingers
along +y, joints 0.04 m apart, left joints about -z, right about +z), the
collision boxes, the objects (cylinders and boxes, i.e. circles and rectangles
in the base x-y plane), the contact placement and the verdict check.

Each grasp is built so that every contact lies on the inner face of its link
(or on the palm's top face) and on the object's surface, with the link's face
normal, and so that no link, the palm or the other finger penetrates the
object. Its expected verdict comes from an independent re-implementation of the
per-grasp analysis of the conventions (thesis 6.3) with the tendon tension delta a
free unknown >= 0:
  * the full 3-D linearized contact model (friction edges, soft-finger
    samples, generators [n; 0] and [n; 0] + w_j with weights y >= 0),
  * hand balance  J_c' D y - a(theta) delta = -k theta,
    with a_i = l cos(theta_i/2) + r sin(theta_i/2), l = 0.005, r = 0.004, k = 0.001,
  * slip if that is infeasible (LP), stable if it is feasible together with
    G y = 0 (LP), unbalanced otherwise (then the least ||W G y|| by a QP).
Fingertip pinches are also solved in closed form in the plane (3 joint
equations fix the finger's contact force and delta).

The script is deterministic (no randomness): the same numbers every run.
"""
import argparse
import math
import os
import sys

import numpy as np

# ---------------------------------------------------------------------------
# Gripper (conventions.md, "Design parameters of the shipped two-finger gripper")
R_JOINT = 0.004          # joint radius r, m
D_LINK = 0.032           # link length d, m
PITCH = 2 * R_JOINT + D_LINK   # consecutive joint centres, 0.04 m
HALF_T = 0.006           # half thickness of a link box (x in [-0.006, 0.006])
PALM_W = 0.06            # finger bases at x = -/+ w/2
PALM_X = PALM_W / 2 + HALF_T   # palm top face x in [-0.036, 0.036]
L_OFF = 0.005            # tendon offsets l_i (ad-hoc baseline)
K_SPRING = 0.001         # joint stiffness, N m/rad, rest at 0
RHO = 0.05               # length_scale of the design
LIMITS = (-1.0, 1.3)     # joint limits, rad
FRICTION_EDGES = 8
STABLE_TOL = 1e-6        # stable_tolerance of the design (relative to sum nu)
TORSION = 0.002          # soft-finger torsion e_z, m

SIDES = ("left", "right")
SIGN = {"left": -1.0, "right": 1.0}      # joint axis = SIGN * z
BASE_X = {"left": -PALM_W / 2, "right": PALM_W / 2}
JOINTS = [f"{s}_{i}" for s in SIDES for i in (1, 2, 3)]


def rotz(phi):
    c, s = math.cos(phi), math.sin(phi)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def tendon_arm(theta):
    """a(theta) with tau_tendon = delta * a(theta) (virtual work of the route)."""
    return L_OFF * math.cos(theta / 2) + R_JOINT * math.sin(theta / 2)


def finger_frames(side, th):
    """Frames (origin, rotation) in the base frame of links side_1..3.

    A link frame has its origin at the centre of its joint and is parallel to
    the base frame at zero posture."""
    sg = SIGN[side]
    q = np.array([BASE_X[side], 0.0, 0.0])
    rot = np.eye(3)
    out = []
    for i in range(3):
        if i > 0:
            q = q + rot @ np.array([0.0, PITCH, 0.0])
        rot = rot @ rotz(sg * th[i])
        out.append((q.copy(), rot.copy()))
    return out


def all_frames(joints):
    """Dict link name -> (origin, rotation); includes the palm."""
    fr = {"palm": (np.zeros(3), np.eye(3))}
    for side in SIDES:
        th = [joints[f"{side}_{i}"] for i in (1, 2, 3)]
        for i, f in enumerate(finger_frames(side, th)):
            fr[f"{side}_{i + 1}"] = f
    return fr


def inner_x(side):
    """x of the inner face of a link of this finger, in the link frame."""
    return HALF_T if side == "left" else -HALF_T


def inner_normal(side):
    return np.array([1.0, 0.0, 0.0]) if side == "left" else np.array([-1.0, 0.0, 0.0])


def link_polygon(frame):
    """Collision box of a finger link (2-D, base frame), counter-clockwise."""
    q, rot = frame
    corners = [(-HALF_T, R_JOINT), (HALF_T, R_JOINT), (HALF_T, R_JOINT + D_LINK), (-HALF_T, R_JOINT + D_LINK)]
    return np.array([(q + rot @ np.array([x, y, 0.0]))[:2] for x, y in corners])


PALM_POLY = np.array([(-PALM_X, -0.02), (PALM_X, -0.02), (PALM_X, 0.0), (-PALM_X, 0.0)])


# ---------------------------------------------------------------------------
# Objects: planar cross-sections extruded along z, in the base x-y plane.
class Circle:
    def __init__(self, cx, cy, radius):
        self.c = np.array([cx, cy])
        self.r = radius
        self.kind = "cylinder"

    def polygon_distance(self, poly):
        """Signed distance to a convex polygon (negative: penetration)."""
        inside, dmin = point_in_convex(self.c, poly), seg_poly_dist(self.c, poly)
        return (-dmin - self.r) if inside else (dmin - self.r)

    def surface_error(self, p):
        return abs(np.linalg.norm(p - self.c) - self.r)

    def normal_error(self, p, n):
        """n (from the link into the object) must point to the centre."""
        want = (self.c - p) / np.linalg.norm(self.c - p)
        return np.linalg.norm(n - want)


class Rect:
    def __init__(self, cx, cy, hx, hy):
        self.c = np.array([cx, cy])
        self.h = np.array([hx, hy])
        self.kind = "box"

    def poly(self):
        (cx, cy), (hx, hy) = self.c, self.h
        return np.array([(cx - hx, cy - hy), (cx + hx, cy - hy), (cx + hx, cy + hy), (cx - hx, cy + hy)])

    def polygon_distance(self, poly):
        return convex_signed_distance(self.poly(), poly)

    def surface_error(self, p):
        d = np.abs(p - self.c) - self.h
        if np.all(d <= 1e-12):
            return abs(max(d[0], d[1]))   # inside or on: distance to the boundary
        return np.linalg.norm(np.maximum(d, 0.0))

    def normal_error(self, p, n):
        """-n must lie in the outward normal cone of the boundary point p."""
        d = np.abs(p - self.c) - self.h
        outward = []
        for ax in (0, 1):
            if abs(d[ax]) < 1e-9:
                e = np.zeros(2)
                e[ax] = 1.0 if p[ax] > self.c[ax] else -1.0
                outward.append(e)
        if not outward:
            return float("inf")
        if len(outward) == 1:
            return np.linalg.norm(-n - outward[0])
        # vertex: -n = a e1 + b e2 with a, b >= 0
        a, b = -n[:2] @ outward[0], -n[:2] @ outward[1]
        return 0.0 if (a >= -1e-12 and b >= -1e-12) else float("inf")


def point_in_convex(p, poly):
    for i in range(len(poly)):
        e = poly[(i + 1) % len(poly)] - poly[i]
        if e[0] * (p[1] - poly[i][1]) - e[1] * (p[0] - poly[i][0]) < 0:
            return False
    return True


def seg_dist(p, a, b):
    ab = b - a
    t = min(1.0, max(0.0, float((p - a) @ ab / (ab @ ab))))
    return float(np.linalg.norm(p - (a + t * ab)))


def seg_poly_dist(p, poly):
    return min(seg_dist(p, poly[i], poly[(i + 1) % len(poly)]) for i in range(len(poly)))


def convex_signed_distance(pa, pb):
    """Separation of two convex polygons, or minus the least SAT overlap."""
    overlap = float("inf")
    for poly in (pa, pb):
        for i in range(len(poly)):
            e = poly[(i + 1) % len(poly)] - poly[i]
            ax = np.array([e[1], -e[0]]) / np.linalg.norm(e)
            a, b = pa @ ax, pb @ ax
            o = min(a.max() - b.min(), b.max() - a.min())
            if o <= 0:
                # separated along this axis: true distance between the polygons
                return min(min(seg_poly_dist(v, pb) for v in pa), min(seg_poly_dist(v, pa) for v in pb))
            overlap = min(overlap, o)
    return -overlap


# ---------------------------------------------------------------------------
# Grasps
def mirror_joints(left):
    j = {f"left_{i + 1}": float(left[i]) for i in range(3)}
    j.update({f"right_{i + 1}": float(left[i]) for i in range(3)})
    return j


class Contact:
    def __init__(self, link, pos, normal, mu, model):
        self.link, self.pos, self.normal = link, np.asarray(pos, float), np.asarray(normal, float)
        self.mu, self.model = float(mu), model
        self.torsion = TORSION if model == "soft" else None


def face_contact(side, i, s, mu, model):
    """Contact on the inner face of link side_i, s metres along the link from its joint."""
    return Contact(f"{side}_{i}", [inner_x(side), s, 0.0], inner_normal(side), mu, model)


def symmetric_contacts(specs, mu, model):
    """specs: list of (link index, s) on the left finger; mirrored on the right."""
    out = [face_contact("left", i, s, mu, model) for i, s in specs]
    out += [face_contact("right", i, s, mu, model) for i, s in specs]
    return out


def palm_contact(x, mu, model):
    return Contact("palm", [x, 0.0, 0.0], [0.0, 1.0, 0.0], mu, model)


class Grasp:
    def __init__(self, gid, obj_label, obj, joints, contacts, intent, note):
        self.id, self.label, self.obj, self.joints = gid, obj_label, obj, joints
        self.contacts, self.intent, self.note = contacts, intent, note
        self.wrap_start = None          # enveloping grasps: the pre-shape the wrap closed from
        self.origin = np.array([obj.c[0], obj.c[1], 0.0])


# ---------------------------------------------------------------------------
# Planar fingertip pinch (left finger; the right one is its mirror image).
def distal_face(th):
    """Left distal link: a point of its inner face line (s = 0), direction, normal."""
    q3, rot = finger_frames("left", th)[2]
    f0 = q3 + rot @ np.array([HALF_T, 0.0, 0.0])
    return f0, rot @ np.array([0.0, 1.0, 0.0]), rot @ np.array([1.0, 0.0, 0.0])


def planar_finger_solve(th, points):
    """Left finger, one contact force per point (fx, fy free): solve the 3 joint
    equations Q_i = delta a_i - k theta_i for (fx, fy, delta) (one contact on the
    distal link). Q_i = -[(p - q_i) x f]_z for a joint turning about -z."""
    frames = finger_frames("left", th)
    (p,) = points
    A, b = np.zeros((3, 3)), np.zeros(3)
    for i in range(3):
        h = p - frames[i][0]
        A[i] = [h[1], -h[0], -tendon_arm(th[i])]
        b[i] = -K_SPRING * th[i]
    return np.linalg.solve(A, b)


def cylinder_pinch_state(th, radius):
    """Circle of this radius with its centre on x = 0 touching both distal inner
    faces; returns (s along the distal link, contact point, normal, centre, fx, fy, delta)."""
    f0, u, n = distal_face(th)
    if abs(u[0]) < 1e-9:
        return None
    s = -(f0[0] + radius * n[0]) / u[0]
    p = f0 + s * u
    c = p + radius * n
    fx, fy, delta = planar_finger_solve(th, [p])
    return s, p, n, c, fx, fy, delta


def bisect(f, a, b, tol=1e-15, it=200):
    fa, fb = f(a), f(b)
    assert fa * fb <= 0, (a, b, fa, fb)
    for _ in range(it):
        m = 0.5 * (a + b)
        fm = f(m)
        if fm == 0 or abs(b - a) < tol:
            return m
        if fa * fm < 0:
            b, fb = m, fm
        else:
            a, fa = m, fm
    return 0.5 * (a + b)


def brackets(f, lo, hi, n=2000):
    xs = np.linspace(lo, hi, n + 1)
    vals = []
    for x in xs:
        try:
            v = f(x)
        except (ValueError, TypeError, np.linalg.LinAlgError):
            v = None
        vals.append(v)
    out = []
    for i in range(n):
        if vals[i] is not None and vals[i + 1] is not None and vals[i] * vals[i + 1] <= 0:
            out.append((xs[i], xs[i + 1]))
    return out


def stable_cylinder_pinch(radius, th1, th2):
    """Root-find the distal angle theta_3 so that the contact force of the
    pinch on the circle has no y-component (then the object wrench vanishes)."""
    def fy(t3):
        st = cylinder_pinch_state((th1, th2, t3), radius)
        if st is None:
            raise ValueError
        s, p, n, c, fx, fy_, delta = st
        return fy_ / abs(fx)

    for a, b in brackets(fy, -1.0, 1.3):
        try:
            t3 = bisect(fy, a, b)
            s, p, n, c, fx, fy_, delta = cylinder_pinch_state((th1, th2, t3), radius)
        except (ValueError, np.linalg.LinAlgError):
            continue            # a pole of fy (singular joint equations), not a root
        if R_JOINT < s < R_JOINT + D_LINK and delta > 0 and fx > 0 and abs(fy_) < 1e-12 * abs(fx) + 1e-18:
            return (th1, th2, t3), s, c
    raise RuntimeError(f"no stable pinch for radius {radius}, th1 {th1}, th2 {th2}")


def box_pinch_height(th):
    """Distal links vertical: the contact height s along the distal face where
    the pinch force is horizontal (fy = 0) with fx > 0, delta > 0; or None."""
    f0, u, n = distal_face(th)

    def fy(s):
        fx, fy_, delta = planar_finger_solve(th, [f0 + s * u])
        return fy_ / abs(fx)

    for a, b in brackets(fy, R_JOINT, R_JOINT + D_LINK, 400):
        try:
            s = bisect(fy, a, b)
            fx, fy_, delta = planar_finger_solve(th, [f0 + s * u])
        except np.linalg.LinAlgError:
            continue
        if fx > 0 and delta > 0 and abs(fy_) < 1e-12 * fx:
            return s
    return None


def stable_box_pinch(half_width, th2):
    """Box pinch with vertical distal links (theta_3 = -theta_1 - theta_2, so the
    box sides are flush with the distal inner faces): root-find theta_1 for the
    requested box width; the contact height along the face is where fy = 0."""
    def width_err(t1):
        f0, u, n = distal_face((t1, th2, -t1 - th2))
        return -f0[0] - half_width

    for a, b in brackets(width_err, -1.0, 1.3):
        t1 = bisect(width_err, a, b)
        th = (t1, th2, -t1 - th2)
        s = box_pinch_height(th)
        if s is not None and LIMITS[0] <= th[2] <= LIMITS[1]:
            return th, s
    raise RuntimeError(f"no stable box pinch of half width {half_width} with theta_2 {th2}")


# ---------------------------------------------------------------------------
# Enveloping: close each joint in turn, proximal first, until the link's inner
# face touches the object (a joint whose link never touches stays where it was).
def face_tangencies(th, i, circle):
    """Angles theta_i at which the inner face line of left link i is tangent to
    the circle (centre on the inner side), with the tangent point's distance s
    along the link."""
    th = list(th)
    th[i] = 0.0
    q, rot0 = finger_frames("left", th)[i]           # frame of link i at theta_i = 0
    v = rot0.T @ np.array([circle.c[0] - q[0], circle.c[1] - q[1], 0.0])
    rho, alpha = math.hypot(v[0], v[1]), math.atan2(v[1], v[0])
    want = HALF_T + circle.r           # the centre's x in the link frame at tangency
    if rho < want:
        return []
    out = []
    for sgn in (1.0, -1.0):
        t = -alpha + sgn * math.acos(want / rho)
        t = (t + math.pi) % (2 * math.pi) - math.pi
        cl = rotz(t) @ v               # the link turns by -theta: centre in its frame
        out.append((t, float(cl[1])))
    return out


def first_touch(th, i, obj, lo, hi, step=1e-3):
    """Close joint i of the left finger from lo toward hi (the other joints as
    in th): the first angle at which link i or a link beyond it touches obj,
    and which link that is; (None, None) if none does."""
    def dist(t):
        tt = list(th)
        tt[i] = t
        fr = finger_frames("left", tt)
        return min(obj.polygon_distance(link_polygon(fr[j])) for j in range(i, 3))

    def which(t):
        tt = list(th)
        tt[i] = t
        fr = finger_frames("left", tt)
        return int(np.argmin([obj.polygon_distance(link_polygon(fr[j])) for j in range(i, 3)])) + i

    if dist(lo) <= 0:
        return lo, which(lo)
    t = lo
    while t < hi:
        t2 = min(hi, t + step)
        if dist(t2) <= 0:
            tc = bisect(dist, t, t2)
            return tc, which(tc)
        t = t2
    return None, None


def check_wrap(g, start):
    """The posture is what closing each joint in turn from `start`, proximal
    first, gives: joint i stops where link i first touches (and no link beyond
    it touches earlier); a joint whose link carries no contact closes through
    its final angle without anything touching."""
    final = [g.joints[f"left_{i}"] for i in (1, 2, 3)]
    touching = {int(c.link[-1]) - 1 for c in g.contacts if c.link.startswith("left_")}
    errs = []
    for i in range(3):
        th = final[:i] + list(start[i:])
        if i in touching:
            t, j = first_touch(th, i, g.obj, start[i], LIMITS[1])
            if t is None or abs(t - final[i]) > 1e-6 or j != i:
                errs.append(f"closing joint {i + 1}: first touch {t} by link {None if j is None else j + 1}, "
                            f"not link {i + 1} at {final[i]}")
        else:
            t, j = first_touch(th, i, g.obj, start[i], final[i] - 1e-9)
            if t is not None:
                errs.append(f"closing joint {i + 1}: link {j + 1} touches at {t} before the free joint's angle")
    return errs


def wrap_cylinder(circle, start, mu, model):
    th = list(start)
    specs = []
    for i in range(3):
        first, who = first_touch(th, i, circle, th[i], LIMITS[1])
        if first is None or who != i:
            raise RuntimeError(f"closing joint {i + 1}, link {i + 1} is not the first to touch the circle")
        touch = [t for t in face_tangencies(th, i, circle) if abs(t[0] - first) < 1e-6]
        if not touch or not (R_JOINT < touch[0][1] < R_JOINT + D_LINK):
            raise RuntimeError(f"link {i + 1} would touch the circle with a corner, not its face")
        th[i] = touch[0][0]
        specs.append((i + 1, touch[0][1]))
    contacts = symmetric_contacts(specs, mu, model)
    if abs(circle.c[1] - circle.r) < 1e-12 and abs(circle.c[0]) <= PALM_X:
        contacts.append(palm_contact(circle.c[0], mu, model))
    return th, contacts


# ---------------------------------------------------------------------------
# Independent verdict check (full 3-D linearized contact model).
def tangent_basis(n):
    e = np.array([0.0, 0.0, 1.0]) if abs(n[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    t1 = np.cross(n, e)
    t1 /= np.linalg.norm(t1)
    return t1, np.cross(n, t1)


def generators(model, n, mu, ez, k=FRICTION_EDGES):
    """Columns [f; torque about the contact point] of the contact's unit-normal
    generators [n;0] and [n;0] + w_j (weights >= 0)."""
    t1, t2 = tangent_basis(n)
    samples = []
    for j in range(k):
        a = 2 * math.pi * j / k
        d = math.cos(a) * t1 + math.sin(a) * t2
        samples.append(np.r_[mu * d, np.zeros(3)])
    if model == "soft":
        samples.append(np.r_[np.zeros(3), ez * n])
        samples.append(np.r_[np.zeros(3), -ez * n])
        c45 = math.sqrt(0.5)
        for j in range(k):
            a = 2 * math.pi * j / k
            d = math.cos(a) * t1 + math.sin(a) * t2
            samples.append(np.r_[mu * c45 * d, ez * c45 * n])
            samples.append(np.r_[mu * c45 * d, -ez * c45 * n])
    base = np.r_[n, np.zeros(3)]
    return np.column_stack([base] + [base + w for w in samples])


def grasp_matrices(g):
    fr = all_frames(g.joints)
    cols_G, cols_Q, nu_row = [], [], []
    for ci, c in enumerate(g.contacts):
        q, rot = fr[c.link]
        p, n = q + rot @ c.pos, rot @ c.normal
        gen = generators(c.model, n, c.mu, c.torsion or 0.0)
        for j in range(gen.shape[1]):
            f, tq = gen[:3, j], gen[3:, j]
            cols_G.append(np.r_[f, np.cross(p - g.origin, f) + tq])
            # generalized joint forces: Q_m = axis_m . ((p - q_m) x f + torque)
            Q = np.zeros(6)
            if c.link != "palm":
                side, idx = c.link.split("_")
                for m in range(int(idx)):
                    qm, _ = fr[f"{side}_{m + 1}"]
                    axis = np.array([0.0, 0.0, SIGN[side]])
                    Q[JOINTS.index(f"{side}_{m + 1}")] = axis @ (np.cross(p - qm, f) + tq)
            cols_Q.append(Q)
            nu_row.append(ci)
    G = np.column_stack(cols_G)
    Qm = np.column_stack(cols_Q)
    th = np.array([g.joints[j] for j in JOINTS])
    a = np.array([tendon_arm(t) for t in th])
    A_hand = np.column_stack([Qm, -a])               # unknowns [y; delta]
    b_hand = -K_SPRING * th
    W = np.diag([1, 1, 1, 1 / RHO, 1 / RHO, 1 / RHO])
    WG = np.column_stack([W @ G, np.zeros(6)])
    return A_hand, b_hand, WG, np.array(nu_row)


def check_equilibrium(g):
    from scipy.optimize import linprog, minimize
    A, b, WG, nu_of = grasp_matrices(g)
    nvar = A.shape[1]
    # Scale rows so the LP tolerances mean the same for torques and forces.
    sa = 1.0 / np.maximum(np.abs(A).max(axis=1), 1e-12)
    res = linprog(np.zeros(nvar), A_eq=A * sa[:, None], b_eq=b * sa, bounds=[(0, None)] * nvar, method="highs")
    if res.status == 2:
        return {"verdict": "slip"}
    assert res.status == 0, res.message
    # stable: also W G y = 0; among those, the solution of least total normal
    # force sum nu (= sum of the weights y) is reported.
    cost = np.r_[np.ones(nvar - 1), 0.0]
    A2 = np.vstack([A * sa[:, None], WG])
    b2 = np.r_[b * sa, np.zeros(6)]
    res2 = linprog(cost, A_eq=A2, b_eq=b2, bounds=[(0, None)] * nvar, method="highs")
    if res2.status == 0:
        y = res2.x
        nus = np.bincount(nu_of, weights=y[:-1], minlength=len(g.contacts))
        # and the range of tendon tensions for which the grasp balances
        rng = []
        for sign in (1.0, -1.0):
            r3 = linprog(np.r_[np.zeros(nvar - 1), sign], A_eq=A2, b_eq=b2, bounds=[(0, None)] * nvar,
                         method="highs")
            rng.append(r3.x[-1] if r3.status == 0 else float("inf"))
        return {"verdict": "stable", "delta": y[-1], "delta_range": rng, "nu": nus, "sum_nu": nus.sum(),
                "residual": float(np.abs(A @ y - b).max())}
    # unbalanced: least ||W G y||^2 subject to hand balance (QP, from the LP point)
    x0 = res.x
    r = minimize(lambda x: float(np.sum((WG @ x) ** 2)), x0, jac=lambda x: 2 * WG.T @ (WG @ x),
                 constraints=[{"type": "eq", "fun": lambda x: (A @ x - b) * sa, "jac": lambda x: A * sa[:, None]}],
                 bounds=[(0, None)] * nvar, method="SLSQP", options={"ftol": 1e-20, "maxiter": 2000})
    y = r.x
    nus = np.bincount(nu_of, weights=y[:-1], minlength=len(g.contacts))
    return {"verdict": "unbalanced", "unbalanced": float(np.linalg.norm(WG @ y)), "delta": y[-1], "nu": nus,
            "sum_nu": nus.sum()}


def check_geometry(g):
    """Every contact on its link's inner face and on the object's surface, with
    the face normal; nothing penetrates the object; the fingers do not collide."""
    fr = all_frames(g.joints)
    errs = []
    for c in g.contacts:
        q, rot = fr[c.link]
        if c.link == "palm":
            ok_face = abs(c.pos[1]) < 1e-15 and abs(c.pos[0]) <= PALM_X and np.allclose(c.normal, [0, 1, 0])
        else:
            side = c.link.split("_")[0]
            ok_face = (abs(c.pos[0] - inner_x(side)) < 1e-15 and R_JOINT <= c.pos[1] <= R_JOINT + D_LINK
                       and np.allclose(c.normal, inner_normal(side)))
        if not ok_face or c.pos[2] != 0.0:
            errs.append(f"{c.link}: contact not on the link's inner face")
        p, n = (q + rot @ c.pos)[:2], (rot @ c.normal)[:2]
        if g.obj.surface_error(p) > 1e-12:
            errs.append(f"{c.link}: contact {g.obj.surface_error(p):.2e} m off the object's surface")
        if g.obj.normal_error(p, n) > 1e-9:
            errs.append(f"{c.link}: normal does not match the object's surface")
    polys = {name: link_polygon(f) for name, f in fr.items() if name != "palm"}
    polys["palm"] = PALM_POLY
    touching = {c.link for c in g.contacts}
    for name, poly in polys.items():
        d = g.obj.polygon_distance(poly)
        if d < -1e-12:
            errs.append(f"{name} penetrates the object by {-d:.2e} m")
        elif name in touching and d > 1e-12:
            errs.append(f"{name} carries a contact but is {d:.2e} m away")
        elif name not in touching and d < 1e-12:
            errs.append(f"{name} touches the object but carries no contact")
    for i in (1, 2, 3):
        for j in (1, 2, 3):
            if convex_signed_distance(polys[f"left_{i}"], polys[f"right_{j}"]) <= 0:
                errs.append(f"left_{i} collides with right_{j}")
    for name, v in g.joints.items():
        if not LIMITS[0] <= v <= LIMITS[1]:
            errs.append(f"joint {name} = {v} outside its limits")
    return errs


# ---------------------------------------------------------------------------
def hand_delta_range(g, skip_joints):
    """Range of tendon tensions for which grasp g balances (hand and object),
    ignoring the equations of skip_joints (LP)."""
    from scipy.optimize import linprog
    A, b, WG, nu_of = grasp_matrices(g)
    keep = [i for i, j in enumerate(JOINTS) if j not in skip_joints]
    A, b = A[keep], b[keep]
    sa = 1.0 / np.maximum(np.abs(A).max(axis=1), 1e-12)
    A2, b2 = np.vstack([A * sa[:, None], WG]), np.r_[b * sa, np.zeros(6)]
    n = A.shape[1]
    out = []
    for sign in (1.0, -1.0):
        r = linprog(np.r_[np.zeros(n - 1), sign], A_eq=A2, b_eq=b2, bounds=[(0, None)] * n, method="highs")
        if r.status != 0:
            return None
        out.append(r.x[-1])
    return out


def corner_box_envelope(t1, t2, s1, mu, model):
    """Box held off the palm by its left/right vertical sides' corners: the
    bottom corner on the proximal face (s1 along it), the top corner on the
    middle face, at the given posture; the box's half width and height follow.
    theta_3 is set where the distal spring balances the tendon for the middle
    of the tensions at which the grasp balances."""
    fr = finger_frames("left", (t1, t2, 0.0))
    bottom = fr[0][0] + fr[0][1] @ np.array([HALF_T, s1, 0.0])
    q2, r2 = fr[1]
    f0, u = q2 + r2 @ np.array([HALF_T, 0.0, 0.0]), r2 @ np.array([0.0, 1.0, 0.0])
    s2 = (bottom[0] - f0[0]) / u[0]             # the top corner right above the bottom one
    top = f0 + s2 * u
    half_w, half_h = -bottom[0], 0.5 * (top[1] - bottom[1])
    obj = Rect(0.0, 0.5 * (top[1] + bottom[1]), half_w, half_h)
    contacts = symmetric_contacts([(1, s1), (2, s2)], mu, model)
    label = f"box-w{round(2000 * half_w):03d}-h{round(2000 * half_h):03d}"
    g = Grasp(f"envelop-{label}", label, obj, mirror_joints((t1, t2, 0.0)), contacts, "stable", "")
    lo, hi = hand_delta_range(g, ("left_3", "right_3"))
    hi = min(hi, K_SPRING * LIMITS[1] / tendon_arm(LIMITS[1]))   # a free distal joint balances at most this
    want = 0.5 * (lo + hi)
    t3 = bisect(lambda t: K_SPRING * t - want * tendon_arm(t), 0.0, LIMITS[1])
    g.joints = mirror_joints((t1, t2, t3))
    g.note = (f"box off the palm, corners on the proximal and middle faces; the distal link is free, "
              f"theta_3 balances delta = {want:.6g} N (the grasp balances for delta in [{lo:.6g}, {hi:.6g}] N)")
    return g


def build_pool():
    grasps = []

    # -- symmetric fingertip pinches of cylinders, stable: fix theta_1, theta_2 and
    #    the radius, root-find theta_3 so that the pinch force is horizontal.
    #    (Such balance points need theta_3 > theta_2 > theta_1: the spring torques
    #    must make the joint torques fall off linearly along the finger, in
    #    proportion to each joint's lever arm below the contact.)
    pinch_specs = [
        ("pinch-cyl-r025", 0.025, -0.10, 0.10, 0.8, "soft"),
        ("pinch-cyl-r030", 0.030, -0.15, 0.10, 0.6, "soft"),
        ("pinch-cyl-r040", 0.040, -0.30, 0.10, 0.7, "pcwf"),
        ("pinch-cyl-r050", 0.050, -0.45, 0.10, 0.5, "soft"),
        ("pinch-cyl-r060", 0.060, -0.40, -0.05, 0.5, "soft"),
    ]
    for gid, radius, t1, t2, mu, model in pinch_specs:
        th, s, c = stable_cylinder_pinch(radius, t1, t2)
        obj = Circle(0.0, float(c[1]), radius)
        grasps.append(Grasp(gid, f"cyl-r{round(radius * 1000):03d}", obj, mirror_joints(th),
                            symmetric_contacts([(3, s)], mu, model), "stable",
                            "fingertip pinch, theta_3 root-found for a horizontal pinch force"))

    # -- box pinches: distal links vertical, flush with the box sides.
    for gid, half_w, t2, mu, model in [("pinch-box-w144", 0.072, 0.03, 0.8, "soft"),
                                       ("pinch-box-w160", 0.080, 0.05, 0.8, "pcwf")]:
        th, s = stable_box_pinch(half_w, t2)
        q3 = finger_frames("left", th)[2][0]
        lo, hi = q3[1] + R_JOINT, q3[1] + R_JOINT + D_LINK     # the box side spans the whole distal face
        obj = Rect(0.0, 0.5 * (lo + hi), half_w, 0.5 * (hi - lo))
        grasps.append(Grasp(gid, f"box-w{round(2 * half_w * 1000):03d}", obj, mirror_joints(th),
                            symmetric_contacts([(3, s)], mu, model), "stable",
                            "fingertip pinch, face to face; contact height root-found for fy = 0"))

    # -- enveloping grasps of cylinders: pre-shape with the proximal joints
    #    fully open, then close each joint in turn until its link touches.
    #    On the palm (it carries a contact too) or held 5 mm above it. (With this
    #    wrap, cylinders on the palm with r < 39 mm make the two distal links
    #    cross, and larger ones slip unless mu is about 0.9 or more; the lifted
    #    ones balance with mu = 0.8.)
    for gid, radius, lift, mu, model in [("envelop-cyl-r040", 0.040, 0.0, 1.0, "soft"),
                                         ("envelop-cyl-r045-lifted", 0.045, 0.005, 0.8, "soft"),
                                         ("envelop-cyl-r050-lifted", 0.050, 0.005, 0.8, "pcwf")]:
        obj = Circle(0.0, radius + lift, radius)
        start = (LIMITS[0], 0.0, 0.0)
        th, contacts = wrap_cylinder(obj, start, mu, model)
        where = "on the palm" if lift == 0 else f"{lift * 1000:g} mm above the palm"
        grasps.append(Grasp(gid, f"cyl-r{round(radius * 1000):03d}", obj, mirror_joints(th), contacts, "stable",
                            f"wrap {where}: joints closed in turn from {start} until each link touches"))
        grasps[-1].wrap_start = start

    # -- enveloping grasps of boxes held off the palm: joint 1 closes until the
    #    (outward-leaning) proximal face meets the box's bottom corner, joint 2
    #    until the middle face meets its top corner; the distal link never
    #    touches and rests where its spring balances the tendon (theta_3 picked
    #    in the middle of the range of tensions for which the grasp balances).
    for t1, t2, s1, mu, model in [(-0.50, 0.60, 0.033, 0.8, "soft"),
                                  (-0.60, 1.00, 0.025, 0.8, "pcwf")]:
        g = corner_box_envelope(t1, t2, s1, mu, model)
        g.wrap_start = (LIMITS[0], 0.0, 0.0)
        grasps.append(g)

    # -- slip: a pinch built like the stable ones (horizontal pinch force), but
    #    its normals are tilted by about 0.29 rad from that force and mu = 0.05.
    th, s, c = stable_cylinder_pinch(0.035, -0.25, 0.10)
    grasps.append(Grasp("slip-low-friction", "cyl-r035", Circle(0.0, float(c[1]), 0.035), mirror_joints(th),
                        symmetric_contacts([(3, s)], 0.05, "soft"), "slip",
                        "pinch with tilted normals and mu = 0.05"))

    # -- unbalanced: the posture of pinch-cyl-r040 with the distal joints closed
    #    0.03 rad further; the cylinder sits lower, touching the distal faces off
    #    the balance point, so the pinch forces have a net -y component.
    radius = 0.040
    th0, s0, c0 = stable_cylinder_pinch(radius, -0.30, 0.10)
    th = (th0[0], th0[1], th0[2] + 0.03)
    s, p, n, c, fx, fy, delta = cylinder_pinch_state(th, radius)
    grasps.append(Grasp("unbalanced-offset", "cyl-r040", Circle(0.0, float(c[1]), radius), mirror_joints(th),
                        symmetric_contacts([(3, s)], 0.8, "soft"), "unbalanced",
                        "pinch off the balance point (distal joints 0.03 rad past it): net y force"))

    # -- unbalanced too: a box hooked by the distal links. Proximal links splayed
    #    out, the middle ones stand vertical, flush with the box sides, and the
    #    distal faces press on the top corners (s = 0.0042 m). The hand balances,
    #    but friction on the middle links cannot carry the distal links' push
    #    toward the palm.
    phi, s3 = 0.3, 0.0042
    fr = finger_frames("left", (-phi, phi, 0.0))
    q2, q3 = fr[1][0], fr[2][0]
    half_w = -(q3[0] + HALF_T)
    top, bottom = q3[1] - s3, q2[1] + R_JOINT
    obj = Rect(0.0, 0.5 * (top + bottom), half_w, 0.5 * (top - bottom))
    th = (-phi, phi, 2 * math.atan(s3 / HALF_T))   # the distal face reaches the corner (0.006, -s3)
    contacts = symmetric_contacts([(2, 0.5 * (R_JOINT + (top - q2[1]))), (3, s3)], 0.9, "soft")
    wmm, hmm = round(2 * half_w * 1000), round((top - bottom) * 1000)
    grasps.append(Grasp("unbalanced-box-hook", f"box-w{wmm:03d}-h{hmm:03d}", obj, mirror_joints(th), contacts,
                        "unbalanced", "box hooked by the distal links, middle links flush with its sides"))
    return grasps


# ---------------------------------------------------------------------------
def fmt(v):
    v = float(v)
    if v == 0.0:
        return "0.0"
    return repr(v)


def vec(v):
    return "[" + ", ".join(fmt(x) for x in v) + "]"


def render_yaml(grasps):
    out = []
    out.append("# gripper2f-basics: the shipped hand-made grasp pool of designs/gripper2f.")
    out.append("# GENERATED FILE, do not edit by hand. Made by tools/pools/make_gripper2f_basics.py;")
    out.append("# regenerate with")
    out.append("#     /usr/bin/python3 tools/pools/make_gripper2f_basics.py")
    out.append("# (from the repository root; the script is deterministic). Check with")
    out.append("#     ./build/eigenhand analyze --pool pools/gripper2f-basics.yaml")
    out.append("# Positions and normals are in the frame of the contact's link; object_origin")
    out.append("# is the object's centre in the base frame. Objects are cylinders and boxes")
    out.append("# (circles / rectangles in the base x-y plane, extruded along z).")
    out.append("# Expected verdicts (tendon tension free, the default of `eigenhand analyze`),")
    out.append("# from the script's own independent check:")
    for g in grasps:
        out.append(f"#   {g.id:22s} {g.intent}")
    out.append("format: eigenhand-pool/1")
    out.append("design: gripper2f")
    out.append(f"friction_edges: {FRICTION_EDGES}")
    out.append("grasps:")
    for g in grasps:
        o = g.obj
        shape = (f"cylinder radius {o.r:.6g} m" if isinstance(o, Circle)
                 else f"box {2 * o.h[0]:.6g} x {2 * o.h[1]:.6g} m (x by y)")
        out.append(f"  # {g.id}: {g.note}; {shape}; expected {g.intent}")
        out.append(f"  - id: {g.id}")
        out.append(f"    object: {g.label}")
        out.append("    joints: {" + ", ".join(f"{j}: {fmt(g.joints[j])}" for j in JOINTS) + "}")
        out.append(f"    object_origin: {vec(g.origin)}")
        out.append("    contacts:")
        for c in g.contacts:
            line = (f"      - {{link: {c.link}, position: {vec(c.pos)}, normal: {vec(c.normal)}, "
                    f"friction: {fmt(c.mu)}, model: {c.model}")
            if c.model == "soft":
                line += f", torsion: {fmt(c.torsion)}"
            out.append(line + "}")
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    here = os.path.dirname(os.path.abspath(__file__))
    ap.add_argument("-o", "--output", default=os.path.join(here, "..", "..", "pools", "gripper2f-basics.yaml"))
    ap.add_argument("--check", action="store_true", help="print the summary only, write nothing")
    args = ap.parse_args()

    grasps = build_pool()
    ids = [g.id for g in grasps]
    assert len(set(ids)) == len(ids), "duplicate ids"
    bad = False
    for g in grasps:
        errs = check_geometry(g)
        if g.wrap_start is not None:
            errs += check_wrap(g, g.wrap_start)
        res = check_equilibrium(g)
        th = [g.joints[f"left_{i}"] for i in (1, 2, 3)]
        ok = "ok" if res["verdict"] == g.intent and not errs else "MISMATCH"
        print(f"{g.id:24s} object {g.label:14s} expected {res['verdict']:10s} (intended {g.intent}) {ok}")
        print(f"    theta_left = theta_right = ({th[0]:.6f}, {th[1]:.6f}, {th[2]:.6f}); {len(g.contacts)} contacts;"
              f" {g.note}")
        if len(g.contacts) == 2 and g.contacts[0].link == "left_3":
            q, rot = finger_frames("left", th)[2]
            fx, fy, delta = planar_finger_solve(th, [q + rot @ g.contacts[0].pos])
            n = rot @ g.contacts[0].normal
            f = np.array([fx, fy, 0.0])
            nu, ft = f @ n, np.linalg.norm(f - (f @ n) * n)
            print(f"    planar pinch: delta = {delta:.9g} N, left force on the object = ({fx:.9g}, {fy:.3g}) N,"
                  f" nu = {nu:.9g} N each, |f_t|/nu = {ft / nu:.4f} (mu {g.contacts[0].mu}), net object force"
                  f" (0, {2 * fy:.3g}) N")
        if res["verdict"] == "stable":
            lo, hi = res["delta_range"]
            print(f"    LP: balances for delta in [{lo:.9g}, {hi:.9g}] N; least sum_nu = {res['sum_nu']:.9g} N"
                  f" (delta {res['delta']:.9g} N), nu = {np.array2string(res['nu'], precision=6)}")
        elif res["verdict"] == "unbalanced":
            print(f"    QP: least |W G x| = {res['unbalanced']:.6g} at delta = {res['delta']:.9g} N,"
                  f" sum_nu = {res['sum_nu']:.6g} N")
        else:
            print("    LP: no contact forces within friction and no delta >= 0 meet the hand's balance")
        for e in errs:
            print(f"    GEOMETRY: {e}")
        if errs or res["verdict"] != g.intent:
            bad = True
    counts = {v: sum(g.intent == v for g in grasps) for v in ("stable", "unbalanced", "slip")}
    print(f"{len(grasps)} grasps: " + ", ".join(f"{n} {v}" for v, n in counts.items()))
    if bad:
        print("error: some grasp is inconsistent or does not have its intended verdict", file=sys.stderr)
        return 1
    text = render_yaml(grasps)
    round_trip(text, grasps)
    if not args.check:
        with open(args.output, "w") as fh:
            fh.write(text)
        print(f"wrote {os.path.normpath(args.output)}")
    return 0


def round_trip(text, grasps):
    """Parse the rendered YAML back (PyYAML, when installed) and check that it
    holds exactly the numbers that were checked."""
    try:
        import yaml
    except ImportError:
        print("note: PyYAML not installed, round-trip check skipped")
        return
    doc = yaml.safe_load(text)
    assert doc["format"] == "eigenhand-pool/1" and doc["design"] == "gripper2f"
    assert len(doc["grasps"]) == len(grasps)
    for d, g in zip(doc["grasps"], grasps):
        assert d["id"] == g.id and d["joints"] == g.joints, g.id
        assert d["object_origin"] == [float(x) for x in g.origin], g.id
        for dc, c in zip(d["contacts"], g.contacts):
            assert dc["link"] == c.link and dc["position"] == [float(x) for x in c.pos], g.id
            assert dc["normal"] == [float(x) for x in c.normal] and dc["friction"] == c.mu, g.id
            assert dc["model"] == c.model and dc.get("torsion") == c.torsion, g.id


if __name__ == "__main__":
    sys.exit(main())

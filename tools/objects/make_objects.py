#!/usr/bin/python3
"""Generate the test-object meshes of pools/objects/.

The thesis' five test objects (thesis Figure 6.2: glass, flask, mug, phone, toy
airplane) at realistic sizes, plus three primitives (cylinder, box, sphere), as
closed, outward-wound (counter-clockwise seen from outside), 2-manifold
triangle meshes in metres, written as Wavefront OBJ. The cylinder is also
written as OFF, STL and PLY (ASCII), so that every mesh format the project
reads has a shipped example. pools/objects/README.md is written too (its table
is computed here, so that it cannot drift from the meshes).

Python 3 standard library only; nothing is downloaded, no third-party mesh is
used. The output is byte-identical on every run: every coordinate is rounded
to float32 (what assimp stores) and printed with '%.9g', which round-trips a
float32 exactly.

    /usr/bin/python3 tools/objects/make_objects.py               # writes pools/objects/
    /usr/bin/python3 tools/objects/make_objects.py -o DIR        # writes DIR instead
    /usr/bin/python3 tools/objects/make_objects.py --check DIR   # regenerates into a temporary
                                                                 # folder, compares byte for byte
                                                                 # with DIR (exit 1 on a difference)

Frame of every object: origin at the centre of its axis-aligned bounding box,
z up (the object's own "up": the glass, flask and mug stand on their base, the
phone lies on its back, the airplane sits level with its nose towards -x).

Every mesh is checked before it is written: each directed edge occurs once and
its reverse once (closed, oriented 2-manifold), each shell is a topological
sphere (V - E + F = 2) with a positive signed volume, no two vertices coincide,
no triangle is degenerate, and the bounding box is the design's to 1e-9 m.
"""
import argparse
import filecmp
import math
import os
import shutil
import struct
import sys
import tempfile

# ---------------------------------------------------------------------------
# 2-D helpers (profiles in the (r, z) half-plane, outlines in the x-y plane)

ARC_STEP_DEG = 22.5  # largest angle between two samples of an arc or fillet


def cs_deg(a):
    """cos and sin of an angle in degrees, exact at multiples of 90."""
    q = a / 90.0
    if q == math.floor(q):
        return [(1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0)][int(q) % 4]
    r = math.radians(a)
    return math.cos(r), math.sin(r)


def unit(v):
    n = math.hypot(v[0], v[1])
    return (v[0] / n, v[1] / n)


def arc_interior(c, radius, a0, a1, step=ARC_STEP_DEG):
    """Points of the arc of centre c from angle a0 to a1 (degrees, either
    direction), both ends excluded. Every multiple of 90 degrees strictly inside
    is a sample, so the arc's extreme points in x and y are vertices and a
    polygon's bounding box is the smooth curve's."""
    eps = 1e-6
    lo, hi = min(a0, a1), max(a0, a1)
    breaks = [a0]
    k = math.floor(lo / 90.0) + 1
    quad = [90.0 * j for j in range(k, int(math.ceil(hi / 90.0)) + 1) if lo + eps < 90.0 * j < hi - eps]
    breaks += quad if a1 > a0 else quad[::-1]
    breaks.append(a1)
    pts = []
    for i in range(len(breaks) - 1):
        b0, b1 = breaks[i], breaks[i + 1]
        n = max(1, int(math.ceil(abs(b1 - b0) / step - 1e-9)))
        for j in range(1, n + 1):
            if i == len(breaks) - 2 and j == n:
                break  # a1 itself: the caller adds the exact end point
            a = b1 if j == n else b0 + (b1 - b0) * j / n
            co, si = cs_deg(a)
            pts.append((c[0] + radius * co, c[1] + radius * si))
    return pts


def fillet(prev, p, nxt, radius):
    """The corner p (between prev and nxt) rounded with a tangent arc of the
    given radius: returns [tangent point in, arc samples..., tangent point out]."""
    u = unit((p[0] - prev[0], p[1] - prev[1]))
    v = unit((nxt[0] - p[0], nxt[1] - p[1]))
    turn = math.atan2(u[0] * v[1] - u[1] * v[0], u[0] * v[0] + u[1] * v[1])
    d = radius * math.tan(abs(turn) / 2.0)
    assert d < math.dist(prev, p) and d < math.dist(p, nxt), "fillet does not fit"
    t_in = (p[0] - d * u[0], p[1] - d * u[1])
    t_out = (p[0] + d * v[0], p[1] + d * v[1])
    n = (-u[1], u[0]) if turn > 0 else (u[1], -u[0])
    c = (t_in[0] + radius * n[0], t_in[1] + radius * n[1])
    a0 = math.degrees(math.atan2(t_in[1] - c[1], t_in[0] - c[0]))
    a1 = a0 + math.degrees(turn)
    return [t_in] + arc_interior(c, radius, a0, a1) + [t_out]


def filleted_polyline(corners):
    """corners: [(point, fillet radius or 0), ...]; the first and last are kept."""
    out = [corners[0][0]]
    for i in range(1, len(corners) - 1):
        p, r = corners[i]
        if r > 0:
            out += fillet(corners[i - 1][0], p, corners[i + 1][0], r)
        else:
            out.append(p)
    out.append(corners[-1][0])
    return out


def subdivide(pts, max_len):
    """Splits every segment longer than max_len into equal parts."""
    out = [pts[0]]
    for a, b in zip(pts, pts[1:]):
        n = max(1, int(math.ceil(math.dist(a, b) / max_len - 1e-9)))
        for j in range(1, n):
            out.append((a[0] + (b[0] - a[0]) * j / n, a[1] + (b[1] - a[1]) * j / n))
        out.append(b)
    return out


# ---------------------------------------------------------------------------
# 3-D shells: (vertices, triangles), triangles counter-clockwise seen from outside


def circle(n):
    assert n % 4 == 0, "a multiple of 4 puts vertices on the x and y extremes"
    return [cs_deg(360.0 * k / n) for k in range(n)]


def revolve(profile, n):
    """Solid of revolution about z of a profile [(r, z), ...] that starts and
    ends on the axis (r = 0, a pole) and keeps the material on its left (walk
    it counter-clockwise around the solid's half cross-section)."""
    assert profile[0][0] == 0.0 and profile[-1][0] == 0.0
    assert all(r > 0 for r, _ in profile[1:-1])
    ring = circle(n)
    verts = [(0.0, 0.0, profile[0][1])]
    for r, z in profile[1:-1]:
        verts += [(r * c, r * s, z) for c, s in ring]
    verts.append((0.0, 0.0, profile[-1][1]))
    rings = len(profile) - 2
    top = len(verts) - 1

    def idx(j, k):  # ring j (0-based, profile point j + 1), sector k
        return 1 + j * n + k % n

    faces = []
    for k in range(n):
        faces.append((0, idx(0, k + 1), idx(0, k)))
    for j in range(rings - 1):
        for k in range(n):
            faces.append((idx(j, k), idx(j, k + 1), idx(j + 1, k + 1)))
            faces.append((idx(j, k), idx(j + 1, k + 1), idx(j + 1, k)))
    for k in range(n):
        faces.append((idx(rings - 1, k), idx(rings - 1, k + 1), top))
    return verts, faces


def tube(centres, normals, binormals, rho, m):
    """A tube of radius rho swept along a polyline, capped flat at both ends.
    (normal, binormal, tangent) must be right-handed at every centre."""
    ring = circle(m)
    verts = []
    for c, nv, bv in zip(centres, normals, binormals):
        for co, si in ring:
            verts.append(tuple(c[i] + rho * (co * nv[i] + si * bv[i]) for i in range(3)))
    p = len(centres)
    start, end = len(verts), len(verts) + 1
    verts += [tuple(centres[0]), tuple(centres[-1])]

    def idx(i, k):
        return i * m + k % m

    faces = []
    for i in range(p - 1):
        for k in range(m):
            faces.append((idx(i, k), idx(i, k + 1), idx(i + 1, k + 1)))
            faces.append((idx(i, k), idx(i + 1, k + 1), idx(i + 1, k)))
    for k in range(m):
        faces.append((start, idx(0, k + 1), idx(0, k)))
        faces.append((end, idx(p - 1, k), idx(p - 1, k + 1)))
    return verts, faces


def slab(half_x, half_y, corner_r, thickness, edge_r, max_len):
    """A rounded-corner slab centred at the origin: outline a rectangle
    2 half_x by 2 half_y with corner radius corner_r (x-y plane), thickness
    along z, the outline's top and bottom edges rounded with radius edge_r
    (edge_r = thickness / 2 gives a fully round edge)."""
    assert 0 < edge_r <= thickness / 2 and edge_r < corner_r < min(half_x, half_y)
    centres = [(half_x - corner_r, half_y - corner_r), (-half_x + corner_r, half_y - corner_r),
               (-half_x + corner_r, -half_y + corner_r), (half_x - corner_r, -half_y + corner_r)]
    m = int(math.ceil(90.0 / ARC_STEP_DEG))
    outline = []  # (point, outward normal), counter-clockwise seen from +z
    for q in range(4):
        cq = centres[q]
        for i in range(m + 1):
            nrm = cs_deg(90.0 * q + 90.0 * i / m) if i < m else cs_deg(90.0 * (q + 1))
            outline.append(((cq[0] + corner_r * nrm[0], cq[1] + corner_r * nrm[1]), nrm))
        a = outline[-1][0]
        cn = centres[(q + 1) % 4]
        nn = cs_deg(90.0 * (q + 1))
        b = (cn[0] + corner_r * nn[0], cn[1] + corner_r * nn[1])
        for p in subdivide([a, b], max_len)[1:-1]:
            outline.append((p, nn))
    # Profile (inset d <= 0 along the outline normal, z), from the top face down the side.
    h2 = thickness / 2.0
    prof = [(-edge_r, h2)]
    prof += arc_interior((-edge_r, h2 - edge_r), edge_r, 90.0, 0.0)
    prof.append((0.0, h2 - edge_r))
    if h2 - edge_r > 0:
        prof += subdivide([(0.0, h2 - edge_r), (0.0, -(h2 - edge_r))], max_len)[1:]
    prof += arc_interior((-edge_r, -(h2 - edge_r)), edge_r, 0.0, -90.0)
    prof.append((-edge_r, -h2))
    s = len(outline)
    verts = []
    for d, z in prof:
        for (p, nrm) in outline:
            verts.append((p[0] + d * nrm[0], p[1] + d * nrm[1], z))
    top, bottom = len(verts), len(verts) + 1
    verts += [(0.0, 0.0, h2), (0.0, 0.0, -h2)]

    def idx(k, j):
        return k * s + j % s

    faces = []
    for j in range(s):
        faces.append((top, idx(0, j), idx(0, j + 1)))
    for k in range(len(prof) - 1):
        for j in range(s):
            faces.append((idx(k, j), idx(k + 1, j), idx(k + 1, j + 1)))
            faces.append((idx(k, j), idx(k + 1, j + 1), idx(k, j + 1)))
    last = len(prof) - 1
    for j in range(s):
        faces.append((bottom, idx(last, j + 1), idx(last, j)))
    return verts, faces


def box_grid(size, cell):
    """A box centred at the origin, each face a grid of squares of about cell."""
    n = [max(1, int(round(size[a] / cell))) for a in range(3)]
    index = {}
    verts = []

    def vid(ijk):
        if ijk not in index:
            index[ijk] = len(verts)
            verts.append(tuple(-size[a] / 2 + size[a] * ijk[a] / n[a] for a in range(3)))
        return index[ijk]

    faces = []
    for a in range(3):
        b, c = (a + 1) % 3, (a + 2) % 3
        for side in (0, 1):
            for i in range(n[b]):
                for j in range(n[c]):
                    quad = []
                    for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        ijk = [0, 0, 0]
                        ijk[a] = n[a] * side
                        ijk[b], ijk[c] = i + di, j + dj
                        quad.append(vid(tuple(ijk)))
                    if side == 0:
                        quad.reverse()
                    faces.append((quad[0], quad[1], quad[2]))
                    faces.append((quad[0], quad[2], quad[3]))
    return verts, faces


def transform(shell, fn):
    verts, faces = shell
    return [fn(v) for v in verts], faces


def translate(shell, t):
    return transform(shell, lambda v: (v[0] + t[0], v[1] + t[1], v[2] + t[2]))


# ---------------------------------------------------------------------------
# The objects. Each: shells [(name, shell)], design bounding box (lo, hi) in
# construction coordinates, and the words for the README.


def glass():
    r_bot, r_top, height = 0.030, 0.035, 0.120  # outer radii at base and rim, height
    wall, base = 0.0025, 0.010                     # wall thickness, solid base thickness
    f_out, f_in = 0.003, 0.004                     # outer heel fillet, inner bottom fillet
    rho = wall / 2.0                               # the rim is a half-round of the wall
    c = (r_top - rho, height - rho)
    p0 = (r_bot, 0.0)
    dx, dz = c[0] - p0[0], c[1] - p0[1]
    length = math.hypot(dx, dz)
    beta = math.asin(rho / length)
    d = unit((dx, dz))
    w = (d[0] * math.cos(beta) + d[1] * math.sin(beta), -d[0] * math.sin(beta) + d[1] * math.cos(beta))
    t1 = (c[0] + rho * w[1], c[1] - rho * w[0])        # outer wall meets the rim
    a_start = math.degrees(math.atan2(-w[0], w[1]))    # -taper angle
    t2 = (c[0] - rho * w[1], c[1] + rho * w[0])        # rim meets the inner wall (antipodal)
    s = (t2[1] - base) / w[1]
    q = (t2[0] - s * w[0], base)                       # inner wall meets the inner bottom
    prof = [(0.0, 0.0)] + fillet((0.0, 0.0), p0, t1, f_out) + [t1]
    prof += arc_interior(c, rho, a_start, a_start + 180.0) + [t2]
    prof += fillet(t2, q, (0.0, base), f_in) + [(0.0, base)]
    prof = subdivide(prof, 0.015)
    shell = revolve(prof, 40)
    taper = -a_start
    return dict(
        shells=[("glass", shell)],
        box=((-r_top, -r_top, 0.0), (r_top, r_top, height)),
        what=f"drinking glass (tumbler): a solid of revolution with outer and inner wall, "
             f"{wall * 1000:g} mm wall, half-round rim, {base * 1000:g} mm solid base; open top; "
             f"tapered {taper:.1f} deg from {2 * r_bot * 100:g} cm at the base to {2 * r_top * 100:g} cm at the rim",
        source="estimate of a typical ~300 ml tumbler (the thesis gives no dimensions)")


def flask():
    r_base, r_neck, height = 0.045, 0.0125, 0.150
    corners = [((0.0, 0.0), 0), ((r_base, 0.0), 0.006), ((r_base, 0.020), 0.025),
               ((r_neck, 0.105), 0.012), ((r_neck, height), 0.003), ((0.0, height), 0)]
    prof = subdivide(filleted_polyline(corners), 0.015)
    return dict(
        shells=[("flask", revolve(prof, 48))],
        box=((-r_base, -r_base, 0.0), (r_base, r_base, height)),
        what=f"Erlenmeyer (conical) flask, solid: {2 * r_base * 100:g} cm base with a rounded heel, "
             f"conical body up to 10.5 cm, cylindrical neck {2 * r_neck * 100:g} cm in diameter, rounded top",
        source="estimate of a 250 ml-class narrow-neck Erlenmeyer flask (the thesis gives no dimensions)")


MUG_HANDLE = dict(x_c=0.038, z_c=0.050, a=0.027, b=0.025, rho=0.005, segments=32, sides=16)


def mug():
    r, height, wall, base = 0.040, 0.095, 0.004, 0.008
    corners = [((0.0, 0.0), 0), ((r, 0.0), 0.004), ((r, height), 0.0018), ((r - wall, height), 0.0018),
               ((r - wall, base), 0.005), ((0.0, base), 0)]
    body = revolve(subdivide(filleted_polyline(corners), 0.015), 48)
    # Handle: a tube along half an ellipse in the x-z plane, from its top point
    # (x_c, z_c + b) out through (x_c + a, z_c) to its bottom point; at both ends
    # the tube runs radially (along x) and is capped inside the body wall.
    h = MUG_HANDLE
    centres, normals, binormals = [], [], []
    for i in range(h["segments"] + 1):
        co, si = cs_deg(180.0 * i / h["segments"])  # t = pi i / P; x = x_c + a sin t, z = z_c + b cos t
        centres.append((h["x_c"] + h["a"] * si, 0.0, h["z_c"] + h["b"] * co))
        tx, tz = unit((h["a"] * co, -h["b"] * si))
        nx, nz = unit((h["b"] * si, h["a"] * co))  # away from the ellipse's centre
        normals.append((nx, 0.0, nz))
        binormals.append((0.0, tz * nx - tx * nz, 0.0))  # tangent x normal
    handle = tube(centres, normals, binormals, h["rho"], h["sides"])
    x_max = h["x_c"] + h["a"] + h["rho"]
    cap = math.hypot(h["x_c"], h["rho"])
    assert r - wall < h["x_c"] and cap < r * math.cos(math.pi / 48)  # caps buried in the wall
    return dict(
        shells=[("body", body), ("handle", handle)],
        box=((-r, -r, 0.0), (x_max, r, height)),
        what=f"mug: a cylindrical cup {2 * r * 100:g} cm in diameter, {height * 100:g} cm tall, {wall * 1000:g} mm wall, "
             f"{base * 1000:g} mm base, rounded rim; handle on +x: a {2 * h['rho'] * 100:g} cm tube along half an "
             f"ellipse, {2 * (h['b'] + h['rho']) * 100:g} cm tall outside, sticking out "
             f"{(x_max - r) * 100:g} cm; two shells (body, handle), the handle's capped ends buried in the wall "
             f"(between r = {h['x_c'] * 1000:g} and {cap * 1000:.1f} mm, inside the {r - wall:g}-{r:g} m wall), "
             f"so their union is one solid and the surfaces cross where the handle enters the wall",
        source="estimate of a standard 11 oz (325 ml) mug, about 8.2 x 9.5 cm (the thesis gives no dimensions)")


def phone():
    size = (0.070, 0.145, 0.008)
    shell = slab(size[0] / 2, size[1] / 2, 0.009, size[2], 0.003, 0.010)
    return dict(
        shells=[("phone", shell)],
        box=(tuple(-x / 2 for x in size), tuple(x / 2 for x in size)),
        what="phone: a slab 7 x 14.5 x 0.8 cm, 9 mm corner radius in plan, 3 mm rounded edges, lying on its back (screen up, long side along y)",
        source="estimate of a typical 6-inch-class smartphone (the thesis gives no dimensions)")


def airplane():
    length, r_f = 0.200, 0.014
    # Fuselage along +x: elliptic nose 3 cm, cylinder to 12 cm, cone to a rounded tail tip.
    nose = 0.030
    prof = [(0.0, 0.0)]
    steps = 6
    for i in range(1, steps + 1):
        co, si = cs_deg(90.0 * i / steps)
        prof.append((r_f * si, nose * (1.0 - co)))
    r_tip, x_cone = 0.004, 0.196
    prof += [(r_f, 0.120), (r_tip, x_cone)]
    prof += arc_interior((0.0, x_cone), r_tip, 0.0, 90.0) + [(0.0, length)]  # (r, x) profile
    fus = revolve(subdivide(prof, 0.015), 24)
    fus = transform(fus, lambda v: (v[2], v[0], v[1]))  # axis z -> x (a rotation: x->y, y->z, z->x)
    wing = translate(slab(0.025, 0.090, 0.015, 0.006, 0.003, 0.015), (0.075, 0.0, -0.004))
    stab = translate(slab(0.0125, 0.035, 0.010, 0.004, 0.002, 0.015), (0.178, 0.0, 0.002))
    fin = slab(0.014, 0.020, 0.008, 0.004, 0.002, 0.015)
    fin = transform(fin, lambda v: (v[0] + 0.176, -v[2], v[1] + 0.020))  # rotation about x by +90 deg
    return dict(
        shells=[("fuselage", fus), ("wing", wing), ("stabilizer", stab), ("fin", fin)],
        box=((0.0, -0.090, -r_f), (length, 0.090, 0.040)),
        what="toy airplane, nose towards -x: fuselage 20 cm long, 2.8 cm in diameter (elliptic nose, "
             "conical tail); wing 18 cm span x 5 cm chord x 6 mm; tailplane 7 cm span; fin 4 cm tall; "
             "four shells (fuselage, wing, stabilizer, fin) that overlap: each of wing, stabilizer and fin "
             "passes through or into the fuselage, so their union is one solid",
        source="estimate of a small toy airplane (the thesis gives no dimensions)")


CYLINDER = dict(radius=0.035, height=0.120, sides=64)
SPHERE = dict(radius=0.040, sectors=48, stacks=24)
BOX = dict(size=(0.060, 0.080, 0.100))


def cylinder():
    r, h, n = CYLINDER["radius"], CYLINDER["height"], CYLINDER["sides"]
    prof = subdivide([(0.0, -h / 2), (r, -h / 2), (r, h / 2), (0.0, h / 2)], 0.012)
    return dict(
        shells=[("cylinder", revolve(prof, n))],
        box=((-r, -r, -h / 2), (r, r, h / 2)),
        what=f"cylinder r {r:g} m, h {h:g} m, axis z: a prism over the inscribed regular {n}-gon "
             f"(volume ratio sin(2pi/{n})/(2pi/{n}) = {math.sin(2 * math.pi / n) / (2 * math.pi / n):.6f})",
        source="primitive")


def box():
    s = BOX["size"]
    return dict(
        shells=[("box", box_grid(s, 0.010))],
        box=(tuple(-x / 2 for x in s), tuple(x / 2 for x in s)),
        what=f"box {s[0]:g} x {s[1]:g} x {s[2]:g} m, each face a grid of 1 cm squares (exact volume)",
        source="primitive")


def sphere():
    r, n, m = SPHERE["radius"], SPHERE["sectors"], SPHERE["stacks"]
    prof = []
    for i in range(m + 1):
        co, si = cs_deg(180.0 * i / m)
        prof.append((0.0 if i in (0, m) else r * si, -r * co))
    return dict(
        shells=[("sphere", revolve(prof, n))],
        box=((-r, -r, -r), (r, r, r)),
        what=f"sphere r {r:g} m: UV sphere, {n} sectors x {m} stacks, vertices on the sphere "
             f"(inscribed, convex; volume between (4/3)pi (r cos(pi/{n}) cos(pi/{2 * m}))^3 and (4/3)pi r^3)",
        source="primitive")


OBJECTS = [("glass", glass), ("flask", flask), ("mug", mug), ("phone", phone), ("airplane", airplane),
           ("cylinder", cylinder), ("box", box), ("sphere", sphere)]


# ---------------------------------------------------------------------------
# Assembly, checks, output


def f32(x):
    return struct.unpack("<f", struct.pack("<f", x))[0] + 0.0


def assemble(obj):
    """Moves the object so that its bounding-box centre is the origin, rounds to
    float32, and returns (vertices, faces, shell ranges [(name, first face, end)])."""
    lo, hi = obj["box"]
    centre = [(lo[a] + hi[a]) / 2 for a in range(3)]
    verts, faces, shells = [], [], []
    for name, (sv, sf) in obj["shells"]:
        base = len(verts)
        first = len(faces)
        verts += [tuple(f32(v[a] - centre[a]) for a in range(3)) for v in sv]
        faces += [tuple(base + i for i in f) for f in sf]
        shells.append((name, first, len(faces)))
    return verts, faces, shells


def signed_volume(verts, faces):
    vol = 0.0
    for a, b, c in faces:
        pa, pb, pc = verts[a], verts[b], verts[c]
        vol += (pa[0] * (pb[1] * pc[2] - pb[2] * pc[1]) - pa[1] * (pb[0] * pc[2] - pb[2] * pc[0]) +
                pa[2] * (pb[0] * pc[1] - pb[1] * pc[0]))
    return vol / 6.0


def check(name, obj, verts, faces, shells):
    assert len(set(verts)) == len(verts), f"{name}: coincident vertices"
    directed = {}
    for f in faces:
        assert len(set(f)) == 3, f"{name}: degenerate triangle"
        p = [verts[i] for i in f]
        u = [p[1][a] - p[0][a] for a in range(3)]
        v = [p[2][a] - p[0][a] for a in range(3)]
        cr = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        assert math.sqrt(sum(x * x for x in cr)) > 1e-12, f"{name}: zero-area triangle"
        for i in range(3):
            e = (f[i], f[(i + 1) % 3])
            assert e not in directed, f"{name}: edge {e} used twice in one direction"
            directed[e] = True
    for a, b in directed:
        assert (b, a) in directed, f"{name}: boundary edge"
    for sname, first, end in shells:
        sf = faces[first:end]
        sv = {i for f in sf for i in f}
        edges = {frozenset((f[i], f[(i + 1) % 3])) for f in sf for i in range(3)}
        assert len(sv) - len(edges) + len(sf) == 2, f"{name}/{sname}: not a topological sphere"
        assert signed_volume(verts, sf) > 0, f"{name}/{sname}: inward"
    lo, hi = obj["box"]
    for a in range(3):
        size = hi[a] - lo[a]
        got_lo = min(v[a] for v in verts)
        got_hi = max(v[a] for v in verts)
        assert abs(got_lo + size / 2) < 1e-8 and abs(got_hi - size / 2) < 1e-8, \
            f"{name}: bounding box axis {a}: {got_lo} .. {got_hi}, design {size}"


def num(x):
    return "%.9g" % (x + 0.0)


def vtext(v):
    return " ".join(num(x) for x in v)


def write(path, text):
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)


HEADER = ("generated by tools/objects/make_objects.py (do not edit); units: metres; "
          "frame: origin at the bounding-box centre, z up")


def write_obj(path, name, verts, faces, shells):
    out = [f"# eigenhand test object '{name}', {HEADER}\n",
           f"# {len(verts)} vertices, {len(faces)} triangles, {len(shells)} closed shell(s)\n"]
    out += ["v " + vtext(v) + "\n" for v in verts]
    for sname, first, end in shells:
        out.append(f"o {sname}\n")
        out += ["f %d %d %d\n" % (f[0] + 1, f[1] + 1, f[2] + 1) for f in faces[first:end]]
    write(path, "".join(out))


def write_off(path, verts, faces):
    out = ["OFF\n", "%d %d 0\n" % (len(verts), len(faces))]
    out += [vtext(v) + "\n" for v in verts]
    out += ["3 %d %d %d\n" % f for f in faces]
    write(path, "".join(out))


def write_ply(path, name, verts, faces):
    out = ["ply\n", "format ascii 1.0\n", f"comment eigenhand test object '{name}', {HEADER}\n",
           "element vertex %d\n" % len(verts), "property float x\n", "property float y\n", "property float z\n",
           "element face %d\n" % len(faces), "property list uchar int vertex_indices\n", "end_header\n"]
    out += [vtext(v) + "\n" for v in verts]
    out += ["3 %d %d %d\n" % f for f in faces]
    write(path, "".join(out))


def write_stl(path, name, verts, faces):
    out = [f"solid {name}\n"]
    for f in faces:
        p = [verts[i] for i in f]
        u = [p[1][a] - p[0][a] for a in range(3)]
        v = [p[2][a] - p[0][a] for a in range(3)]
        n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        ln = math.sqrt(sum(x * x for x in n))
        out.append("  facet normal " + vtext(tuple(f32(x / ln) for x in n)) + "\n    outer loop\n")
        out += ["      vertex " + vtext(q) + "\n" for q in p]
        out.append("    endloop\n  endfacet\n")
    out.append(f"endsolid {name}\n")
    write(path, "".join(out))


README_HEAD = """# Test objects (meshes)

Generated by `tools/objects/make_objects.py` (Python 3 standard library, no
third-party meshes, nothing downloaded); this file is written by it too, so
edit the script, not this file. The thesis' five test objects (thesis
Figure 6.2: glass, flask, mug, phone, toy airplane) and three primitives.

Every mesh is a closed, consistently outward-wound (counter-clockwise seen
from outside), 2-manifold triangle mesh in **metres**, Wavefront OBJ, one `o`
group per closed shell. **Frame: the origin is the centre of the object's
axis-aligned bounding box, z is the object's up axis** (the glass, flask and
mug stand on their base at z = -height/2; the phone lies on its back; the
airplane sits level with its nose towards -x). Each shell is a topological
sphere with a positive signed volume. Objects made of several shells (mug,
airplane) have shells that overlap: their union is the solid, and the signed
volume of the whole file counts the overlap twice.

Sizes are the bounding box (x by y by z, metres); coordinates are float32
values (what assimp reads), so sizes hold to about 1e-8 m.

| file | size (m) | triangles | shells | what it models | dimensions from |
|---|---|---|---|---|---|
"""

README_TAIL = """
The cylinder is also written as `cylinder.off`, `cylinder.stl` (ASCII) and
`cylinder.ply` (ASCII): the same vertices and triangles as `cylinder.obj`, so
that each mesh format the project reads (OFF, OBJ, STL, PLY) has a shipped
example.

None of the dimensions is measured from a real object or taken from the thesis
(its Figure 6.2 shows the objects but gives no sizes): they are documented
estimates of typical objects, chosen so that the SDM hand can grasp them (the
mug's handle, for instance, is a 1 cm tube in a 6 cm loop, about 2 cm of
clearance between it and the body).

`household-2f.yaml` in this folder is something else: the planar object list
(circles and rectangles) from which `eigenhand pool build-planar` builds
`pools/household-2f.yaml` (see `pools/README.md`); the generator leaves it alone.

## Regenerating

    /usr/bin/python3 tools/objects/make_objects.py              # rewrites the meshes and this README
    /usr/bin/python3 tools/objects/make_objects.py --check pools/objects

The output is byte-identical on every run (float32 coordinates printed with
`%.9g`); `--check` regenerates into a temporary folder and compares byte for
byte (the ctest `object_meshes_regenerate`). The generator checks every mesh
before writing it (closed, oriented, 2-manifold, no coincident vertices, each
shell a sphere with positive volume, bounding box as designed);
`tests/geometry/test_object_meshes.cpp` checks the files again as loaded
through `eigenhand::geometry::load_mesh`.
"""


def generate(out_dir):
    os.makedirs(out_dir, exist_ok=True)
    rows = []
    written = []
    for name, make in OBJECTS:
        obj = make()
        verts, faces, shells = assemble(obj)
        check(name, obj, verts, faces, shells)
        write_obj(os.path.join(out_dir, name + ".obj"), name, verts, faces, shells)
        written.append(name + ".obj")
        if name == "cylinder":
            write_off(os.path.join(out_dir, "cylinder.off"), verts, faces)
            write_stl(os.path.join(out_dir, "cylinder.stl"), name, verts, faces)
            write_ply(os.path.join(out_dir, "cylinder.ply"), name, verts, faces)
            written += ["cylinder.off", "cylinder.stl", "cylinder.ply"]
        lo, hi = obj["box"]
        size = " x ".join("%.4g" % (hi[a] - lo[a]) for a in range(3))
        rows.append(f"| `{name}.obj` | {size} | {len(faces)} | {len(shells)} ({', '.join(s[0] for s in shells)}) "
                    f"| {obj['what']} | {obj['source']} |\n")
    write(os.path.join(out_dir, "README.md"), README_HEAD + "".join(rows) + README_TAIL)
    written.append("README.md")
    return written


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    here = os.path.dirname(os.path.abspath(__file__))
    ap.add_argument("-o", "--out", default=os.path.join(here, "..", "..", "pools", "objects"))
    ap.add_argument("--check", metavar="DIR", help="regenerate into a temporary folder and compare with DIR")
    args = ap.parse_args()
    if not args.check:
        for f in generate(args.out):
            print(os.path.join(args.out, f))
        return 0
    tmp = tempfile.mkdtemp(prefix="eigenhand-objects-")
    try:
        bad = []
        for f in generate(tmp):
            ref = os.path.join(args.check, f)
            if not os.path.isfile(ref) or not filecmp.cmp(os.path.join(tmp, f), ref, shallow=False):
                bad.append(f)
        for f in bad:
            print(f"differs from a fresh run: {os.path.join(args.check, f)}", file=sys.stderr)
        if not bad:
            print(f"{args.check}: every generated file is byte-identical to a fresh run")
        return 1 if bad else 0
    finally:
        shutil.rmtree(tmp)


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Generate the Prehend object asset library (assets/objects/).

Run from anywhere (paths are found relative to this file):

    python3 assets/tools/make_meshes.py

Pure Python 3, standard library only. The output is deterministic: the same
bytes on every run (coordinates are rounded to 1 um and written with "%.6f").

Conventions for every mesh: metres, +Y up, closed (watertight) triangle
surfaces with counter-clockwise winding seen from outside (outward normals),
no degenerate triangles, vertices shared within each closed surface. A mesh
may hold several closed components (the mug's handle, the panel's button,
the hammer's head, the racket's frame); each one is closed on its own.
Before writing, every component is checked: each undirected edge is used by
exactly two triangles, once in each direction, and the signed volume is
positive.

Formats are mixed on purpose so that every mesh loader of the engine is
exercised: OBJ, ASCII STL, binary STL, ASCII PLY and binary glTF (GLB).
"""

import json
import math
import os
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
OUT_DIR = os.path.normpath(os.path.join(HERE, "..", "objects"))
MM = 0.001
GENERATOR = "make_meshes.py"


def q(c):
    """Round a coordinate (metres) to 1 um; never return -0.0."""
    r = round(c, 6)
    return 0.0 if r == 0 else r


def fmt(c):
    return "%.6f" % c


# ---------------------------------------------------------------------------
# Mesh container
# ---------------------------------------------------------------------------

class Mesh:
    """Triangles over shared vertices, grouped into closed components.

    Vertices are given in millimetres and stored in metres (rounded to 1 um);
    within a component, equal rounded positions are one vertex.
    """

    def __init__(self, name):
        self.name = name
        self.verts = []
        self.tris = []
        self.components = []  # (name, first triangle, end triangle)
        self._keys = None

    def begin(self, cname):
        assert self._keys is None
        self._keys = {}
        self._cname = cname
        self._cstart = len(self.tris)

    def end(self):
        self.components.append((self._cname, self._cstart, len(self.tris)))
        self._keys = None

    def v(self, x, y, z):
        p = (q(x * MM), q(y * MM), q(z * MM))
        idx = self._keys.get(p)
        if idx is None:
            idx = len(self.verts)
            self.verts.append(p)
            self._keys[p] = idx
        return idx

    def tri(self, a, b, c):
        if a == b or b == c or a == c:
            raise ValueError("%s: degenerate triangle %r" % (self.name, (a, b, c)))
        if tri_area(self.verts[a], self.verts[b], self.verts[c]) < 1e-12:
            raise ValueError("%s: zero-area triangle %r" % (self.name, (a, b, c)))
        self.tris.append((a, b, c))

    def quad(self, a, b, c, d):
        """Quad a-b-c-d, counter-clockwise seen from outside."""
        self.tri(a, b, c)
        self.tri(a, c, d)

    def bbox(self):
        lo = [min(p[i] for p in self.verts) for i in range(3)]
        hi = [max(p[i] for p in self.verts) for i in range(3)]
        return lo, hi


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def norm(a):
    return math.sqrt(dot(a, a))


def unit(a):
    n = norm(a)
    return (a[0] / n, a[1] / n, a[2] / n)


def tri_area(a, b, c):
    return 0.5 * norm(cross(sub(b, a), sub(c, a)))


def tri_normal(a, b, c):
    n = cross(sub(b, a), sub(c, a))
    return unit(n)


def check_closed(mesh):
    """Every component: each directed edge once, its reverse once; volume > 0."""
    for cname, t0, t1 in mesh.components:
        directed = {}
        for a, b, c in mesh.tris[t0:t1]:
            for e in ((a, b), (b, c), (c, a)):
                directed[e] = directed.get(e, 0) + 1
        for (a, b), n in directed.items():
            if n != 1 or directed.get((b, a), 0) != 1:
                raise ValueError("%s/%s: edge %d-%d is not shared by exactly two "
                                 "consistently wound triangles" % (mesh.name, cname, a, b))
        vol = 0.0
        for a, b, c in mesh.tris[t0:t1]:
            vol += dot(mesh.verts[a], cross(mesh.verts[b], mesh.verts[c])) / 6.0
        if vol <= 0:
            raise ValueError("%s/%s: signed volume %g is not positive" % (mesh.name, cname, vol))


# ---------------------------------------------------------------------------
# Builders (all inputs in millimetres)
# ---------------------------------------------------------------------------

def identity(x, y, z):
    return (x, y, z)


def lathe(m, profile, segs, xform=identity):
    """Surface of revolution about the local +Y axis.

    profile: (r, y) points from the axis to the axis, counter-clockwise in the
    (r right, y up) half plane, i.e. out along the bottom, up the outside and
    back in along the top (or down an inner cavity). Points with r == 0 are
    poles. xform maps local (x, y, z) to the mesh frame and must be a proper
    rigid motion (no mirroring).
    """
    rings = []
    for r, y in profile:
        if r == 0:
            rings.append([m.v(*xform(0.0, y, 0.0))] * segs)
        else:
            ring = []
            for j in range(segs):
                a = 2.0 * math.pi * j / segs
                ring.append(m.v(*xform(r * math.cos(a), y, r * math.sin(a))))
            rings.append(ring)
    for i in range(len(profile) - 1):
        r0, r1 = profile[i][0], profile[i + 1][0]
        for j in range(segs):
            k = (j + 1) % segs
            a, b = rings[i][j], rings[i][k]
            c, d = rings[i + 1][k], rings[i + 1][j]
            if r0 == 0:
                m.tri(a, d, c)
            elif r1 == 0:
                m.tri(a, c, b)
            else:
                m.tri(a, d, c)
                m.tri(a, c, b)


def loft(m, sections, loop=False, caps=True):
    """Connect cross-sections (lists of mm points with equal counts).

    Each section's points go counter-clockwise about the direction of travel
    (the direction from a section to the next). With loop=True the last
    section joins the first (a ring); otherwise both ends are capped with a
    fan around the section's centroid.
    """
    idx = [[m.v(*p) for p in sec] for sec in sections]
    n = len(sections[0])
    count = len(sections) if loop else len(sections) - 1
    for s in range(count):
        s1 = (s + 1) % len(sections)
        for j in range(n):
            k = (j + 1) % n
            m.quad(idx[s][j], idx[s][k], idx[s1][k], idx[s1][j])
    if caps and not loop:
        for sec, ids, first in ((sections[0], idx[0], True), (sections[-1], idx[-1], False)):
            cx = sum(p[0] for p in sec) / n
            cy = sum(p[1] for p in sec) / n
            cz = sum(p[2] for p in sec) / n
            c = m.v(cx, cy, cz)
            for j in range(n):
                k = (j + 1) % n
                if first:
                    m.tri(c, ids[k], ids[j])
                else:
                    m.tri(c, ids[j], ids[k])


# Faces of a box: (axis, side, u axis, v axis) with u x v pointing outward.
BOX_FACES = (
    (0, +1, 1, 2), (0, -1, 2, 1),
    (1, +1, 2, 0), (1, -1, 0, 2),
    (2, +1, 0, 1), (2, -1, 1, 0),
)


def grid_box(m, lists, mapping=identity, skip=()):
    """The six faces of a box, each a grid over the other two axes' values.

    lists: the coordinates (mm) along x, y and z, ascending; the faces lie at
    the first and last values. mapping moves each grid point (e.g. onto a
    rounded box). skip: (axis, side, i, j) cells left open (to attach other
    surfaces there).
    """
    skip = set(skip)
    for axis, side, u, v in BOX_FACES:
        fixed = lists[axis][-1] if side > 0 else lists[axis][0]
        lu, lv = lists[u], lists[v]
        ids = []
        for i in range(len(lu)):
            row = []
            for j in range(len(lv)):
                p = [0.0, 0.0, 0.0]
                p[axis], p[u], p[v] = fixed, lu[i], lv[j]
                row.append(m.v(*mapping(*p)))
            ids.append(row)
        for i in range(len(lu) - 1):
            for j in range(len(lv) - 1):
                if (axis, side, i, j) in skip:
                    continue
                m.quad(ids[i][j], ids[i + 1][j], ids[i + 1][j + 1], ids[i][j + 1])


def box(m, x0, x1, y0, y1, z0, z1):
    grid_box(m, ([x0, x1], [y0, y1], [z0, z1]))


# ---------------------------------------------------------------------------
# Objects
# ---------------------------------------------------------------------------

def make_table():
    """Top 1200 x 800, surface at 750, 40 thick; legs 50 x 50 inset 50."""
    m = Mesh("table")
    m.begin("table")
    xs = [-600.0, -550.0, -500.0, 500.0, 550.0, 600.0]
    zs = [-400.0, -350.0, -300.0, 300.0, 350.0, 400.0]
    legs = [(1, 1), (1, 3), (3, 1), (3, 3)]
    # Top slab, its underside open where the legs join it (one surface).
    grid_box(m, (xs, [710.0, 750.0], zs), skip=[(1, -1, i, j) for i, j in legs])
    for i, j in legs:
        # A leg: a box without its top face, sharing the slab's vertices.
        grid_box(m, ([xs[i], xs[i + 1]], [0.0, 710.0], [zs[j], zs[j + 1]]),
                 skip=[(1, +1, 0, 0)])
    m.end()
    return m


def make_counter():
    """Cabinet 1500 x 860 x 560 flush at the back, top slab 1500 x 40 x 600
    overhanging 40 at the front (-Z); one prism along X."""
    m = Mesh("counter")
    m.begin("counter")
    # Cross-section in (z, y), counter-clockwise (z right, y up).
    sec = [(-260.0, 0.0), (300.0, 0.0), (300.0, 900.0), (-300.0, 900.0),
           (-300.0, 860.0), (-260.0, 860.0)]
    n = len(sec)
    lo = [m.v(-750.0, y, z) for z, y in sec]
    hi = [m.v(750.0, y, z) for z, y in sec]
    for k in range(n):
        k1 = (k + 1) % n
        m.quad(lo[k], hi[k], hi[k1], lo[k1])
    # End caps: the hexagon split into four triangles (A B C, A C F, F C D, F D E).
    fan = [(0, 1, 2), (0, 2, 5), (5, 2, 3), (5, 3, 4)]
    for a, b, c in fan:
        m.tri(lo[a], lo[b], lo[c])   # x = -750 faces -X
        m.tri(hi[a], hi[c], hi[b])   # x = +750 faces +X
    m.end()
    return m


def make_glass():
    """Tumbler: outer radius 31 -> 36, height 120, wall 2.5, base 8."""
    def ro(y):
        return 31.0 + 5.0 * y / 120.0

    def ri(y):
        return ro(y) - 2.5

    prof = [(0.0, 0.0), (15.0, 0.0)]
    f = 1.5  # outer bottom fillet
    cx = ro(f) - f
    for a in (-90.0, -45.0, 0.0):
        t = math.radians(a)
        prof.append((cx + f * math.cos(t), f + f * math.sin(t)))
    for y in (30.0, 60.0, 90.0):
        prof.append((ro(y), y))
    rr = 1.25  # rounded rim: a half circle joining the outer and inner walls
    rc = ((ro(120.0) + ri(120.0)) / 2.0, 120.0 - rr)
    for a in (0.0, 45.0, 90.0, 135.0, 180.0):
        t = math.radians(a)
        prof.append((rc[0] + rr * math.cos(t), rc[1] + rr * math.sin(t)))
    for y in (90.0, 60.0, 30.0):
        prof.append((ri(y), y))
    g = 3.0  # inner fillet where the cavity meets the 8 mm base
    gc = (ri(8.0 + g) - g, 8.0 + g)
    for a in (0.0, -45.0, -90.0):
        t = math.radians(a)
        prof.append((gc[0] + g * math.cos(t), gc[1] + g * math.sin(t)))
    prof += [(13.0, 8.0), (0.0, 8.0)]
    m = Mesh("glass")
    m.begin("glass")
    lathe(m, prof, 64)
    m.end()
    return m


def make_mug():
    """Body: outer radius 41, height 95, wall 4, base 6; handle on +X: a tube
    of radius 6 along a half ellipse from y=20 to y=80 reaching 35 out."""
    prof = [(0.0, 0.0), (20.0, 0.0)]
    for a in (-90.0, -45.0, 0.0):
        t = math.radians(a)
        prof.append((39.0 + 2.0 * math.cos(t), 2.0 + 2.0 * math.sin(t)))
    prof += [(41.0, 35.0), (41.0, 65.0)]
    for a in (0.0, 45.0, 90.0, 135.0, 180.0):
        t = math.radians(a)
        prof.append((39.0 + 2.0 * math.cos(t), 93.0 + 2.0 * math.sin(t)))
    prof += [(37.0, 65.0), (37.0, 35.0)]
    for a in (0.0, -45.0, -90.0):
        t = math.radians(a)
        prof.append((34.0 + 3.0 * math.cos(t), 9.0 + 3.0 * math.sin(t)))
    prof += [(17.0, 6.0), (0.0, 6.0)]
    m = Mesh("mug")
    m.begin("body")
    lathe(m, prof, 64)
    m.end()

    # Handle centre line in the XY plane: straight into the wall (to x=38.5,
    # inside the 37..41 wall), then the half ellipse x = 41 + 35 sin t,
    # y = 50 - 30 cos t, t in [0, pi], then back into the wall.
    path = [(38.5, 20.0)]
    steps = 24
    for k in range(steps + 1):
        t = math.pi * k / steps
        path.append((41.0 + 35.0 * math.sin(t), 50.0 - 30.0 * math.cos(t)))
    path.append((38.5, 80.0))
    radius, around = 6.0, 16
    sections = []
    for k, p in enumerate(path):
        a = path[max(k - 1, 0)]
        b = path[min(k + 1, len(path) - 1)]
        tx, ty = b[0] - a[0], b[1] - a[1]
        n = math.hypot(tx, ty)
        tx, ty = tx / n, ty / n
        nx, ny = -ty, tx  # in-plane normal; binormal is +Z
        sec = []
        for j in range(around):
            f = 2.0 * math.pi * j / around
            c, s = math.cos(f), math.sin(f)
            sec.append((p[0] + radius * c * nx, p[1] + radius * c * ny, radius * s))
        sections.append(sec)
    m.begin("handle")
    loft(m, sections)
    m.end()
    return m


def make_bottle():
    """Solid bottle: body r 35 to y=200, shoulder to a neck r 13 at y=240,
    neck to the rounded rim at y=290."""
    prof = [(0.0, 0.0), (20.0, 0.0)]
    for a in (-90.0, -45.0, 0.0):
        t = math.radians(a)
        prof.append((32.0 + 3.0 * math.cos(t), 3.0 + 3.0 * math.sin(t)))
    prof += [(35.0, 50.0), (35.0, 100.0), (35.0, 150.0), (35.0, 200.0)]
    for k in range(1, 9):
        s = k / 8.0
        prof.append((13.0 + 11.0 * (1.0 + math.cos(math.pi * s)), 200.0 + 40.0 * s))
    prof += [(13.0, 262.0)]
    for a in (-90.0, -45.0, 0.0, 45.0, 90.0):  # rounded bead rim
        t = math.radians(a)
        prof.append((13.0 + 3.5 * math.cos(t), 286.5 + 3.5 * math.sin(t)))
    prof += [(6.0, 290.0), (0.0, 290.0)]
    m = Mesh("bottle")
    m.begin("bottle")
    lathe(m, prof, 48)
    m.end()
    return m


def make_hammer():
    """Handle r 15 along X from -150 to 150, axis at y=15; head 25 x 100 x 25
    at x 150..175, resting on y=0 (y 0..100: 15 below, 85 above the axis)."""
    m = Mesh("hammer")

    def along_x(x, y, z):  # local +Y axis -> +X, handle centred, axis at y=15
        return (y - 150.0, -x + 15.0, z)

    prof = [(0.0, 0.0), (15.0, 0.0)] + [(15.0, 50.0 * k) for k in range(1, 6)] + \
        [(15.0, 300.0), (0.0, 300.0)]
    m.begin("handle")
    lathe(m, prof, 32, along_x)
    m.end()
    m.begin("head")
    box(m, 150.0, 175.0, 0.0, 100.0, -12.5, 12.5)
    m.end()
    return m


RACKET_MID = 15.0 * math.cos(math.radians(22.5))  # handle octagon inradius


def make_racket():
    """Lying flat along +Z: octagonal handle (circumradius 15) z 0..190, a
    throat z 190..375, an oval frame 250 x 320 (z 365..685), tube section
    20 wide x 22 thick. Mid-plane at y = octagon inradius (lower face y=0)."""
    c = RACKET_MID
    m = Mesh("racket")

    def octagon(z, rx, ry):
        pts = []
        for k in range(8):
            t = math.radians(22.5 + 45.0 * k)
            pts.append((rx * math.cos(t), c + ry * math.sin(t), z))
        return pts

    r_end = 11.0 / math.cos(math.radians(22.5))  # flats 22 apart, as the frame
    sections = [octagon(0.0, 15.0, 15.0), octagon(10.0, 15.0, 15.0),
                octagon(190.0, 15.0, 15.0), octagon(280.0, 13.5, 13.4),
                octagon(375.0, 12.0, r_end)]
    m.begin("handle")
    loft(m, sections)
    m.end()

    a, b, zc, w, h = 125.0, 160.0, 525.0, 20.0, 11.0
    n = 96
    ring = []
    for k in range(n):
        t = 2.0 * math.pi * k / n
        px, pz = a * math.cos(t), zc + b * math.sin(t)
        nx, nz = math.cos(t) / a, math.sin(t) / b
        ln = math.hypot(nx, nz)
        nx, nz = nx / ln, nz / ln
        ix, iz = px - w * nx, pz - w * nz
        # Counter-clockwise about the direction of travel: outer-bottom,
        # outer-top, inner-top, inner-bottom.
        ring.append([(px, c - h, pz), (px, c + h, pz), (ix, c + h, iz), (ix, c - h, iz)])
    m.begin("frame")
    loft(m, ring, loop=True)
    m.end()
    return m


def make_pen():
    """Cylinder r 5 along +X, 140 long overall (barrel 125, cone tip 15 at +X,
    flat cap at -X); axis at y=5, centred on x=0."""
    def along_x(x, y, z):
        return (y - 70.0, -x + 5.0, z)

    prof = [(0.0, 0.0), (5.0, 0.0), (5.0, 42.0), (5.0, 84.0), (5.0, 125.0), (0.0, 140.0)]
    m = Mesh("pen")
    m.begin("pen")
    lathe(m, prof, 24, along_x)
    m.end()
    return m


def make_panel():
    """Panel 300 x 200 x 20; back face at z=0 (origin at its centre), front
    face at z=-20 facing -Z; button r 10 protruding 8 (z -28..-20; its
    closed cylinder starts 2 mm inside the panel, at z=-18)."""
    m = Mesh("panel")
    m.begin("panel")
    box(m, -150.0, 150.0, -100.0, 100.0, -20.0, 0.0)
    m.end()

    def along_minus_z(x, y, z):
        return (x, z, -y - 18.0)

    m.begin("button")
    lathe(m, [(0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (0.0, 10.0)], 32, along_minus_z)
    m.end()
    return m


def make_appliance():
    """Rounded box 55 (x) x 150 (y) x 30 (z), edge radius 10, bottom at y=0."""
    r = 10.0
    half = (27.5, 75.0, 15.0)
    inner = tuple(hv - r for hv in half)
    n_round = 4                      # steps per 45 degrees of each rounded edge
    flat_steps = (2, 20, 1)          # steps across the flat part of each axis

    def axis_list(h, steps):
        band = [h + r * math.tan(math.radians(45.0 * k / n_round)) for k in range(1, n_round)]
        band.append(h + r)
        flat = [-h + 2.0 * h * k / steps for k in range(steps + 1)]
        return [-v for v in reversed(band)] + flat + band

    lists = tuple(axis_list(inner[i], flat_steps[i]) for i in range(3))

    def onto_rounded(x, y, z):
        p = (x, y, z)
        cq = tuple(max(-inner[i], min(inner[i], p[i])) for i in range(3))
        d = sub(p, cq)
        dn = norm(d)
        out = tuple(cq[i] + r * d[i] / dn for i in range(3))
        return (out[0], out[1] + half[1], out[2])

    m = Mesh("appliance")
    m.begin("appliance")
    grid_box(m, lists, onto_rounded)
    m.end()
    return m


# ---------------------------------------------------------------------------
# Writers
# ---------------------------------------------------------------------------

def header_lines(m, what):
    lo, hi = m.bbox()
    return [
        "%s: generated by %s (Prehend asset library); do not edit by hand." % (m.name, GENERATOR),
        what,
        "Units metres, +Y up; bounding box min %s max %s." % (
            " ".join(fmt(c) for c in lo), " ".join(fmt(c) for c in hi)),
        "%d vertices, %d triangles, %d closed component(s): %s." % (
            len(m.verts), len(m.tris), len(m.components),
            ", ".join(c[0] for c in m.components)),
    ]


def write_obj(m, path, what):
    lines = ["# " + s for s in header_lines(m, what)]
    lines.append("o %s" % m.name)
    for p in m.verts:
        lines.append("v %s %s %s" % tuple(fmt(c) for c in p))
    for cname, t0, t1 in m.components:
        lines.append("g %s" % cname)
        for a, b, c in m.tris[t0:t1]:
            lines.append("f %d %d %d" % (a + 1, b + 1, c + 1))
    with open(path, "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


def write_stl_ascii(m, path, what):
    # ASCII STL has no comment syntax: the description is in README.md.
    lines = ["solid %s" % m.name]
    for a, b, c in m.tris:
        pa, pb, pc = m.verts[a], m.verts[b], m.verts[c]
        nrm = tri_normal(pa, pb, pc)
        lines.append("  facet normal %s %s %s" % tuple(fmt(q(x)) for x in nrm))
        lines.append("    outer loop")
        for p in (pa, pb, pc):
            lines.append("      vertex %s %s %s" % tuple(fmt(x) for x in p))
        lines.append("    endloop")
        lines.append("  endfacet")
    lines.append("endsolid %s" % m.name)
    with open(path, "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


def write_stl_binary(m, path, what):
    lo, hi = m.bbox()
    # The 80-byte header is the only place for a comment; it must not start
    # with "solid" (readers would take the file for ASCII STL).
    text = "%s by %s: %s" % (m.name, GENERATOR, what)
    head = text.encode("ascii")
    assert len(head) <= 80, "binary STL header too long: %r" % text
    head = head.ljust(80, b" ")
    assert not head.startswith(b"solid")
    out = [head, struct.pack("<I", len(m.tris))]
    for a, b, c in m.tris:
        pa, pb, pc = m.verts[a], m.verts[b], m.verts[c]
        nrm = tri_normal(pa, pb, pc)
        out.append(struct.pack("<12fH", *(tuple(q(x) for x in nrm) + pa + pb + pc), 0))
    with open(path, "wb") as f:
        f.write(b"".join(out))


def write_ply_ascii(m, path, what):
    lines = ["ply", "format ascii 1.0"]
    lines += ["comment " + s for s in header_lines(m, what)]
    lines += ["element vertex %d" % len(m.verts),
              "property float x", "property float y", "property float z",
              "element face %d" % len(m.tris),
              "property list uchar int vertex_indices",
              "end_header"]
    for p in m.verts:
        lines.append("%s %s %s" % tuple(fmt(c) for c in p))
    for a, b, c in m.tris:
        lines.append("3 %d %d %d" % (a, b, c))
    with open(path, "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


def write_glb(m, path, what):
    f32 = [tuple(struct.unpack("<3f", struct.pack("<3f", *p))) for p in m.verts]
    pos = b"".join(struct.pack("<3f", *p) for p in m.verts)
    idx = b"".join(struct.pack("<3I", *t) for t in m.tris)
    lo = [min(p[i] for p in f32) for i in range(3)]
    hi = [max(p[i] for p in f32) for i in range(3)]
    gltf = {
        "asset": {
            "version": "2.0",
            "generator": "%s (Prehend asset library)" % GENERATOR,
            "extras": {"description": " ".join(header_lines(m, what))},
        },
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": m.name, "mesh": 0}],
        "meshes": [{"name": m.name, "primitives": [
            {"attributes": {"POSITION": 0}, "indices": 1, "mode": 4}]}],
        "accessors": [
            {"bufferView": 0, "byteOffset": 0, "componentType": 5126,
             "count": len(m.verts), "type": "VEC3", "min": lo, "max": hi},
            {"bufferView": 1, "byteOffset": 0, "componentType": 5125,
             "count": 3 * len(m.tris), "type": "SCALAR"},
        ],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(pos), "target": 34962},
            {"buffer": 0, "byteOffset": len(pos), "byteLength": len(idx), "target": 34963},
        ],
        "buffers": [{"byteLength": len(pos) + len(idx)}],
    }
    js = json.dumps(gltf, separators=(",", ":")).encode("utf-8")
    js += b" " * ((4 - len(js) % 4) % 4)
    binary = pos + idx
    binary += b"\0" * ((4 - len(binary) % 4) % 4)
    total = 12 + 8 + len(js) + 8 + len(binary)
    data = struct.pack("<4sII", b"glTF", 2, total)
    data += struct.pack("<I4s", len(js), b"JSON") + js
    data += struct.pack("<I4s", len(binary), b"BIN\0") + binary
    with open(path, "wb") as f:
        f.write(data)


# ---------------------------------------------------------------------------

OBJECTS = [
    ("table.obj", make_table, write_obj,
     "Table: top 1200 x 800 mm, top surface at y=750 mm, 40 mm thick; four 50 x 50 mm "
     "legs inset 50 mm; origin on the floor under the centre."),
    ("counter.obj", make_counter, write_obj,
     "Kitchen counter: cabinet 1500 x 860 x 560 mm with a 1500 x 40 x 600 mm top "
     "overhanging 40 mm at the front (-Z); top surface at y=900 mm; origin on the floor "
     "under the centre of the top."),
    ("glass.obj", make_glass, write_obj,
     "Tumbler: outer radius 31 mm (bottom) to 36 mm (rim), height 120 mm, wall 2.5 mm, "
     "base 8 mm, open top with a rounded rim; 64 segments; origin at the bottom centre."),
    ("mug.obj", make_mug, write_obj,
     "Mug: outer radius 41 mm, height 95 mm, wall 4 mm, base 6 mm, open top; handle on +X: "
     "tube radius 6 mm along a half ellipse from y=20 to y=80 mm reaching 35 mm out from "
     "the wall (x up to 82 mm); origin at the bottom centre."),
    ("bottle.stl", make_bottle, write_stl_ascii,
     "Bottle (solid): body radius 35 mm to y=200 mm, shoulder to a neck of radius 13 mm at "
     "y=240 mm, rounded rim at y=290 mm; 48 segments; origin at the bottom centre."),
    ("hammer.glb", make_hammer, write_glb,
     "Hammer along +X: handle radius 15 mm, x -150..150 mm, axis at y=15 mm; head "
     "25 x 100 x 25 mm at x 150..175 mm, y 0..100 mm; origin under the middle of the handle."),
    ("racket.obj", make_racket, write_obj,
     "Tennis racket lying flat along +Z, 685 mm long: octagonal handle (circumradius 15 mm) "
     "z 0..190 mm, throat to z 375 mm, oval frame 250 x 320 mm (z 365..685 mm), section "
     "20 x 22 mm; lower face at y=0; origin at the butt."),
    ("pen.obj", make_pen, write_obj,
     "Pen along +X: radius 5 mm, 140 mm long (125 mm barrel, 15 mm cone tip at +X, flat cap "
     "at -X), 24 segments; origin under the middle of the axis (axis at y=5 mm)."),
    ("panel.ply", make_panel, write_ply_ascii,
     "Wall panel 300 x 200 x 20 mm: back face at z=0, front face at z=-20 mm facing -Z; "
     "round button radius 10 mm protruding 8 mm at the centre; origin at the centre of "
     "the back face."),
    ("appliance.stl", make_appliance, write_stl_binary,
     "rounded box 55x150x30 mm (x,y,z) r10, base y=0"),
]


def main():
    os.makedirs(OUT_DIR, exist_ok=True)
    for fname, make, write, what in OBJECTS:
        m = make()
        check_closed(m)
        write(m, os.path.join(OUT_DIR, fname), what)
        lo, hi = m.bbox()
        print("%-14s %6d triangles %6d vertices  bbox min (%s) max (%s) m" % (
            fname, len(m.tris), len(m.verts),
            ", ".join("%.4f" % c for c in lo), ", ".join("%.4f" % c for c in hi)))
    return 0


if __name__ == "__main__":
    sys.exit(main())

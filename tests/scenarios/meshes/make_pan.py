#!/usr/bin/env python3
"""Writes pan.obj (next to this script): a frying pan for the scenario suite.

Units are metres, +Y up, origin at the bottom centre (the library's
conventions, assets/objects/README.md). Two closed components, wound
counter-clockwise seen from outside:
  - the pan: a solid disc, radius 110 mm, 45 mm high, 48 segments;
  - the handle: a bar along +X from x = 105 mm (5 mm inside the rim) to
    x = 285 mm, y 28..48 mm, z -12..+12 mm: it stands 28 mm clear of the
    table, so fingers can get under it.
The scenes annotate the parts `body` (cylinder r 110, h 45 at y = 22.5 mm)
and `handle` (box 170 x 20 x 24 mm centred at x = 200 mm, y = 38 mm).
Standard library only; writes the same bytes on every run.
"""
import math
import os

SEG = 48
R, H = 0.110, 0.045
HX0, HX1, HY0, HY1, HZ = 0.105, 0.285, 0.028, 0.048, 0.012

v, f = [], []


def vert(x, y, z):
    v.append((x, y, z))
    return len(v)  # OBJ indices start at 1


# the pan: bottom centre, top centre, rings
bc = vert(0, 0, 0)
tc = vert(0, H, 0)
bot = [vert(R * math.cos(2 * math.pi * i / SEG), 0, -R * math.sin(2 * math.pi * i / SEG)) for i in range(SEG)]
top = [vert(R * math.cos(2 * math.pi * i / SEG), H, -R * math.sin(2 * math.pi * i / SEG)) for i in range(SEG)]
# angle runs counter-clockwise seen from +Y (x = cos, z = -sin)
for i in range(SEG):
    j = (i + 1) % SEG
    f.append((tc, top[i], top[j]))          # top, normal +Y
    f.append((bc, bot[j], bot[i]))          # bottom, normal -Y
    f.append((bot[i], bot[j], top[j]))      # side, outward
    f.append((bot[i], top[j], top[i]))

# the handle: a box
c = {}
for ix, x in enumerate((HX0, HX1)):
    for iy, y in enumerate((HY0, HY1)):
        for iz, z in enumerate((-HZ, HZ)):
            c[ix, iy, iz] = vert(x, y, z)


def quad(a, b, cc, d):  # counter-clockwise seen from outside
    f.append((a, b, cc))
    f.append((a, cc, d))


quad(c[1, 0, 0], c[1, 1, 0], c[1, 1, 1], c[1, 0, 1])  # +X
quad(c[0, 0, 0], c[0, 0, 1], c[0, 1, 1], c[0, 1, 0])  # -X
quad(c[0, 1, 0], c[0, 1, 1], c[1, 1, 1], c[1, 1, 0])  # +Y
quad(c[0, 0, 0], c[1, 0, 0], c[1, 0, 1], c[0, 0, 1])  # -Y
quad(c[0, 0, 1], c[1, 0, 1], c[1, 1, 1], c[0, 1, 1])  # +Z
quad(c[0, 0, 0], c[0, 1, 0], c[1, 1, 0], c[1, 0, 0])  # -Z

# check the winding: the signed volume of each component must be positive
def volume(tris):
    s = 0.0
    for a, b, cc in tris:
        pa, pb, pc = v[a - 1], v[b - 1], v[cc - 1]
        s += (pa[0] * (pb[1] * pc[2] - pb[2] * pc[1]) - pa[1] * (pb[0] * pc[2] - pb[2] * pc[0])
              + pa[2] * (pb[0] * pc[1] - pb[1] * pc[0])) / 6.0
    return s


pan_tris, handle_tris = f[:4 * SEG], f[4 * SEG:]
assert volume(pan_tris) > 0 and abs(volume(pan_tris) - math.pi * R * R * H) < 0.01 * math.pi * R * R * H
assert abs(volume(handle_tris) - (HX1 - HX0) * (HY1 - HY0) * 2 * HZ) < 1e-9

out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "pan.obj")
with open(out, "w", newline="\n") as fh:
    fh.write("# pan.obj, written by tests/scenarios/meshes/make_pan.py\n")
    fh.write("# frying pan: disc r 110 mm, h 45 mm; handle bar x 105..285 mm, y 28..48 mm, z +-12 mm (metres, +Y up)\n")
    fh.write("o pan\n")
    for p in v:
        fh.write("v %.6f %.6f %.6f\n" % p)
    for t in f:
        fh.write("f %d %d %d\n" % t)
print("%s: %d vertices, %d triangles" % (out, len(v), len(f)))

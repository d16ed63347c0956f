#!/usr/bin/python3
"""Writes graspsim's own object set: objects/examples/set/<name>.obj and <name>.yaml (run from anywhere).

Ten everyday objects sized for graspsim's hand (palm 9 cm, fingers 12.5 cm: every grasped width is at most
9 cm): cup, mug (a handle: concave), flask, bottle, ball, box, cone, and three irregular shapes (a vase of
revolution, a lumpy blob, a pear). Cup and mug are open shells with a cavity, the rest are closed solids.

Each mesh is written as a scanner gives it: turned by a random rotation and moved off its centre by up to 10 cm
(a scan's frame is the scanner's, not the object's). The object file registers it (`mesh.pose`, the file's frame
in the object frame) so that the object stands upright; it leaves the offset, so the object frame's origin is
still off the object's centre, as with the YCB scans, and placement on the table has to find the object's
lowest point. Deterministic (fixed seeds); metres; a few thousand triangles per object so that suites stay fast.
"""
import math
import pathlib

import numpy as np

SEGMENTS = 48
OUT = pathlib.Path(__file__).resolve().parents[2] / "objects" / "examples" / "set"


# ---------------------------------------------------------------------------------------------------- builders
class Mesh:
    def __init__(self):
        self.v = []  # (x, y, z)
        self.f = []  # 0-based, counter-clockwise seen from outside

    def add(self, other):
        base = len(self.v)
        self.v += other.v
        self.f += [(a + base, b + base, c + base) for a, b, c in other.f]


def revolve(profile, segments=SEGMENTS):
    """A closed surface of revolution about z from a profile [(r, z)] running from the bottom axis point round to
    the top axis point (r = 0 at both ends); the region left of the walk (seen with z up, r to the right) is
    outside. Points with r = 0 become single axis vertices."""
    m = Mesh()
    rings = []
    for r, z in profile:
        if r == 0.0:
            rings.append([len(m.v)])
            m.v.append((0.0, 0.0, z))
            continue
        ring = []
        for j in range(segments):
            phi = 2 * math.pi * j / segments
            ring.append(len(m.v))
            m.v.append((r * math.cos(phi), r * math.sin(phi), z))
        rings.append(ring)
    for a, b in zip(rings, rings[1:]):
        for j in range(segments):
            j1 = (j + 1) % segments
            if len(a) == 1:
                m.f.append((a[0], b[j], b[j1]))
            elif len(b) == 1:
                m.f.append((a[j], b[0], a[j1]))
            else:
                m.f.append((a[j], b[j], b[j1]))
                m.f.append((a[j], b[j1], a[j1]))
    return m


def icosphere(level):
    t = (1 + 5 ** 0.5) / 2
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
         (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    v = [np.array(p, float) / np.linalg.norm(p) for p in v]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6),
         (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10),
         (8, 6, 7), (9, 8, 1)]
    for _ in range(level):
        cache, nf = {}, []

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                p = v[a] + v[b]
                cache[key] = len(v)
                v.append(p / np.linalg.norm(p))
            return cache[key]

        for a, b, c in f:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            nf += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = nf
    m = Mesh()
    m.v = [tuple(p) for p in v]
    m.f = f
    return m


def box(hx, hy, hz, n=3):
    """A box centred on the origin, each face an n x n grid."""
    m = Mesh()
    for axis in range(3):
        for sign in (1.0, -1.0):
            u, w = [(1, 2), (2, 0), (0, 1)][axis]
            h = [hx, hy, hz]
            base = len(m.v)
            for i in range(n + 1):
                for j in range(n + 1):
                    p = [0.0, 0.0, 0.0]
                    p[axis] = sign * h[axis]
                    p[u] = h[u] * (2.0 * i / n - 1.0)
                    p[w] = h[w] * (2.0 * j / n - 1.0)
                    m.v.append(tuple(p))
            for i in range(n):
                for j in range(n):
                    a, b = base + i * (n + 1) + j, base + (i + 1) * (n + 1) + j
                    quad = (a, b, b + 1, a + 1)  # counter-clockwise about +axis (u x w = axis)
                    if sign < 0:
                        quad = quad[::-1]
                    m.f += [(quad[0], quad[1], quad[2]), (quad[0], quad[2], quad[3])]
    return m


def tube(path, normal_in_plane, half_width, half_thickness, sides=16):
    """A closed tube along a polyline path (points (x, y, z)) with an elliptical cross-section: half_width along
    y, half_thickness along the path's in-plane normal (the path lies in the x-z plane). Both ends capped."""
    m = Mesh()
    rings = []
    for p, n in zip(path, normal_in_plane):
        ring = []
        for k in range(sides):
            a = 2 * math.pi * k / sides
            q = np.array(p) + half_thickness * math.cos(a) * np.array(n) + half_width * math.sin(a) * np.array([0, 1, 0])
            ring.append(len(m.v))
            m.v.append(tuple(q))
        rings.append(ring)
    for a, b in zip(rings, rings[1:]):
        for k in range(sides):
            k1 = (k + 1) % sides
            m.f += [(a[k], a[k1], b[k1]), (a[k], b[k1], b[k])]
    for ring, p, flip in ((rings[0], path[0], True), (rings[-1], path[-1], False)):
        c = len(m.v)
        m.v.append(tuple(p))
        for k in range(sides):
            k1 = (k + 1) % sides
            m.f.append((c, ring[k1], ring[k]) if flip else (c, ring[k], ring[k1]))
    return m


def orient_outward(m):
    """Flips every triangle if the enclosed volume is negative (the builders' windings are meant outward; this
    makes sure)."""
    v = np.array(m.v)
    vol = sum(np.dot(v[a], np.cross(v[b], v[c])) for a, b, c in m.f) / 6.0
    if vol < 0:
        m.f = [(a, c, b) for a, b, c in m.f]
    return m


# ---------------------------------------------------------------------------------------------------- objects
def shell_of_revolution(outer, inner):
    """An open-topped vessel: the outer profile from the bottom axis point up to the rim, then the inner profile
    from the rim down to the cavity's bottom axis point (the walls' thickness between them)."""
    return revolve(outer + inner)


def cup():
    # 8.4 cm across at the rim, 9.5 cm tall, 3.5 mm walls, slightly tapered.
    outer = [(0.0, 0.0), (0.030, 0.0), (0.032, 0.002)] + [(0.032 + 0.010 * t, 0.002 + 0.093 * t)
                                                         for t in np.linspace(0.05, 1.0, 12)]
    outer[-1] = (0.042, 0.095)
    inner = [(0.0385, 0.095)] + [(0.0385 - 0.010 * t, 0.095 - 0.089 * t) for t in np.linspace(0.08, 1.0, 11)] + [(0.0, 0.006)]
    return shell_of_revolution(outer, inner)


def mug():
    # A straight mug, 8 cm across, 9.5 cm tall, 6 mm walls, and a flat C-shaped handle whose ends sit in the wall.
    R, H = 0.040, 0.095
    outer = [(0.0, 0.0), (0.038, 0.0), (R, 0.002), (R, H)]
    inner = [(R - 0.006, H), (R - 0.006, 0.010), (0.0, 0.010)]
    body = shell_of_revolution(outer, inner)
    xc, zc, a, b = R - 0.003, 0.050, 0.032, 0.030
    ts = np.linspace(-math.pi / 2, math.pi / 2, 25)
    path = [(xc + a * math.cos(t), 0.0, zc + b * math.sin(t)) for t in ts]
    normals = []
    for t in ts:
        tangent = np.array([-a * math.sin(t), 0.0, b * math.cos(t)])
        tangent /= np.linalg.norm(tangent)
        normals.append(tuple(np.cross(tangent, [0, 1, 0])))
    body = orient_outward(body)
    body.add(orient_outward(tube(path, normals, 0.007, 0.0028)))
    return body


def flask():
    # Erlenmeyer: a conical body 9 cm across at the base, a neck 2.8 cm across, 14 cm tall.
    return revolve([(0.0, 0.0), (0.043, 0.0), (0.045, 0.003), (0.014, 0.100), (0.014, 0.132), (0.016, 0.134),
                    (0.016, 0.140), (0.0, 0.140)])


def bottle():
    # A 0.5 l water bottle: 6.4 cm across, 20 cm tall, a shoulder and a cap.
    return revolve([(0.0, 0.0), (0.029, 0.0), (0.032, 0.004), (0.032, 0.120), (0.030, 0.140), (0.022, 0.160),
                    (0.015, 0.172), (0.015, 0.180), (0.016, 0.181), (0.016, 0.198), (0.014, 0.200), (0.0, 0.200)])


def ball():
    m = icosphere(3)
    m.v = [tuple(0.035 * np.array(p)) for p in m.v]
    return m


def box_object():
    return box(0.030, 0.045, 0.065)


def cone():
    # 9 cm across at the base, 12 cm tall, the apex rounded off at 3 mm.
    return revolve([(0.0, 0.0), (0.045, 0.0)] + [(0.045 * (1 - t) + 0.003 * t, 0.117 * t) for t in np.linspace(0.1, 1.0, 10)]
                   + [(0.0, 0.118)])


def vase():
    # A vase of revolution: a 3 cm foot, an 8.4 cm belly, a 4.4 cm neck and a flared lip; 16 cm tall, closed.
    zs = np.linspace(0.0, 0.160, 33)
    rs = 0.030 + 0.012 * np.sin(np.pi * zs / 0.10) * (zs < 0.10) - 0.008 * np.sin(np.pi * (zs - 0.10) / 0.06) * (zs >= 0.10)
    rs = np.maximum(rs, 0.02)
    profile = [(0.0, 0.0)] + [(float(r), float(z)) for r, z in zip(rs, zs)] + [(0.0, 0.160)]
    return revolve(profile)


def blob():
    # A lumpy blob about 8 cm across: a sphere with a few smooth bumps and dents (a fixed seed).
    rng = np.random.default_rng(7)
    m = icosphere(3)
    centres = rng.normal(size=(7, 3))
    centres /= np.linalg.norm(centres, axis=1, keepdims=True)
    heights = rng.uniform(-0.12, 0.18, size=7)
    out = []
    for p in m.v:
        d = np.array(p)
        r = 1.0 + sum(h * math.exp(-np.sum((d - c) ** 2) / 0.35) for c, h in zip(centres, heights))
        out.append(tuple(0.036 * r * d * np.array([1.0, 0.92, 0.85])))
    m.v = out
    return m


def pear():
    # A pear of revolution: a 7 cm bottom bulb blended into a 4.8 cm top bulb, 8.8 cm tall, standing on a flat
    # 4 cm disc (a round bottom under a centre of mass above the bulb's centre would topple it).
    z0 = 0.035 - math.sqrt(0.035 ** 2 - 0.020 ** 2)
    z = np.linspace(z0, 0.094, 41)

    def bulb(zc, rc):
        return np.sqrt(np.maximum(rc ** 2 - (z - zc) ** 2, 0.0))

    k = 0.006  # blend width: a smooth maximum of the two bulbs' radii
    r1, r2 = bulb(0.035, 0.035), bulb(0.070, 0.024)
    r = k * np.log(np.exp(r1 / k) + np.exp(r2 / k))
    profile = [(0.0, 0.0)] + [(float(ri), float(zi - z0)) for ri, zi in zip(r[:-1], z[:-1]) if ri > 1e-4] + [(0.0, 0.094 - z0)]
    return revolve(profile)


# name: (builder, mass kg, friction, note, virtual primitive or None)
OBJECTS = {
    "cup": (cup, 0.20, 0.5, "a cup: an open shell, 8.4 cm across at the rim, 9.5 cm tall (the paper's cup, Fig. 8)", None),
    "mug": (mug, 0.30, 0.5, "a mug with a handle (concave), 8 cm across, 9.5 cm tall", None),
    "flask": (flask, 0.25, 0.5, "an Erlenmeyer flask, 9 cm across at the base, 14 cm tall (the paper's flask, Fig. 9)", None),
    "bottle": (bottle, 0.35, 0.5, "a water bottle, 6.4 cm across, 20 cm tall", None),
    "ball": (ball, 0.06, 0.6, "a ball, 7 cm across", None),
    "box": (box_object, 0.30, 0.5, "a box, 6 x 9 x 13 cm", None),
    "cone": (cone, 0.20, 0.5, "a cone, 9 cm across at the base, 12 cm tall", None),
    "vase": (vase, 0.30, 0.5, "a vase of revolution, 8.4 cm at the belly, 16 cm tall", None),
    "blob": (blob, 0.25, 0.6, "a lumpy blob, about 8 x 7 x 6 cm", None),
    "pear": (pear, 0.18, 0.6, "a pear, 7 cm across, 8.8 cm tall", None),
}


def rotation_rpy(r, p, y):
    """URDF convention: R = Rz(y) Ry(p) Rx(r)."""
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    Ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    Rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def rpy_of(R):
    pitch = math.asin(max(-1.0, min(1.0, -R[2, 0])))
    return math.atan2(R[2, 1], R[2, 2]), pitch, math.atan2(R[1, 0], R[0, 0])


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(2026)
    for name, (build, mass, friction, note, virtual) in OBJECTS.items():
        m = orient_outward(build())
        # The scanner's frame: a rotation of up to 40 degrees about each axis and an offset of up to 10 cm.
        R_file = rotation_rpy(*rng.uniform(-0.7, 0.7, size=3))
        offset = rng.uniform(-0.06, 0.06, size=3)
        # Written at micrometre precision; the registration's rotation is written exactly enough (1e-12 rad) that
        # the registered object stands level to within that precision.
        r, p, y = rpy_of(R_file.T)
        with open(OUT / (name + ".obj"), "w") as out:
            out.write("# graspsim object set: %s; metres, in a scanner's frame (tilted, off-centre); written by "
                      "tools/objectgen/make_objects.py\n" % note)
            for v in m.v:
                q = R_file @ np.array(v) + offset
                out.write("v %.6f %.6f %.6f\n" % tuple(q))
            for a, b, c in m.f:
                out.write("f %d %d %d\n" % (a + 1, b + 1, c + 1))
        with open(OUT / (name + ".yaml"), "w") as out:
            out.write("# %s. Written by tools/objectgen/make_objects.py: edit the generator, not this file.\n" % note)
            out.write("# The mesh is in a scanner's frame (tilted, off-centre); mesh.pose registers it upright, the object\n"
                      "# frame's origin stays off the object's centre.\n")
            out.write("name: %s\n" % name)
            out.write("mesh: {path: %s.obj, pose: {rpy: [%.12f, %.12f, %.12f]}%s}\n"
                      % (name, r, p, y, ", virtual_primitive: " + virtual if virtual else ""))
            out.write("mass: %s\nfriction: %s\n" % (mass, friction))
        print("%-7s %5d triangles" % (name, len(m.f)))


if __name__ == "__main__":
    main()

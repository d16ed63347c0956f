#!/usr/bin/env python3
"""Generates graspsim's own robot: a 7-DOF anthropomorphic arm on a pedestal carrying an 8-DOF three-finger hand.

Writes into robots/graspsim_arm_hand/ (or --out DIR):
  graspsim_arm_hand.urdf   arm + hand, fixed pedestal base_link as the root
  graspsim_hand.urdf       the hand alone, palm_link as the (free-floating) root
  graspsim_arm_hand.yaml   robot description (schema: robots/hand_description.hpp)
  graspsim_hand.yaml       description of the hand alone
  meshes/*.stl             smooth visual meshes (binary STL, metres)

Standard library only; deterministic output (re-running gives byte-identical files).

Frames and conventions
- Arm at q = 0 points straight up (+z). Shoulder yaw (z), shoulder pitch (y), shoulder roll (z), elbow (y), forearm
  roll (z), wrist pitch (y), wrist roll (z): a 3-1-3 human-like layout, upper arm 0.30 m, forearm 0.28 m.
- palm_link: origin at the wrist mount (bottom of the palm), z = palm normal (out of the palm face, toward the
  object), x from the F1/F2 side toward the thumb. The palm face is at z = 0.05, a raised palm cushion (the
  contact patch) at z = 0.062.
- Each finger: straight up (+z of palm) at q = 0; proximal and distal flexion rotate about the link's +y axis and
  POSITIVE flexion CLOSES (the finger tips toward the palm centre). F1 and F2 have a spread joint about the palm
  normal (F1 about -z, F2 about +z, both 0..pi): positive spread swings F1 and F2 toward each other; at 0 both
  oppose the thumb side by side, at pi/3 the three closing directions are 120 degrees apart, at pi/2 F1 and F2
  face each other. The thumb sits on a fixed base opposite F1/F2.
- The pad of each finger is on the inner (closing-side) surface of the distal link near its tip; its outward
  normal is +x of the distal link, and a convex spherical cap just proud of the capsule there is its collider.
  Phalanges are round (cylinder + sphere colliders, capsule visuals).
"""
import argparse
import math
import os
import struct

# ----------------------------------------------------------------------------------------------- dimensions [m]
PEDESTAL_HEIGHT = 0.90
PEDESTAL_RADIUS = 0.09
SHOULDER_OFFSET = 0.10       # shoulder yaw axis to the shoulder pitch/roll centre
UPPER_ARM = 0.30             # shoulder centre to elbow
FOREARM = 0.28               # elbow to wrist centre
WRIST_TO_MOUNT = 0.04        # wrist centre to palm mount
PALM_SIZE = (0.09, 0.09, 0.05)          # x, y, z (z = thickness); palm face at z = PALM_SIZE[2]
CUSHION_SIZE = (0.04, 0.07, 0.012)      # raised palm pad on the face, between the finger bases
FINGER_BASE_X = 0.038        # |x| of the finger bases (F1/F2 at -x, thumb at +x)
FINGER_BASE_Y = 0.025        # |y| of F1 / F2
KNUCKLE_RADIUS = 0.011
KNUCKLE_HEIGHT = 0.011       # palm face to the proximal flexion axis
PROXIMAL_LENGTH = 0.070      # proximal axis to distal axis
PROXIMAL_THICK = 0.020      # diameter
DISTAL_LENGTH = 0.055        # distal axis to the fingertip end
DISTAL_THICK = 0.018        # diameter
PAD_HEIGHT = 0.042           # pad point along the distal link
# The pad's collider: a cap of a sphere of PAD_RADIUS standing PAD_BULGE proud of the distal capsule. A capsule
# lying along a face touches it at whichever end is lower (a 1 degree tilt put the contact at the cylinder's
# end, 4 mm from the pad); the cap keeps it within PAD_RADIUS x sin(tilt) of the pad up to about 10 degrees.
PAD_BULGE = 0.0007
PAD_RADIUS = 0.005

ARM_DENSITY = 1300.0         # effective density of the arm links (shells + motors) [kg/m^3]
HAND_DENSITY = 1600.0        # effective density of palm and fingers [kg/m^3]
FRAME_LINK_MASS = 0.002      # nominal mass of the fixed pad and patch frame links [kg]
FRAME_COLLIDER_RADIUS = 0.002

PI = math.pi

# ---------------------------------------------------------------------------------------------- small vector math


def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def mat_t(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    rx = [[1, 0, 0], [0, cr, -sr], [0, sr, cr]]
    ry = [[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]]
    rz = [[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]]
    return mat_mul(rz, mat_mul(ry, rx))


def fmt(x):
    """Shortest stable decimal for a float (no -0)."""
    if abs(x) < 1e-15:
        x = 0.0
    s = "%.10g" % x
    return s


def fmt_vec(v):
    return " ".join(fmt(x) for x in v)

# ----------------------------------------------------------------------------------------------- geometry + mass


class Shape:
    """A collision primitive in a link frame: box (size), cylinder (radius, length along its z), sphere, or a
    convex mesh (file under meshes/; never inertial)."""

    def __init__(self, kind, xyz=(0, 0, 0), rpy=(0, 0, 0), size=None, radius=None, length=None,
                 inertial=True, mesh=None):
        self.kind, self.xyz, self.rpy = kind, tuple(xyz), tuple(rpy)
        self.size, self.radius, self.length, self.mesh = size, radius, length, mesh
        self.inertial = inertial   # counts towards the link's mass

    def volume(self):
        if self.kind == "box":
            return self.size[0] * self.size[1] * self.size[2]
        if self.kind == "cylinder":
            return PI * self.radius ** 2 * self.length
        return 4.0 / 3.0 * PI * self.radius ** 3

    def local_inertia(self, m):
        """Inertia about the shape centre in the shape frame (diagonal)."""
        if self.kind == "box":
            x, y, z = self.size
            return [m * (y * y + z * z) / 12, m * (x * x + z * z) / 12, m * (x * x + y * y) / 12]
        if self.kind == "cylinder":
            r, h = self.radius, self.length
            a = m * (3 * r * r + h * h) / 12
            return [a, a, m * r * r / 2]
        i = 2.0 / 5.0 * m * self.radius ** 2
        return [i, i, i]

    def urdf(self):
        if self.kind == "mesh":
            g = '<mesh filename="meshes/%s" scale="1 1 1"/>' % self.mesh
        elif self.kind == "box":
            g = '<box size="%s"/>' % fmt_vec(self.size)
        elif self.kind == "cylinder":
            g = '<cylinder radius="%s" length="%s"/>' % (fmt(self.radius), fmt(self.length))
        else:
            g = '<sphere radius="%s"/>' % fmt(self.radius)
        return ('      <origin xyz="%s" rpy="%s"/>\n      <geometry>%s</geometry>\n'
                % (fmt_vec(self.xyz), fmt_vec(self.rpy), g))


def link_inertial(shapes, density, nominal_mass=None):
    """Mass, centre of mass and inertia tensor about the COM (link axes) of a union of (non-overlapping) shapes."""
    parts = [s for s in shapes if s.inertial]
    masses = [density * s.volume() for s in parts]
    total = sum(masses)
    com = [sum(m * s.xyz[k] for m, s in zip(masses, parts)) / total for k in range(3)]
    inertia = [[0.0] * 3 for _ in range(3)]
    for m, s in zip(masses, parts):
        r = rpy_matrix(*s.rpy)
        d = s.local_inertia(m)
        local = [[d[0], 0, 0], [0, d[1], 0], [0, 0, d[2]]]
        rotated = mat_mul(r, mat_mul(local, mat_t(r)))
        off = [s.xyz[k] - com[k] for k in range(3)]
        off2 = sum(o * o for o in off)
        for i in range(3):
            for j in range(3):
                inertia[i][j] += rotated[i][j] + m * ((off2 if i == j else 0.0) - off[i] * off[j])
    if nominal_mass is not None:   # frame links: keep the shape's inertia pattern, scale to the nominal mass
        scale = nominal_mass / total
        inertia = [[v * scale for v in row] for row in inertia]
        total = nominal_mass
    return total, com, inertia

# ---------------------------------------------------------------------------------------------------- STL meshes


def superellipsoid(a, b, c, n, center=(0, 0, 0), segments=48, rings=24):
    """Rounded box |x/a|^n + |y/b|^n + |z/c|^n = 1 (n = 2: ellipsoid, large n: box with rounded edges)."""
    e = 2.0 / n

    def spow(v, p):
        return math.copysign(abs(v) ** p, v)

    verts, tris = [], []
    verts.append((center[0], center[1], center[2] - c))
    for i in range(1, rings):
        phi = -PI / 2 + PI * i / rings
        for j in range(segments):
            th = -PI + 2 * PI * j / segments
            cp, sp = math.cos(phi), math.sin(phi)
            verts.append((center[0] + a * spow(cp, e) * spow(math.cos(th), e),
                          center[1] + b * spow(cp, e) * spow(math.sin(th), e),
                          center[2] + c * spow(sp, e)))
    verts.append((center[0], center[1], center[2] + c))
    top = len(verts) - 1

    def ring(i, j):
        return 1 + (i - 1) * segments + (j % segments)

    for j in range(segments):
        tris.append((0, ring(1, j + 1), ring(1, j)))
        tris.append((top, ring(rings - 1, j), ring(rings - 1, j + 1)))
    for i in range(1, rings - 1):
        for j in range(segments):
            a0, a1, b0, b1 = ring(i, j), ring(i, j + 1), ring(i + 1, j), ring(i + 1, j + 1)
            tris.append((a0, a1, b1))
            tris.append((a0, b1, b0))
    return verts, tris


def capsule(radius, z0, z1, segments=48, cap_rings=12, axis="z", center=(0, 0, 0)):
    """Cylinder from z0 to z1 (along `axis`) with hemispherical ends of the same radius (inside [z0, z1])."""
    verts, tris = [], []
    profile = []   # (r, z) from bottom pole to top pole
    for i in range(cap_rings + 1):
        phi = -PI / 2 + (PI / 2) * i / cap_rings
        profile.append((radius * math.cos(phi), z0 + radius + radius * math.sin(phi)))
    for i in range(cap_rings + 1):
        phi = (PI / 2) * i / cap_rings
        profile.append((radius * math.cos(phi), z1 - radius + radius * math.sin(phi)))
    return revolve(profile, segments, axis, center)


def revolve(profile, segments, axis="z", center=(0, 0, 0)):
    """Surface of revolution of a (r, z) profile from pole to pole (r = 0 at both ends)."""
    verts, tris = [], []
    rows = []
    for r, z in profile:
        if r < 1e-12:
            rows.append([len(verts)])
            verts.append((0.0, 0.0, z))
        else:
            row = []
            for j in range(segments):
                th = 2 * PI * j / segments
                row.append(len(verts))
                verts.append((r * math.cos(th), r * math.sin(th), z))
            rows.append(row)
    for k in range(len(rows) - 1):
        lo, hi = rows[k], rows[k + 1]
        for j in range(segments):
            if len(lo) == 1 and len(hi) == 1:
                continue
            if len(lo) == 1:
                tris.append((lo[0], hi[(j + 1) % segments], hi[j]))
            elif len(hi) == 1:
                tris.append((lo[j], lo[(j + 1) % segments], hi[0]))
            else:
                a0, a1, b0, b1 = lo[j], lo[(j + 1) % segments], hi[j], hi[(j + 1) % segments]
                tris.append((a0, a1, b1))
                tris.append((a0, b1, b0))
    # orient along the requested axis, then move
    def place(v):
        x, y, z = v
        if axis == "y":      # z -> y  (rotation about x by -90 deg: (x, y, z) -> (x, z, -y)) keeps handedness
            x, y, z = x, z, -y
        elif axis == "x":    # z -> x  (rotation about y by +90 deg: (x, y, z) -> (z, y, -x))
            x, y, z = z, y, -x
        return (x + center[0], y + center[1], z + center[2])
    return [place(v) for v in verts], tris


def rounded_cylinder(radius, z0, z1, fillet, segments=48, fillet_rings=6, axis="z", center=(0, 0, 0)):
    profile = [(0.0, z0)]
    for i in range(fillet_rings + 1):
        phi = -PI / 2 + (PI / 2) * i / fillet_rings
        profile.append((radius - fillet + fillet * math.cos(phi), z0 + fillet + fillet * math.sin(phi)))
    for i in range(fillet_rings + 1):
        phi = (PI / 2) * i / fillet_rings
        profile.append((radius - fillet + fillet * math.cos(phi), z1 - fillet + fillet * math.sin(phi)))
    profile.append((0.0, z1))
    return revolve(profile, segments, axis, center)


def spherical_cap(radius, top, bottom, segments=10, arc_steps=3):
    """The cap of a sphere of `radius` whose pole is at z = top, cut flat at z = bottom (a closed convex mesh)."""
    centre = top - radius
    rim = math.acos((bottom - centre) / radius)
    profile = [(0.0, bottom)] + [(radius * math.sin(rim * (1 - i / arc_steps)), centre + radius *
                                  math.cos(rim * (1 - i / arc_steps))) for i in range(arc_steps)] + [(0.0, top)]
    return revolve(profile, segments)


def merge(*meshes):
    verts, tris = [], []
    for v, t in meshes:
        base = len(verts)
        verts.extend(v)
        tris.extend((a + base, b + base, c + base) for a, b, c in t)
    return verts, tris


def write_stl(path, name, mesh):
    verts, tris = mesh
    with open(path, "wb") as f:
        header = ("graspsim robotgen: " + name).encode("ascii")[:80]
        f.write(header + b" " * (80 - len(header)))
        f.write(struct.pack("<I", len(tris)))
        for a, b, c in tris:
            pa, pb, pc = verts[a], verts[b], verts[c]
            u = [pb[k] - pa[k] for k in range(3)]
            w = [pc[k] - pa[k] for k in range(3)]
            n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
            ln = math.sqrt(sum(x * x for x in n)) or 1.0
            f.write(struct.pack("<12fH", *(x / ln for x in n), *pa, *pb, *pc, 0))

# ------------------------------------------------------------------------------------------------ robot structure


class Link:
    def __init__(self, name, shapes, density, mesh=None, color="grey", nominal_mass=None):
        self.name, self.shapes, self.density = name, shapes, density
        self.mesh, self.color, self.nominal_mass = mesh, color, nominal_mass


class Joint:
    def __init__(self, name, kind, parent, child, xyz=(0, 0, 0), rpy=(0, 0, 0), axis=(0, 0, 1), lower=0.0,
                 upper=0.0, effort=0.0, velocity=0.0, damping=0.0, friction=0.0):
        self.name, self.kind, self.parent, self.child = name, kind, parent, child
        self.xyz, self.rpy, self.axis = xyz, rpy, axis
        self.lower, self.upper, self.effort, self.velocity = lower, upper, effort, velocity
        self.damping, self.friction = damping, friction


COLORS = {"grey": (0.6, 0.62, 0.65, 1.0), "dark": (0.2, 0.22, 0.25, 1.0), "orange": (0.95, 0.55, 0.15, 1.0),
          "pad": (0.15, 0.15, 0.15, 1.0), "white": (0.92, 0.92, 0.9, 1.0)}


def frame_link(name, extra_colliders=()):
    """A fixed frame link (pad, patch): a tiny collider that lies inside its parent's collider (so Bullet keeps
    the link in its solver without changing the contact shape), any extra (non-inertial) colliders, and a
    nominal mass."""
    return Link(name, [Shape("sphere", (0, 0, -0.004), radius=FRAME_COLLIDER_RADIUS)] + list(extra_colliders),
                HAND_DENSITY, color="pad", nominal_mass=FRAME_LINK_MASS)


def build_hand(links, joints, meshes, prefix_parent=None):
    """Appends the palm, fingers, pads and palm patch. prefix_parent: the link the palm mounts on (None: root)."""
    px, py, pz = PALM_SIZE
    cx, cy, cz = CUSHION_SIZE
    face = pz
    links.append(Link("palm_link", [Shape("box", (0, 0, pz / 2), size=PALM_SIZE),
                                    Shape("box", (0, 0, face + cz / 2), size=CUSHION_SIZE)],
                      HAND_DENSITY, mesh="palm.stl", color="white"))
    meshes["palm.stl"] = merge(superellipsoid(px / 2, py / 2, pz / 2, 8, (0, 0, pz / 2)),
                               superellipsoid(cx / 2, cy / 2, cz / 2, 6, (0, 0, face + cz / 2)))
    if prefix_parent:
        joints.append(Joint("palm_mount", "fixed", prefix_parent, "palm_link", (0, 0, WRIST_TO_MOUNT)))
    links.append(frame_link("palm_patch_link"))
    joints.append(Joint("palm_patch_joint", "fixed", "palm_link", "palm_patch_link", (0, 0, face + cz)))

    knuckle_shapes = [Shape("cylinder", (0, 0, (KNUCKLE_HEIGHT - 0.010) / 2), radius=KNUCKLE_RADIUS,
                            length=KNUCKLE_HEIGHT + 0.010)]
    meshes["knuckle.stl"] = rounded_cylinder(KNUCKLE_RADIUS, -0.010, KNUCKLE_HEIGHT, 0.002)
    # Phalanges are capsules (URDF has none: a cylinder capped by two spheres of its radius, which the simulator
    # fuses back into one capsule): a fingertip touching a face while swung about its own axis by the spread then
    # neither digs an edge in nor changes its contact, and a flexed knuckle is round. The two half-spheres outside
    # the cylinder make one sphere of volume: one cap counts towards the mass.
    r_p = PROXIMAL_THICK / 2
    prox_shapes = [Shape("sphere", (0, 0, 0), radius=r_p),
                   Shape("cylinder", (0, 0, PROXIMAL_LENGTH / 2), radius=r_p, length=PROXIMAL_LENGTH),
                   Shape("sphere", (0, 0, PROXIMAL_LENGTH), radius=r_p, inertial=False)]
    meshes["proximal.stl"] = capsule(r_p * 0.98, -r_p * 0.98, PROXIMAL_LENGTH + 0.002)
    r_d = DISTAL_THICK / 2
    dist_shapes = [Shape("sphere", (0, 0, 0), radius=r_d, inertial=False),
                   Shape("cylinder", (0, 0, (DISTAL_LENGTH - r_d) / 2), radius=r_d, length=DISTAL_LENGTH - r_d),
                   Shape("sphere", (0, 0, DISTAL_LENGTH - r_d), radius=r_d)]
    meshes["distal.stl"] = capsule(r_d * 0.98, -r_d * 0.5, DISTAL_LENGTH - r_d * 0.02)
    meshes["pad.stl"] = superellipsoid(0.008, 0.008, 0.0006, 4, (0, 0, -0.0005))
    meshes["pad_cap.stl"] = spherical_cap(PAD_RADIUS, PAD_BULGE, -0.0008)
    pad_cap = Shape("mesh", inertial=False, mesh="pad_cap.stl")

    fingers = [("f1", (-FINGER_BASE_X, FINGER_BASE_Y, face), (0, 0, 0), (0, 0, -1), 1.0),
               ("f2", (-FINGER_BASE_X, -FINGER_BASE_Y, face), (0, 0, 0), (0, 0, 1), 1.0),
               ("thumb", (FINGER_BASE_X, 0, face), (0, 0, PI), None, 2.0)]
    for name, base, rpy, spread_axis, strength in fingers:
        base_link = name + ("_base_link" if spread_axis is None else "_knuckle_link")
        links.append(Link(base_link, knuckle_shapes, HAND_DENSITY, mesh="knuckle.stl", color="dark"))
        if spread_axis is None:
            joints.append(Joint(name + "_base_joint", "fixed", "palm_link", base_link, base, rpy))
        else:
            joints.append(Joint(name + "_spread", "revolute", "palm_link", base_link, base, rpy, spread_axis,
                                0.0, PI, 1.5, 1.5, 0.05, 0.0))
        links.append(Link(name + "_proximal_link", prox_shapes, HAND_DENSITY, mesh="proximal.stl", color="grey"))
        joints.append(Joint(name + "_proximal", "revolute", base_link, name + "_proximal_link",
                            (0, 0, KNUCKLE_HEIGHT), (0, 0, 0), (0, 1, 0), -1.2, 1.7, 2.0 * strength, 2.0, 0.02))
        links.append(Link(name + "_distal_link", dist_shapes, HAND_DENSITY, mesh="distal.stl", color="grey"))
        joints.append(Joint(name + "_distal", "revolute", name + "_proximal_link", name + "_distal_link",
                            (0, 0, PROXIMAL_LENGTH), (0, 0, 0), (0, 1, 0), -0.6, 2.0, 1.2 * strength, 2.0, 0.02))
        links.append(frame_link(name + "_pad", [pad_cap]))
        links[-1].mesh = "pad.stl"
        joints.append(Joint(name + "_pad_joint", "fixed", name + "_distal_link", name + "_pad",
                            (r_d, 0, PAD_HEIGHT), (0, PI / 2, 0)))


def build_arm(links, joints, meshes):
    links.append(Link("base_link", [Shape("cylinder", (0, 0, PEDESTAL_HEIGHT / 2), radius=PEDESTAL_RADIUS,
                                          length=PEDESTAL_HEIGHT - 0.02),
                                    Shape("box", (0, 0, 0.01), size=(0.36, 0.36, 0.02))],
                      ARM_DENSITY, mesh="pedestal.stl", color="dark"))
    meshes["pedestal.stl"] = merge(rounded_cylinder(PEDESTAL_RADIUS, 0.02, PEDESTAL_HEIGHT, 0.01, 64),
                                   superellipsoid(0.18, 0.18, 0.01, 10, (0, 0, 0.01)))
    # (name, link, parent, joint origin z, axis, lower, upper, effort, velocity, shapes, mesh)
    r1, r_sh, r_up, r_el, r_fo, r_wr = 0.055, 0.05, 0.045, 0.045, 0.04, 0.035
    up0, up1 = 0.07, UPPER_ARM - 0.07
    fo0, fo1 = 0.07, FOREARM - 0.045
    chain = [
        ("arm_shoulder_yaw", "shoulder_yaw_link", "base_link", PEDESTAL_HEIGHT, (0, 0, 1), -2.9, 2.9, 120, 1.7,
         [Shape("cylinder", (0, 0, 0.035), radius=r1, length=0.07)], "shoulder_yaw.stl"),
        ("arm_shoulder_pitch", "shoulder_pitch_link", "shoulder_yaw_link", SHOULDER_OFFSET, (0, 1, 0), -2.0, 2.0,
         120, 1.7, [Shape("sphere", (0, 0, 0), radius=r_sh)], "shoulder_pitch.stl"),
        ("arm_shoulder_roll", "upper_arm_link", "shoulder_pitch_link", 0.0, (0, 0, 1), -2.9, 2.9, 60, 2.0,
         [Shape("cylinder", (0, 0, (up0 + up1) / 2), radius=r_up, length=up1 - up0)], "upper_arm.stl"),
        ("arm_elbow", "elbow_link", "upper_arm_link", UPPER_ARM, (0, 1, 0), 0.0, 2.4, 60, 2.0,
         [Shape("sphere", (0, 0, 0), radius=r_el)], "elbow.stl"),
        ("arm_forearm_roll", "forearm_link", "elbow_link", 0.0, (0, 0, 1), -2.9, 2.9, 20, 2.5,
         [Shape("cylinder", (0, 0, (fo0 + fo1) / 2), radius=r_fo, length=fo1 - fo0)], "forearm.stl"),
        ("arm_wrist_pitch", "wrist_pitch_link", "forearm_link", FOREARM, (0, 1, 0), -1.9, 1.9, 20, 2.5,
         [Shape("sphere", (0, 0, 0), radius=r_wr)], "wrist_pitch.stl"),
        ("arm_wrist_roll", "wrist_roll_link", "wrist_pitch_link", 0.0, (0, 0, 1), -2.9, 2.9, 10, 3.0,
         [Shape("cylinder", (0, 0, 0.03), radius=r_wr, length=0.02)], "wrist_roll.stl"),
    ]
    meshes["shoulder_yaw.stl"] = rounded_cylinder(r1, 0.0, 0.07, 0.008)
    meshes["shoulder_pitch.stl"] = superellipsoid(r_sh, r_sh, r_sh, 2)
    meshes["upper_arm.stl"] = capsule(r_up, up0 - 0.01, up1 + 0.01)
    meshes["elbow.stl"] = superellipsoid(r_el, r_el, r_el, 2)
    meshes["forearm.stl"] = capsule(r_fo, fo0 - 0.01, fo1 + 0.01)
    meshes["wrist_pitch.stl"] = superellipsoid(r_wr, r_wr, r_wr, 2)
    meshes["wrist_roll.stl"] = rounded_cylinder(r_wr, 0.02, 0.04, 0.003)
    for name, link, parent, z, axis, lo, hi, effort, vel, shapes, mesh in chain:
        links.append(Link(link, shapes, ARM_DENSITY, mesh=mesh, color="orange" if "arm" in link else "grey"))
        joints.append(Joint(name, "revolute", parent, link, (0, 0, z), (0, 0, 0), axis, lo, hi, effort, vel, 0.5))
    return "wrist_roll_link"


def urdf_text(robot_name, links, joints, comment):
    out = ['<?xml version="1.0"?>', "<!-- " + comment + " -->", '<robot name="%s">' % robot_name]
    for name, rgba in COLORS.items():
        out.append('  <material name="%s"><color rgba="%s"/></material>' % (name, fmt_vec(rgba)))
    for link in links:
        mass, com, inertia = link_inertial(link.shapes, link.density, link.nominal_mass)
        out.append('  <link name="%s">' % link.name)
        out.append("    <inertial>")
        out.append('      <origin xyz="%s" rpy="0 0 0"/>' % fmt_vec(com))
        out.append('      <mass value="%s"/>' % fmt(mass))
        out.append('      <inertia ixx="%s" ixy="%s" ixz="%s" iyy="%s" iyz="%s" izz="%s"/>'
                   % tuple(fmt(v) for v in (inertia[0][0], inertia[0][1], inertia[0][2], inertia[1][1],
                                            inertia[1][2], inertia[2][2])))
        out.append("    </inertial>")
        if link.mesh:
            out.append("    <visual>")
            out.append('      <origin xyz="0 0 0" rpy="0 0 0"/>')
            out.append('      <geometry><mesh filename="meshes/%s" scale="1 1 1"/></geometry>' % link.mesh)
            out.append('      <material name="%s"/>' % link.color)
            out.append("    </visual>")
        for s in link.shapes:
            out.append("    <collision>")
            out.append(s.urdf().rstrip("\n"))
            out.append("    </collision>")
        out.append("  </link>")
    for j in joints:
        out.append('  <joint name="%s" type="%s">' % (j.name, j.kind))
        out.append('    <parent link="%s"/>' % j.parent)
        out.append('    <child link="%s"/>' % j.child)
        out.append('    <origin xyz="%s" rpy="%s"/>' % (fmt_vec(j.xyz), fmt_vec(j.rpy)))
        if j.kind != "fixed":
            out.append('    <axis xyz="%s"/>' % fmt_vec(j.axis))
            out.append('    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>'
                       % (fmt(j.lower), fmt(j.upper), fmt(j.effort), fmt(j.velocity)))
            out.append('    <dynamics damping="%s" friction="%s"/>' % (fmt(j.damping), fmt(j.friction)))
        out.append("  </joint>")
    out.append("</robot>")
    return "\n".join(out) + "\n"


def description_text(name, urdf, base_link, comment):
    pad = "{offset: [%s, 0, %s], normal: [1, 0, 0]}" % (fmt(DISTAL_THICK / 2), fmt(PAD_HEIGHT))
    patch_z = PALM_SIZE[2] + CUSHION_SIZE[2]
    lines = [
        "# " + line for line in comment.splitlines()
    ] + [
        "name: " + name,
        "urdf: " + urdf,
        "arm: {base_link: %s, tool_link: palm_link}" % base_link,
        "palm:",
        "  link: palm_link",
        "  normal: [0, 0, 1]        # out of the palm face toward the object",
        "  approach_offset: 0.0",
        "  patch: {center: [0, 0, %s], half_size: [%s, %s]}   # the raised palm cushion's top face"
        % (fmt(patch_z), fmt(CUSHION_SIZE[0] / 2), fmt(CUSHION_SIZE[1] / 2)),
        "fingers:",
        "  - name: F1",
        "    role: finger",
        "    joints: [f1_spread, f1_proximal, f1_distal]",
        "    closing: [0, 1, 1]      # positive flexion closes",
        "    tip_link: f1_distal_link",
        "    pad: " + pad + "   # on the inner face near the tip; normal points out of the finger",
        "  - name: F2",
        "    role: finger",
        "    joints: [f2_spread, f2_proximal, f2_distal]",
        "    closing: [0, 1, 1]",
        "    tip_link: f2_distal_link",
        "    pad: " + pad,
        "  - name: thumb",
        "    role: thumb",
        "    joints: [thumb_proximal, thumb_distal]",
        "    closing: [1, 1]",
        "    tip_link: thumb_distal_link",
        "    pad: " + pad,
        "# Spread angles (rad). Positive spread swings F1 and F2 toward each other about the palm normal.",
        "#   pinch: F1, F2 side by side opposing the thumb;  spherical: closing directions 120 deg apart;",
        "#   thumb_supported_pinch: F1 and F2 face each other, the thumb presses on a third side;",
        "#   palm_supported_pinch: as pinch, with the palm cushion on the object.",
        "preshapes:",
        "  pinch: {f1_spread: 0.0, f2_spread: 0.0}",
        "  spherical: {f1_spread: %s, f2_spread: %s}" % (fmt(PI / 3), fmt(PI / 3)),
        "  thumb_supported_pinch: {f1_spread: %s, f2_spread: %s}" % (fmt(PI / 2), fmt(PI / 2)),
        "  palm_supported_pinch: {f1_spread: 0.0, f2_spread: 0.0}",
    ]
    return "\n".join(lines) + "\n"


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    default_out = os.path.normpath(os.path.join(here, "..", "..", "robots", "graspsim_arm_hand"))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=default_out, help="output folder (default: %(default)s)")
    args = parser.parse_args()
    os.makedirs(os.path.join(args.out, "meshes"), exist_ok=True)
    generated = "Generated by tools/robotgen/robotgen.py: edit the generator, not this file."

    meshes = {}
    links, joints = [], []
    tool = build_arm(links, joints, meshes)
    build_hand(links, joints, meshes, prefix_parent=tool)
    with open(os.path.join(args.out, "graspsim_arm_hand.urdf"), "w") as f:
        f.write(urdf_text("graspsim_arm_hand", links, joints, generated))

    hand_links, hand_joints = [], []
    build_hand(hand_links, hand_joints, {}, prefix_parent=None)
    with open(os.path.join(args.out, "graspsim_hand.urdf"), "w") as f:
        f.write(urdf_text("graspsim_hand", hand_links, hand_joints,
                          generated + " The hand alone; palm_link is the root (a free-floating base)."))

    for name, mesh in sorted(meshes.items()):
        write_stl(os.path.join(args.out, "meshes", name), name, mesh)

    with open(os.path.join(args.out, "graspsim_arm_hand.yaml"), "w") as f:
        f.write(description_text("graspsim_arm_hand", "graspsim_arm_hand.urdf", "base_link",
                                 "graspsim's own robot: 7-DOF arm on a pedestal + 8-DOF three-finger hand.\n"
                                 + generated))
    with open(os.path.join(args.out, "graspsim_hand.yaml"), "w") as f:
        f.write(description_text("graspsim_hand", "graspsim_hand.urdf", "palm_link",
                                 "graspsim's hand alone (floating-hand mode): no arm, the palm is the base.\n"
                                 + generated))
    total = sum(link_inertial(l.shapes, l.density, l.nominal_mass)[0] for l in links)
    hand = sum(link_inertial(l.shapes, l.density, l.nominal_mass)[0] for l in hand_links)
    print("wrote %s: %d links, %d joints, %d meshes; mass %.3f kg (hand %.3f kg)"
          % (args.out, len(links), len(joints), len(meshes), total, hand))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Test robots unlike graspsim's own, for tests/data/robots (standard-library Python, deterministic).

  arm6.urdf / arm6.yaml   a 6-DOF arm (shoulder pan and lift, elbow, forearm roll, wrist pitch and roll; upper
                          arm 0.40 m, forearm 0.35 m, on a 0.80 m pedestal), primitives only, and its arm-only
                          description (no fingers: for the IK self-test).
  wild_hand.urdf          an 11-joint three-finger hand with no <mimic> tags, as under-actuated grippers ship:
                          fingers F1, F2 side by side (a narrow scissor spread of +-0.2 rad each) opposite a thumb
                          T, three phalanges per finger, 100 N m effort limits on every joint.
  wild_hand.yaml          the hand alone (floating), with the couplings its URDF lacks: F2's spread follows F1's
                          mirrored (ratio -1), each middle phalanx follows its proximal one (ratio 0.6).
  arm6_wild_hand.yaml     the hand mounted on the arm's flange by composition (`mount`), no combined URDF.
  arm6_graspsim_hand.yaml graspsim's own hand (robots/graspsim_arm_hand/graspsim_hand.urdf) on the same arm.

Usage: wild_robots.py [OUT_DIR]   (default: tests/data/robots next to this checkout)
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from robotgen import fmt, fmt_vec as vec  # noqa: E402  (the number format of graspsim's own robot files)
from robotgen import DISTAL_THICK, PAD_HEIGHT  # noqa: E402  (our hand's pad, as its own description has it)

EFFORT = 100.0  # N m: what such URDFs declare for every hand joint


def box_inertia(m, sx, sy, sz):
    return (m * (sy * sy + sz * sz) / 12, m * (sx * sx + sz * sz) / 12, m * (sx * sx + sy * sy) / 12)


def cyl_inertia(m, r, h):
    side = m * (3 * r * r + h * h) / 12
    return (side, side, m * r * r / 2)


class Link:
    def __init__(self, name, mass=None, com=(0, 0, 0), inertia=None, shapes=(), color="0.7 0.7 0.7 1"):
        self.name, self.mass, self.com, self.inertia, self.shapes, self.color = name, mass, com, inertia, shapes, color

    def text(self):
        out = ['  <link name="%s">' % self.name]
        if self.mass is not None:
            ixx, iyy, izz = self.inertia
            out.append('    <inertial><origin xyz="%s" rpy="0 0 0"/><mass value="%s"/>' % (vec(self.com), fmt(self.mass)))
            out.append('      <inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/></inertial>'
                       % (fmt(ixx), fmt(iyy), fmt(izz)))
        for kind, origin, geometry in self.shapes:
            for tag in ("visual", "collision"):
                material = ('<material name="c"><color rgba="%s"/></material>' % self.color) if tag == "visual" else ""
                out.append('    <%s><origin xyz="%s"/><geometry>%s</geometry>%s</%s>'
                           % (tag, vec(origin), geometry, material, tag))
        out.append("  </link>")
        return "\n".join(out)


def box(origin, size):
    return ("box", origin, '<box size="%s"/>' % vec(size))


def cylinder(origin, r, h):
    return ("cylinder", origin, '<cylinder radius="%s" length="%s"/>' % (fmt(r), fmt(h)))


def joint(name, kind, parent, child, xyz, rpy=(0, 0, 0), axis=None, lower=0, upper=0, effort=0, velocity=1.0):
    out = ['  <joint name="%s" type="%s">' % (name, kind),
           '    <parent link="%s"/><child link="%s"/>' % (parent, child),
           '    <origin xyz="%s" rpy="%s"/>' % (vec(xyz), vec(rpy))]
    if axis is not None:
        out.append('    <axis xyz="%s"/>' % vec(axis))
        out.append('    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>'
                   % (fmt(lower), fmt(upper), fmt(effort), fmt(velocity)))
        out.append('    <dynamics damping="0.05" friction="0.0"/>')
    out.append("  </joint>")
    return "\n".join(out)


def robot(name, comment, links, joints):
    return "\n".join(['<?xml version="1.0"?>', "<!-- %s -->" % comment, '<robot name="%s">' % name]
                     + [l.text() for l in links] + joints + ["</robot>", ""])


# --- the arm ------------------------------------------------------------------------------------------------
PEDESTAL, SHOULDER, UPPER, FOREARM, WRIST = 0.80, 0.10, 0.40, 0.35, 0.06


def arm6():
    links = [Link("arm6_base", 20.0, (0, 0, PEDESTAL / 2), box_inertia(20.0, 0.2, 0.2, PEDESTAL),
                  [box((0, 0, PEDESTAL / 2), (0.2, 0.2, PEDESTAL))], "0.3 0.3 0.35 1")]
    joints = []
    # (joint, link, parent, origin z, axis, lower, upper, effort, mass, radius, length)
    chain = [
        ("arm6_shoulder_pan", "arm6_shoulder", "arm6_base", PEDESTAL, (0, 0, 1), -3.0, 3.0, 150, 3.0, 0.06, SHOULDER),
        ("arm6_shoulder_lift", "arm6_upper_arm", "arm6_shoulder", SHOULDER, (0, 1, 0), -2.2, 2.2, 150, 3.0, 0.05, UPPER),
        ("arm6_elbow", "arm6_forearm", "arm6_upper_arm", UPPER, (0, 1, 0), -2.6, 2.6, 80, 2.0, 0.04, FOREARM),
        ("arm6_forearm_roll", "arm6_wrist_base", "arm6_forearm", FOREARM, (0, 0, 1), -3.0, 3.0, 30, 0.4, 0.035, 0.02),
        ("arm6_wrist_pitch", "arm6_wrist", "arm6_wrist_base", 0.0, (0, 1, 0), -2.0, 2.0, 30, 0.4, 0.035, WRIST),
        ("arm6_wrist_roll", "arm6_flange", "arm6_wrist", WRIST, (0, 0, 1), -3.0, 3.0, 20, 0.2, 0.04, 0.015),
    ]
    for name, link, parent, z, axis, lo, hi, effort, mass, r, h in chain:
        links.append(Link(link, mass, (0, 0, h / 2), cyl_inertia(mass, r, h), [cylinder((0, 0, h / 2), r, h)],
                          "0.85 0.55 0.2 1"))
        joints.append(joint(name, "revolute", parent, link, (0, 0, z), axis=axis, lower=lo, upper=hi, effort=effort,
                            velocity=2.0))
    comment = ("6-DOF test arm (graspsim tests/data/robots, written by tools/robotgen/wild_robots.py): pedestal "
               "%.2f m, shoulder %.2f m, upper arm %.2f m, forearm %.2f m, wrist %.2f m; the flange faces +z of "
               "arm6_flange." % (PEDESTAL, SHOULDER, UPPER, FOREARM, WRIST))
    return robot("arm6", comment, links, joints)


# --- the hand -----------------------------------------------------------------------------------------------
PALM = (0.12, 0.10, 0.04)  # the palm box; its face at z = +0.02
PHALANGES = (("proximal", 0.055, 0.08, (-0.6, 1.6)), ("middle", 0.038, 0.05, (-0.6, 1.6)),
             ("distal", 0.030, 0.03, (-1.2, 1.2)))
SPREAD = 0.2     # rad, each side
WIDTH = 0.018    # phalanx cross-section [m]
PAD_WIDTH = 0.026  # the distal phalanx, whose inner face (the pad) stands proud of the others


def wild_hand():
    face = PALM[2] / 2
    links = [Link("wh_palm", 0.6, (0, 0, 0), box_inertia(0.6, *PALM), [box((0, 0, 0), PALM)], "0.2 0.2 0.2 1")]
    joints = []
    # (finger, base position on the palm face, yaw of its base frame: local +x points to the palm's centre)
    fingers = [("t", (-0.045, 0.0, face), 0.0, False), ("f1", (0.045, 0.03, face), math.pi, True),
               ("f2", (0.045, -0.03, face), math.pi, True)]
    for name, xyz, yaw, spread in fingers:
        base = name + "_base"
        knuckle = Link(base, 0.05, (0, 0, 0.01), box_inertia(0.05, WIDTH, WIDTH, 0.02),
                       [box((0, 0, 0.01), (WIDTH, WIDTH, 0.02))], "0.4 0.4 0.4 1")
        if spread:  # a fixed mount, then the spread joint about the palm normal
            links.append(Link(name + "_mount", 0.02, (0, 0, 0), box_inertia(0.02, 0.01, 0.01, 0.01), []))
            joints.append(joint(name + "_mount_joint", "fixed", "wh_palm", name + "_mount", xyz, (0, 0, yaw)))
            joints.append(joint(name + "_spread", "revolute", name + "_mount", base, (0, 0, 0), axis=(0, 0, 1),
                                lower=-SPREAD, upper=SPREAD, effort=EFFORT))
        else:
            joints.append(joint(name + "_mount_joint", "fixed", "wh_palm", base, xyz, (0, 0, yaw)))
        links.append(knuckle)
        parent, z = base, 0.02
        for phalanx, length, mass, (lo, hi) in PHALANGES:
            link = "%s_%s_link" % (name, phalanx)
            w = PAD_WIDTH if phalanx == "distal" else WIDTH
            links.append(Link(link, mass, (0, 0, length / 2), box_inertia(mass, w, WIDTH, length),
                              [box((0, 0, length / 2), (w, WIDTH, length))], "0.55 0.55 0.6 1"))
            joints.append(joint("%s_%s" % (name, phalanx), "revolute", parent, link, (0, 0, z), axis=(0, 1, 0),
                                lower=lo, upper=hi, effort=EFFORT))
            parent, z = link, length
    comment = ("Three-finger test hand with 11 joints and no mimic tags (graspsim tests/data/robots, written by "
               "tools/robotgen/wild_robots.py): F1, F2 side by side with a scissor spread of +-%.1f rad, the "
               "thumb T opposite; positive flexion (about local +y) closes; effort %g N m on every joint."
               % (SPREAD, EFFORT))
    return robot("wild_hand", comment, links, joints)


def finger_yaml(name, role, joints, closing, tip, pad_offset):
    return ("  - name: %s\n    role: %s\n    joints: [%s]\n    closing: [%s]\n    tip_link: %s\n"
            "    pad: {offset: [%s], normal: [1, 0, 0]}\n"
            % (name, role, ", ".join(joints), ", ".join(str(c) for c in closing), tip,
               ", ".join(fmt(x) for x in pad_offset)))


def wild_hand_yaml(name, urdf, arm, mount=None):
    pad = (PAD_WIDTH / 2, 0, PHALANGES[2][1] * 0.6)
    out = ["# Generated by tools/robotgen/wild_robots.py: edit the generator, not this file.",
           "name: %s" % name, "urdf: %s" % urdf]
    if mount:
        out.append("mount: %s" % mount)
    out += ["arm: %s" % arm,
            "palm:", "  link: wh_palm", "  normal: [0, 0, 1]",
            "  patch: {center: [0, 0, %s], half_size: [0.03, 0.03]}" % fmt(PALM[2] / 2),
            "fingers:"]
    text = "\n".join(out) + "\n"
    text += finger_yaml("F1", "finger", ["f1_spread", "f1_proximal", "f1_middle", "f1_distal"], [0, 1, 1, 1],
                        "f1_distal_link", pad)
    text += finger_yaml("F2", "finger", ["f2_spread", "f2_proximal", "f2_middle", "f2_distal"], [0, 1, 1, 1],
                        "f2_distal_link", pad)
    text += finger_yaml("T", "thumb", ["t_proximal", "t_middle", "t_distal"], [1, 1, 1], "t_distal_link", pad)
    text += ("# The URDF has no mimic tags: the couplings of the real mechanism are declared here.\n"
             "couplings:\n"
             "  f2_spread: {leader: f1_spread, ratio: -1}    # scissor: F1 and F2 swing toward each other\n"
             "  f1_middle: {leader: f1_proximal, ratio: 0.6}\n"
             "  f2_middle: {leader: f2_proximal, ratio: 0.6}\n"
             "  t_middle: {leader: t_proximal, ratio: 0.6}\n"
             "# The spread is too narrow for spherical and thumb-supported pinches (they are skipped, with why).\n"
             "preshapes:\n"
             "  pinch: {f1_spread: 0.0}\n"
             "  palm_supported_pinch: {f1_spread: 0.0}\n")
    return text


def graspsim_hand_on_arm6_yaml():
    pad = "{offset: [%s, 0, %s], normal: [1, 0, 0]}" % (fmt(DISTAL_THICK / 2), fmt(PAD_HEIGHT))
    return ("""# Generated by tools/robotgen/wild_robots.py: edit the generator, not this file.
# graspsim's own hand on the 6-DOF test arm, composed from the two URDFs (no combined file).
name: arm6_graspsim_hand
urdf: arm6.urdf
mount: {urdf: ../../../robots/graspsim_arm_hand/graspsim_hand.urdf, link: arm6_flange, xyz: [0, 0, 0.015], rpy: [0, 0, 1.5707963267948966]}
arm: {base_link: arm6_base, tool_link: palm_link}
palm:
  link: palm_link
  normal: [0, 0, 1]
  patch: {center: [0, 0, 0.062], half_size: [0.02, 0.035]}
fingers:
  - name: F1
    role: finger
    joints: [f1_spread, f1_proximal, f1_distal]
    closing: [0, 1, 1]
    tip_link: f1_distal_link
    pad: """ + pad + """
  - name: F2
    role: finger
    joints: [f2_spread, f2_proximal, f2_distal]
    closing: [0, 1, 1]
    tip_link: f2_distal_link
    pad: """ + pad + """
  - name: thumb
    role: thumb
    joints: [thumb_proximal, thumb_distal]
    closing: [1, 1]
    tip_link: thumb_distal_link
    pad: """ + pad + """
preshapes:
  pinch: {f1_spread: 0.0, f2_spread: 0.0}
  spherical: {f1_spread: 1.047197551, f2_spread: 1.047197551}
  thumb_supported_pinch: {f1_spread: 1.570796327, f2_spread: 1.570796327}
  palm_supported_pinch: {f1_spread: 0.0, f2_spread: 0.0}
""")


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "tests", "data", "robots")
    files = {
        "arm6.urdf": arm6(),
        "arm6.yaml": ("# Generated by tools/robotgen/wild_robots.py: edit the generator, not this file.\n"
                      "# The 6-DOF test arm alone (no fingers): `graspsim robot` runs its IK self-test.\n"
                      "name: arm6\nurdf: arm6.urdf\narm: {base_link: arm6_base, tool_link: arm6_flange}\n"),
        "wild_hand.urdf": wild_hand(),
        "wild_hand.yaml": wild_hand_yaml("wild_hand", "wild_hand.urdf", "{base_link: wh_palm, tool_link: wh_palm}"),
        "arm6_wild_hand.yaml": wild_hand_yaml(
            "arm6_wild_hand", "arm6.urdf", "{base_link: arm6_base, tool_link: wh_palm}",
            "{urdf: wild_hand.urdf, link: arm6_flange, xyz: [0, 0, 0.035], rpy: [0, 0, 0]}"),
        "arm6_graspsim_hand.yaml": graspsim_hand_on_arm6_yaml(),
    }
    for name, text in files.items():
        with open(os.path.join(out, name), "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()

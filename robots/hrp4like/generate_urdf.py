#!/usr/bin/env python3
"""Write hrp4like.urdf: an HRP-4-class humanoid built from primitives (ukemi fall simulator).

Run from anywhere:  python3 robots/hrp4like/generate_urdf.py
The output is deterministic (same bytes on every run); the generated URDF is kept in the repo.

Conventions: x forward, y left, z up (REP-103), SI units, angles in radians in the URDF.
Every link frame sits on its parent joint and is axis-aligned with the waist in the zero
posture (all joint origins have rpy = 0). Links without <inertial> are massless named frames on
fixed joints; the ukemi loader merges them into their parent and keeps them as named frames.
Collision geometry is spheres only, each with a name.
"""
import math
import os

# ----------------------------------------------------------------------------------------------
# Lengths [m]
# ----------------------------------------------------------------------------------------------
HIP_HALF_SPACING = 0.0875  # hips at y = +-0.0875 (spacing 0.175)
HIP_DROP = 0.02            # hip centers this far below the waist origin
THIGH = 0.358              # hip center -> knee axis
SHANK = 0.341              # knee axis -> ankle center
ANKLE_TO_SOLE = 0.093      # ankle center -> sole plane
SOLE_TOE = 0.13            # sole rectangle: front edge ahead of the ankle
SOLE_HEEL = 0.09           # sole rectangle: rear edge behind the ankle  (0.13 + 0.09 = 0.22)
SOLE_HALF_WIDTH = 0.06     # sole rectangle: half width                   (0.12)
SOLE_SPHERE_R = 0.01       # sole contact spheres (lowest point on the sole plane)
WAIST_TO_CHEST = 0.197     # waist origin -> CHEST_P/CHEST_Y (vertical)
SHOULDER_HALF_SPACING = 0.17  # shoulder centers at y = +-0.17 from the chest joint
CHEST_TO_SHOULDER = 0.285  # chest joint -> shoulder centers (vertical)
CHEST_TO_NECK = 0.325      # chest joint -> NECK_Y/NECK_P (vertical)
NECK_TO_HEAD_CENTER = 0.08  # neck joint -> center of the head sphere (vertical)
HEAD_R = 0.095             # head sphere (visual and inertia); collision sphere HEAD_COLLISION_R
HEAD_COLLISION_R = 0.10
UPPER_ARM = 0.283          # shoulder center -> elbow axis
FOREARM = 0.234            # elbow axis -> wrist center

# Segment shapes used for visuals and inertias: boxes (size x, y, z) and cylinders (radius).
WAIST_BOX = (0.15, 0.23, 0.18)
WAIST_BOX_CENTER = (0.0, 0.0, 0.05)
TORSO_BOX = (0.17, 0.24, 0.30)
TORSO_BOX_CENTER = (-0.01, 0.0, 0.17)   # in the torso frame (at the chest joint)
THIGH_R = 0.055
SHANK_R = 0.045
FOOT_BOX_HEIGHT = 0.05                  # foot box from the sole plane up
UPPER_ARM_R = 0.04
FOREARM_R = 0.035
HAND_BOX = (0.08, 0.035, 0.12)          # hand box hanging below the wrist center
JOINT_R = 0.04                          # small joint housings (hip, ankle, shoulder, wrist, ...)

# ----------------------------------------------------------------------------------------------
# Masses [kg] (total 39.0 kg; HRP-4 is quoted at ~39 kg, a reference model has 38.06 kg)
# ----------------------------------------------------------------------------------------------
MASS = {
    "waist": 5.5,
    "hip_y_link": 0.5, "hip_r_link": 0.5, "thigh": 3.0, "shank": 2.2,
    "ankle_p_link": 0.4, "foot": 1.0,
    "chest_p_link": 0.5, "torso": 8.8, "neck_y_link": 0.2, "head": 2.0,
    "shoulder_p_link": 0.4, "shoulder_r_link": 0.4, "upper_arm": 1.1, "forearm": 0.8,
    "wrist_y_link": 0.15, "wrist_p_link": 0.15, "hand": 0.4,
}

# ----------------------------------------------------------------------------------------------
# Joint limits: lower [deg], upper [deg], effort [N m], velocity [rad/s]
# (right-side values; for the left side only SHOULDER_R is mirrored, the rest is symmetric)
# ----------------------------------------------------------------------------------------------
LIMITS = {
    "HIP_Y": (-45.0, 45.0, 41.7, 5.08),
    "HIP_R": (-25.0, 25.0, 224.9, 2.83),
    "HIP_P": (-77.0, 24.0, 115.0, 5.52),
    "KNEE_P": (0.7, 124.7, 242.8, 2.62),
    "ANKLE_P": (-56.7, 15.3, 163.4, 4.71),
    "ANKLE_R": (-34.0, 34.0, 42.1, 5.03),
    "CHEST_P": (-12.0, 30.0, 115.0, 5.52),
    "CHEST_Y": (-35.0, 35.0, 107.1, 5.93),
    "NECK_Y": (-70.0, 70.0, 12.4, 4.12),
    "NECK_P": (-30.0, 25.0, 12.4, 4.12),
    "SHOULDER_P": (-147.0, 60.0, 214.2, 2.96),
    "SHOULDER_R": (-89.0, 10.0, 60.6, 2.05),
    "SHOULDER_Y": (-92.0, 92.0, 63.8, 2.94),
    "ELBOW_P": (-123.0, 2.0, 47.0, 2.65),
    "WRIST_Y": (-92.0, 92.0, 12.4, 4.12),
    "WRIST_P": (-41.0, 41.0, 12.4, 4.12),
    "WRIST_R": (-92.0, 92.0, 12.4, 4.12),
}
MIRRORED_ON_LEFT = {"SHOULDER_R"}

# ----------------------------------------------------------------------------------------------
# Colours (rgba)
# ----------------------------------------------------------------------------------------------
MATERIALS = {
    "body_grey": (0.80, 0.80, 0.82, 1.0),
    "joint_grey": (0.30, 0.30, 0.33, 1.0),
    "accent_blue": (0.15, 0.35, 0.75, 1.0),
}

AXES = {"x": (1, 0, 0), "y": (0, 1, 0), "z": (0, 0, 1)}
HALF_PI = math.pi / 2
CYL_RPY = {"x": (0, HALF_PI, 0), "y": (HALF_PI, 0, 0), "z": (0, 0, 0)}  # turns a z-cylinder


# ----------------------------------------------------------------------------------------------
# Inertia formulas (about the COM, principal axes along the link axes)
# ----------------------------------------------------------------------------------------------
def box_inertia(m, size):
    x, y, z = size
    return (m * (y * y + z * z) / 12, m * (x * x + z * z) / 12, m * (x * x + y * y) / 12)


def cylinder_inertia(m, r, h, axis):
    along = m * r * r / 2
    across = m * (3 * r * r + h * h) / 12
    return tuple(along if a == axis else across for a in "xyz")


def sphere_inertia(m, r):
    i = 2 * m * r * r / 5
    return (i, i, i)


# ----------------------------------------------------------------------------------------------
# XML helpers
# ----------------------------------------------------------------------------------------------
def num(v):
    s = "%.9g" % v
    return "0" if s == "-0" else s


def vec(v):
    return " ".join(num(c) for c in v)


def origin(xyz=(0, 0, 0), rpy=(0, 0, 0)):
    return '<origin xyz="%s" rpy="%s"/>' % (vec(xyz), vec(rpy))


def box(size):
    return '<box size="%s"/>' % vec(size)


def cylinder(r, length):
    return '<cylinder radius="%s" length="%s"/>' % (num(r), num(length))


def sphere(r):
    return '<sphere radius="%s"/>' % num(r)


class Link:
    def __init__(self, name, mass=None, com=(0, 0, 0), inertia=None):
        self.name, self.mass, self.com, self.inertia = name, mass, com, inertia
        self.visuals = []     # (geometry xml, xyz, rpy, material)
        self.collisions = []  # (name, xyz, radius)

    def visual(self, geometry, xyz=(0, 0, 0), rpy=(0, 0, 0), material="body_grey"):
        self.visuals.append((geometry, xyz, rpy, material))
        return self

    def collide(self, name, xyz, radius):
        self.collisions.append((name, xyz, radius))
        return self

    def xml(self):
        if self.mass is None and not self.visuals and not self.collisions:
            return ['  <link name="%s"/>' % self.name]
        out = ['  <link name="%s">' % self.name]
        if self.mass is not None:
            ixx, iyy, izz = self.inertia
            out += ['    <inertial>',
                    '      ' + origin(self.com),
                    '      <mass value="%s"/>' % num(self.mass),
                    '      <inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/>'
                    % (num(ixx), num(iyy), num(izz)),
                    '    </inertial>']
        for geometry, xyz, rpy, material in self.visuals:
            out += ['    <visual>',
                    '      ' + origin(xyz, rpy),
                    '      <geometry>%s</geometry>' % geometry,
                    '      <material name="%s"><color rgba="%s"/></material>'
                    % (material, vec(MATERIALS[material])),
                    '    </visual>']
        for name, xyz, radius in self.collisions:
            out += ['    <collision name="%s">' % name,
                    '      ' + origin(xyz),
                    '      <geometry>%s</geometry>' % sphere(radius),
                    '    </collision>']
        out.append('  </link>')
        return out


class Robot:
    def __init__(self, name):
        self.name = name
        self.lines = []

    def add(self, link, parent=None, joint=None, xyz=(0, 0, 0), axis=None, limit=None):
        """Add `link`; joint=None for the root, axis=None for a fixed joint."""
        self.lines += link.xml()
        if joint is None:
            return
        kind = "fixed" if axis is None else "revolute"
        self.lines += ['  <joint name="%s" type="%s">' % (joint, kind),
                       '    <parent link="%s"/>' % parent,
                       '    <child link="%s"/>' % link.name,
                       '    ' + origin(xyz)]
        if axis is not None:
            lower, upper, effort, velocity = limit
            self.lines += ['    <axis xyz="%s"/>' % vec(AXES[axis]),
                           '    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>'
                           % (num(math.radians(lower)), num(math.radians(upper)),
                              num(effort), num(velocity))]
        self.lines.append('  </joint>')

    def frame(self, name, parent, xyz):
        """A named, massless frame on a fixed joint."""
        self.add(Link(name), parent, name + "_fixed", xyz)

    def text(self):
        head = ['<?xml version="1.0"?>',
                '<!-- GENERATED by robots/hrp4like/generate_urdf.py - do not edit by hand. -->',
                '<robot name="%s">' % self.name]
        return "\n".join(head + self.lines + ['</robot>']) + "\n"


def limit(joint, side=""):
    lower, upper, effort, velocity = LIMITS[joint]
    if side == "L_" and joint in MIRRORED_ON_LEFT:
        lower, upper = -upper, -lower
    return (lower, upper, effort, velocity)


def small_link(name, key, axis):
    """A short joint housing: cylinder along the joint axis, centered on the joint."""
    m = MASS[key]
    return Link(name, m, (0, 0, 0), cylinder_inertia(m, JOINT_R, 2 * JOINT_R, axis))


# ----------------------------------------------------------------------------------------------
# Body parts
# ----------------------------------------------------------------------------------------------
def add_leg(robot, side):
    s = -1.0 if side == "R_" else 1.0  # lateral sign: right is -y
    p = side

    hip_y = small_link(p + "hip_y_link", "hip_y_link", "z")
    hip_y.visual(cylinder(JOINT_R, 2 * JOINT_R), material="joint_grey")
    robot.add(hip_y, "waist", p + "HIP_Y", (0, s * HIP_HALF_SPACING, -HIP_DROP), "z",
              limit("HIP_Y"))

    hip_r = small_link(p + "hip_r_link", "hip_r_link", "x")
    hip_r.visual(sphere(THIGH_R + 0.005), material="joint_grey")
    robot.add(hip_r, p + "hip_y_link", p + "HIP_R", axis="x", limit=limit("HIP_R"))

    m = MASS["thigh"]
    thigh = Link(p + "thigh", m, (0, 0, -THIGH / 2), cylinder_inertia(m, THIGH_R, THIGH, "z"))
    thigh.visual(cylinder(THIGH_R, THIGH), (0, 0, -THIGH / 2))
    thigh.collide(p + "hip_side", (0, s * 0.05, -0.05), 0.05)
    robot.add(thigh, p + "hip_r_link", p + "HIP_P", axis="y", limit=limit("HIP_P"))

    m = MASS["shank"]
    shank = Link(p + "shank", m, (0, 0, -SHANK / 2), cylinder_inertia(m, SHANK_R, SHANK, "z"))
    shank.visual(cylinder(SHANK_R, SHANK), (0, 0, -SHANK / 2))
    shank.visual(cylinder(0.05, 0.10), rpy=CYL_RPY["y"], material="joint_grey")
    shank.collide(p + "knee", (0.035, 0, 0), 0.05)
    robot.add(shank, p + "thigh", p + "KNEE_P", (0, 0, -THIGH), "y", limit("KNEE_P"))

    ankle = small_link(p + "ankle_p_link", "ankle_p_link", "y")
    ankle.visual(cylinder(0.035, 0.08), rpy=CYL_RPY["y"], material="joint_grey")
    robot.add(ankle, p + "shank", p + "ANKLE_P", (0, 0, -SHANK), "y", limit("ANKLE_P"))

    m = MASS["foot"]
    length = SOLE_TOE + SOLE_HEEL
    size = (length, 2 * SOLE_HALF_WIDTH, FOOT_BOX_HEIGHT)
    center = ((SOLE_TOE - SOLE_HEEL) / 2, 0, -ANKLE_TO_SOLE + FOOT_BOX_HEIGHT / 2)
    foot = Link(p + "foot", m, center, box_inertia(m, size))
    foot.visual(box(size), center, material="accent_blue")
    z = -ANKLE_TO_SOLE + SOLE_SPHERE_R
    for name, x in (("front", SOLE_TOE), ("back", -SOLE_HEEL)):
        for edge, y in (("out", s * SOLE_HALF_WIDTH), ("in", -s * SOLE_HALF_WIDTH)):
            foot.collide("%ssole_%s_%s" % (p, name, edge), (x, y, z), SOLE_SPHERE_R)
    robot.add(foot, p + "ankle_p_link", p + "ANKLE_R", axis="x", limit=limit("ANKLE_R"))

    robot.frame(p + "sole", p + "foot", ((SOLE_TOE - SOLE_HEEL) / 2, 0, -ANKLE_TO_SOLE))


def add_arm(robot, side):
    s = -1.0 if side == "R_" else 1.0
    p = side

    robot.frame(p + "shoulder", "torso", (0, s * SHOULDER_HALF_SPACING, CHEST_TO_SHOULDER))

    sh_p = small_link(p + "shoulder_p_link", "shoulder_p_link", "y")
    sh_p.visual(cylinder(JOINT_R, 0.06), (0, -s * 0.03, 0), CYL_RPY["y"], "joint_grey")
    robot.add(sh_p, "torso", p + "SHOULDER_P", (0, s * SHOULDER_HALF_SPACING, CHEST_TO_SHOULDER),
              "y", limit("SHOULDER_P", p))

    sh_r = small_link(p + "shoulder_r_link", "shoulder_r_link", "x")
    sh_r.visual(sphere(0.05), material="joint_grey")
    robot.add(sh_r, p + "shoulder_p_link", p + "SHOULDER_R", axis="x", limit=limit("SHOULDER_R", p))

    m = MASS["upper_arm"]
    upper = Link(p + "upper_arm", m, (0, 0, -UPPER_ARM / 2),
                 cylinder_inertia(m, UPPER_ARM_R, UPPER_ARM, "z"))
    upper.visual(cylinder(UPPER_ARM_R, UPPER_ARM), (0, 0, -UPPER_ARM / 2))
    upper.collide(p + "shoulder_cap", (0, s * 0.01, 0), 0.05)
    robot.add(upper, p + "shoulder_r_link", p + "SHOULDER_Y", axis="z",
              limit=limit("SHOULDER_Y", p))

    m = MASS["forearm"]
    fore = Link(p + "forearm", m, (0, 0, -FOREARM / 2),
                cylinder_inertia(m, FOREARM_R, FOREARM, "z"))
    fore.visual(cylinder(FOREARM_R, FOREARM), (0, 0, -FOREARM / 2))
    fore.visual(cylinder(0.04, 0.08), rpy=CYL_RPY["y"], material="joint_grey")
    fore.collide(p + "elbow", (-0.03, 0, 0), 0.04)
    robot.add(fore, p + "upper_arm", p + "ELBOW_P", (0, 0, -UPPER_ARM), "y",
              limit("ELBOW_P", p))

    wr_y = Link(p + "wrist_y_link", MASS["wrist_y_link"], (0, 0, 0),
                sphere_inertia(MASS["wrist_y_link"], 0.03))
    robot.add(wr_y, p + "forearm", p + "WRIST_Y", (0, 0, -FOREARM), "z", limit("WRIST_Y", p))

    wr_p = Link(p + "wrist_p_link", MASS["wrist_p_link"], (0, 0, 0),
                sphere_inertia(MASS["wrist_p_link"], 0.03))
    wr_p.visual(sphere(0.03), material="joint_grey")
    robot.add(wr_p, p + "wrist_y_link", p + "WRIST_P", axis="y", limit=limit("WRIST_P", p))

    m = MASS["hand"]
    center = (0, 0, -HAND_BOX[2] / 2)
    hand = Link(p + "hand", m, center, box_inertia(m, HAND_BOX))
    hand.visual(box(HAND_BOX), center, material="accent_blue")
    hand.collide(p + "hand_palm", (0, 0, -0.05), 0.04)
    hand.collide(p + "hand_tip", (0, 0, -0.10), 0.03)
    robot.add(hand, p + "wrist_p_link", p + "WRIST_R", axis="x", limit=limit("WRIST_R", p))

    robot.frame(p + "wrist", p + "hand", (0, 0, 0))


def build():
    robot = Robot("hrp4like")

    m = MASS["waist"]
    waist = Link("waist", m, WAIST_BOX_CENTER, box_inertia(m, WAIST_BOX))
    waist.visual(box(WAIST_BOX), WAIST_BOX_CENTER)
    waist.collide("R_buttock", (-0.06, -0.06, -0.04), 0.05)
    waist.collide("L_buttock", (-0.06, 0.06, -0.04), 0.05)
    robot.add(waist)
    robot.frame("imu", "waist", WAIST_BOX_CENTER)

    for side in ("R_", "L_"):
        add_leg(robot, side)

    chest = small_link("chest_p_link", "chest_p_link", "y")
    chest.visual(cylinder(0.05, 0.16), rpy=CYL_RPY["y"], material="joint_grey")
    robot.add(chest, "waist", "CHEST_P", (0, 0, WAIST_TO_CHEST), "y", limit("CHEST_P"))

    m = MASS["torso"]
    torso = Link("torso", m, TORSO_BOX_CENTER, box_inertia(m, TORSO_BOX))
    torso.visual(box(TORSO_BOX), TORSO_BOX_CENTER)
    torso.visual(box((0.01, 0.16, 0.12)), (TORSO_BOX_CENTER[0] + TORSO_BOX[0] / 2, 0, 0.21),
                 material="accent_blue")
    torso.collide("R_chest_front", (0.03, -0.06, 0.20), 0.05)
    torso.collide("L_chest_front", (0.03, 0.06, 0.20), 0.05)
    torso.collide("back_low", (-0.05, 0, 0.08), 0.05)
    torso.collide("R_back_up", (-0.05, -0.07, 0.24), 0.05)
    torso.collide("L_back_up", (-0.05, 0.07, 0.24), 0.05)
    robot.add(torso, "chest_p_link", "CHEST_Y", axis="z", limit=limit("CHEST_Y"))

    neck = Link("neck_y_link", MASS["neck_y_link"], (0, 0, 0),
                cylinder_inertia(MASS["neck_y_link"], 0.035, 0.05, "z"))
    neck.visual(cylinder(0.035, 0.05), material="joint_grey")
    robot.add(neck, "torso", "NECK_Y", (0, 0, CHEST_TO_NECK), "z", limit("NECK_Y"))

    m = MASS["head"]
    center = (0, 0, NECK_TO_HEAD_CENTER)
    head = Link("head", m, center, sphere_inertia(m, HEAD_R))
    head.visual(sphere(HEAD_R), center)
    head.visual(box((0.02, 0.12, 0.04)), (HEAD_R - 0.02, 0, NECK_TO_HEAD_CENTER + 0.01),
                material="accent_blue")
    head.collide("head", center, HEAD_COLLISION_R)
    robot.add(head, "neck_y_link", "NECK_P", axis="y", limit=limit("NECK_P"))

    for side in ("R_", "L_"):
        add_arm(robot, side)
    return robot


def main():
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "hrp4like.urdf")
    with open(path, "w", newline="\n") as f:
        f.write(build().text())
    print("wrote", path, "(total mass %s kg)" % num(total_mass()))


def total_mass():
    per_side = ("hip_y_link", "hip_r_link", "thigh", "shank", "ankle_p_link", "foot",
                "shoulder_p_link", "shoulder_r_link", "upper_arm", "forearm",
                "wrist_y_link", "wrist_p_link", "hand")
    return sum(MASS.values()) + sum(MASS[k] for k in per_side)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Generates the MHI humanoid's MJCF (physics truth) and URDF (kinematic twin) from one spec.

Both files in models/ are generated: edit this spec, run `tools/model/gen_mhi_humanoid.py`, and
commit all three. Keeping one source is what makes the twin exact; the test
tests/sim/urdf_mjcf_agreement_test.cc checks the result against MuJoCo anyway.

Dimensions are engineering estimates except the public figures (1.69 m standing, ~150 kg, four
identical 7-DoF limbs, a sole and a hook on each); models/README.md says which is which.
"""
import math
import os
from dataclasses import dataclass, field

HERE = os.path.dirname(os.path.abspath(__file__))
MODELS = os.path.normpath(os.path.join(HERE, "..", "..", "models"))

LIMBS = ["left_leg", "right_leg", "left_arm", "right_arm"]
LEG_JOINTS = ["hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll", "ankle_yaw"]
ARM_JOINTS = ["shoulder_yaw", "shoulder_roll", "shoulder_pitch", "elbow", "wrist_pitch",
              "wrist_roll", "wrist_yaw"]

# ---- Torso and head -------------------------------------------------------------------------
# The torso frame (the free joint's frame) sits at hip level, x forward, z up.
TORSO_MASS = 61.0
TORSO_COM = (0.0, 0.0, 0.27)
TORSO_BOX_CENTER = (0.0, 0.0, 0.27)
TORSO_BOX_HALF = (0.13, 0.17, 0.29)          # 0.26 deep, 0.34 wide, 0.58 tall
HIP_OFFSET = {"left_leg": (0.0, 0.11, -0.06), "right_leg": (0.0, -0.11, -0.06),
              "left_arm": (0.0, 0.27, 0.48), "right_arm": (0.0, -0.27, 0.48)}
NECK_POS = (0.0, 0.0, 0.57)
NECK_MASS = 1.0
HEAD_PITCH_POS = (0.0, 0.0, 0.02)
HEAD_MASS = 4.0
HEAD_BOX_CENTER = (0.01, 0.0, 0.085)
HEAD_BOX_HALF = (0.09, 0.08, 0.085)

# ---- One limb (identical for all four) --------------------------------------------------------
UPPER_LENGTH = 0.40      # hip/shoulder centre to knee/elbow
LOWER_LENGTH = 0.40      # knee/elbow to ankle/wrist centre
ANKLE_TO_SOLE = 0.08     # ankle/wrist centre to the sole plane
SOLE_CENTER = (0.03, 0.0, -ANKLE_TO_SOLE)    # sole site: centre of the sole's contact face
SOLE_HALF = (0.12, 0.065, 0.01)              # 0.24 x 0.13 sole plate, 2 cm thick
HOOK_SITE = (0.18, 0.0, -0.05)               # where a held rung's axis sits (3 cm past the toe)
RUNG_RADIUS_CLEARANCE = 0.02                 # hook geoms leave a rung of this radius free


@dataclass
class JointSpec:
    suffix_index: int
    axis: tuple
    lower_deg: float
    upper_deg: float
    effort: float        # N m, the actuator's force limit
    velocity: float      # rad/s, used by the joint-trajectory controller's time scaling
    kp: float            # N m / rad, position servo gain
    damping: float       # N m s / rad
    armature: float      # kg m^2, reflected rotor inertia of the geared drive


# Chain order root to tip; all axes intersect at the hip centre (3) and the ankle centre (3).
LIMB_JOINTS = [
    JointSpec(0, (0, 0, 1), -60, 60, 300, 4.0, 2000, 30, 0.5),     # hip/shoulder yaw
    JointSpec(1, (1, 0, 0), -45, 45, 400, 4.0, 2500, 30, 0.5),     # hip/shoulder roll
    JointSpec(2, (0, 1, 0), -185, 60, 400, 4.0, 2500, 30, 0.5),    # hip/shoulder pitch
    JointSpec(3, (0, 1, 0), -5, 145, 400, 4.0, 2500, 30, 0.5),     # knee/elbow
    JointSpec(4, (0, 1, 0), -70, 70, 250, 5.0, 1500, 15, 0.3),     # ankle/wrist pitch
    JointSpec(5, (1, 0, 0), -35, 35, 250, 5.0, 1500, 15, 0.3),     # ankle/wrist roll
    JointSpec(6, (0, 0, 1), -60, 60, 120, 5.0, 600, 8, 0.2),       # ankle/wrist yaw
]
HEAD_JOINTS = [("head_yaw", (0, 0, 1), -90, 90, 20, 3.0, 60, 1.0, 0.02),
               ("head_pitch", (0, 1, 0), -45, 45, 20, 3.0, 60, 1.0, 0.02)]

# Link masses (kg) and the position of each link's body frame in its parent's frame.
LINK_MASS = [1.5, 1.5, 7.0, 5.5, 1.0, 1.0, 3.5]   # 21 kg per limb
LINK_POS = [None, (0, 0, 0), (0, 0, 0), (0, 0, -UPPER_LENGTH), (0, 0, -LOWER_LENGTH),
            (0, 0, 0), (0, 0, 0)]
UPPER_CAPSULE = ((0, 0, -0.05), (0, 0, -0.35), 0.06)
LOWER_CAPSULE = ((0, 0, -0.05), (0, 0, -0.35), 0.05)
# The hook: a bar above the rung and a tip in front of it, a J around the hook site.
HOOK_BAR = ((0.13, 0, -0.015), (0.21, 0, -0.015), 0.008)
HOOK_TIP = ((0.215, 0, -0.015), (0.215, 0, -0.065), 0.008)

# ---- Keyframes ------------------------------------------------------------------------------
STAND_KNEE = 0.30          # slight knee bend keeps the legs away from the singular straight pose
CRAWL_TORSO_HEIGHT = 0.66  # torso frame height on all fours (top of the body ~0.8 m)


def fmt(v):
    return " ".join(f"{x:.10g}" for x in v)


def box_inertia(m, half):
    a, b, c = (2 * h for h in half)
    return (m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12)


def rod_inertia(m, length, radius):
    ixx = m * (3 * radius * radius + length * length) / 12
    return (ixx, ixx, m * radius * radius / 2)


def sphere_inertia(m, r):
    i = 0.4 * m * r * r
    return (i, i, i)


@dataclass
class Link:
    name: str
    parent: str
    pos: tuple
    mass: float
    com: tuple
    inertia: tuple
    joint: str = None
    axis: tuple = None
    jspec: object = None
    capsules: list = field(default_factory=list)   # (name, p0, p1, radius)
    boxes: list = field(default_factory=list)      # (name, center, half)
    sites: list = field(default_factory=list)      # (name, pos)


def limb_links(limb):
    suffixes = LEG_JOINTS if "leg" in limb else ARM_JOINTS
    links, parent = [], "torso"
    for i, js in enumerate(LIMB_JOINTS):
        jname = f"{limb}_{suffixes[i]}"
        pos = HIP_OFFSET[limb] if i == 0 else LINK_POS[i]
        m = LINK_MASS[i]
        if i == 2:
            com, inertia = (0, 0, -0.2), rod_inertia(m, 0.40, 0.06)
        elif i == 3:
            com, inertia = (0, 0, -0.2), rod_inertia(m, 0.40, 0.05)
        elif i == 6:
            com, inertia = (0.03, 0, -0.055), box_inertia(m, (0.12, 0.065, 0.04))
        else:
            com, inertia = (0, 0, 0), sphere_inertia(m, 0.05)
        link = Link(f"{jname}_link", parent, pos, m, com, inertia, jname, js.axis, js)
        if i == 2:
            link.capsules.append((f"{limb}_upper", *UPPER_CAPSULE))
        if i == 3:
            link.capsules.append((f"{limb}_lower", *LOWER_CAPSULE))
        if i == 6:
            link.boxes.append((f"{limb}_sole_plate", SOLE_CENTER[:2] + (SOLE_CENTER[2] + SOLE_HALF[2],),
                               SOLE_HALF))
            link.capsules.append((f"{limb}_hook_bar", *HOOK_BAR))
            link.capsules.append((f"{limb}_hook_tip", *HOOK_TIP))
            link.sites.append((f"{limb}_sole", SOLE_CENTER))
            link.sites.append((f"{limb}_hook", HOOK_SITE))
        links.append(link)
        parent = link.name
    return links


def all_links():
    torso = Link("torso", None, (0, 0, 0), TORSO_MASS, TORSO_COM,
                 box_inertia(TORSO_MASS, TORSO_BOX_HALF))
    torso.boxes.append(("torso_shell", TORSO_BOX_CENTER, TORSO_BOX_HALF))
    links = [torso]
    for limb in LIMBS:
        links += limb_links(limb)
    hy, hp = HEAD_JOINTS
    neck = Link("head_yaw_link", "torso", NECK_POS, NECK_MASS, (0, 0, 0.01),
                sphere_inertia(NECK_MASS, 0.04), hy[0], hy[1], JointSpec(0, *hy[1:]))
    head = Link("head_pitch_link", "head_yaw_link", HEAD_PITCH_POS, HEAD_MASS, HEAD_BOX_CENTER,
                box_inertia(HEAD_MASS, HEAD_BOX_HALF), hp[0], hp[1], JointSpec(0, *hp[1:]))
    head.boxes.append(("head_shell", HEAD_BOX_CENTER, HEAD_BOX_HALF))
    return links + [neck, head]


# ---- Keyframe joint values --------------------------------------------------------------------
def stand_pose():
    """Legs slightly bent with flat soles, arms hanging with a small elbow bend."""
    q = {}
    h = STAND_KNEE / 2
    for limb in LIMBS:
        s = LEG_JOINTS if "leg" in limb else ARM_JOINTS
        for name in s:
            q[f"{limb}_{name}"] = 0.0
        if "leg" in limb:
            q[f"{limb}_hip_pitch"], q[f"{limb}_knee"], q[f"{limb}_ankle_pitch"] = -h, 2 * h, -h
        else:
            q[f"{limb}_shoulder_pitch"], q[f"{limb}_elbow"] = 0.05, 0.15
    q["head_yaw"] = q["head_pitch"] = 0.0
    hip_height = 2 * UPPER_LENGTH * math.cos(h) + ANKLE_TO_SOLE
    root = (0.0, 0.0, hip_height - HIP_OFFSET["left_leg"][2], 1.0, 0.0, 0.0, 0.0)
    return root, q


def crawl_pose():
    """On all fours: torso pitched 90 degrees forward (head along +x), every limb vertical with
    the same knee bend, soles flat under the hips and shoulders."""
    q = {}
    reach = CRAWL_TORSO_HEIGHT - ANKLE_TO_SOLE
    a = math.acos(reach / (2 * UPPER_LENGTH))
    for limb in LIMBS:
        s = LEG_JOINTS if "leg" in limb else ARM_JOINTS
        for name in s:
            q[f"{limb}_{name}"] = 0.0
        q[f"{limb}_{s[2]}"] = -math.pi / 2 - a
        q[f"{limb}_{s[3]}"] = 2 * a
        q[f"{limb}_{s[4]}"] = -a
    q["head_yaw"], q["head_pitch"] = 0.0, -0.6  # look ahead, not at the floor
    c = math.cos(math.pi / 4)
    root = (0.0, 0.0, CRAWL_TORSO_HEIGHT, c, 0.0, c, 0.0)
    return root, q


def joint_order(links):
    return [l for l in links if l.joint]


# ---- MJCF -------------------------------------------------------------------------------------
def mjcf(links):
    children = {}
    for l in links:
        children.setdefault(l.parent, []).append(l)
    out = []
    w = out.append
    w('<!-- GENERATED by tools/model/gen_mhi_humanoid.py: edit the spec there, not this file. -->')
    w('<!-- MHI four-limbed humanoid, MuJoCo 2.2.2. Angles in degrees (MJCF default), lengths in m.')
    w('     Collision geoms: group 3, contype 2 / conaffinity 1 (touch the world, not each other).')
    w('     Visual geoms: group 1, no contact, no mass. Inertias are explicit on every body. -->')
    w('<mujoco model="mhi_humanoid">')
    w('  <option timestep="0.002" integrator="Euler" cone="pyramidal" solver="Newton"'
      ' iterations="50" tolerance="1e-8"/>')
    w('  <size nuser_geom="1"/>')
    w('  <visual><global offwidth="1920" offheight="1080"/><quality shadowsize="2048"/></visual>')
    w('  <default>')
    w('    <default class="mhi">')
    w('      <joint limited="true"/>')
    w('      <position ctrllimited="true" forcelimited="true"/>')
    w('      <site group="4" size="0.01" rgba="1 0.2 0.2 1"/>')
    w('      <default class="mhi_collision">')
    w('        <geom contype="2" conaffinity="1" group="3" condim="3" friction="1.0 0.02 0.001"'
      ' rgba="0.5 0.6 0.7 0.4"/>')
    w('      </default>')
    w('      <default class="mhi_visual">')
    w('        <geom contype="0" conaffinity="0" group="1" mass="0" rgba="0.78 0.80 0.84 1"/>')
    w('      </default>')
    w('    </default>')
    w('  </default>')
    w('  <worldbody>')
    root, _ = stand_pose()

    def body(l, depth):
        ind = "  " * depth
        pos = root[:3] if l.name == "torso" else l.pos
        cls = ' childclass="mhi"' if l.name == "torso" else ""
        w(f'{ind}<body name="{l.name}" pos="{fmt(pos)}"{cls}>')
        if l.name == "torso":
            w(f'{ind}  <freejoint name="root"/>')
        else:
            js = l.jspec
            w(f'{ind}  <joint name="{l.joint}" axis="{fmt(l.axis)}" range="{js.lower_deg:g} '
              f'{js.upper_deg:g}" damping="{js.damping:g}" armature="{js.armature:g}"/>')
        w(f'{ind}  <inertial pos="{fmt(l.com)}" mass="{l.mass:g}" diaginertia="{fmt(l.inertia)}"/>')
        for name, p0, p1, r in l.capsules:
            w(f'{ind}  <geom name="{name}" class="mhi_collision" type="capsule" '
              f'fromto="{fmt(p0)} {fmt(p1)}" size="{r:g}"/>')
            color = ' rgba="0.95 0.6 0.1 1"' if "hook" in name else ""
            w(f'{ind}  <geom class="mhi_visual" type="capsule" fromto="{fmt(p0)} {fmt(p1)}" '
              f'size="{r:g}"{color}/>')
        for name, c, half in l.boxes:
            w(f'{ind}  <geom name="{name}" class="mhi_collision" type="box" pos="{fmt(c)}" '
              f'size="{fmt(half)}"/>')
            color = ' rgba="0.25 0.27 0.3 1"' if "sole" in name else ""
            w(f'{ind}  <geom class="mhi_visual" type="box" pos="{fmt(c)}" size="{fmt(half)}"'
              f'{color}/>')
        if l.joint and l.jspec.suffix_index in (0, 4) and "head" not in l.joint:
            w(f'{ind}  <geom class="mhi_visual" type="sphere" size="0.065" rgba="0.3 0.32 0.36 1"/>')
        if l.name == "head_pitch_link":
            w(f'{ind}  <geom class="mhi_visual" type="box" pos="0.095 0 0.09" size="0.01 0.07 0.03"'
              ' rgba="0.1 0.1 0.12 1"/>')
        for name, p in l.sites:
            w(f'{ind}  <site name="{name}" pos="{fmt(p)}"/>')
        if l.name == "torso":
            w(f'{ind}  <site name="imu" pos="0 0 0.27"/>')
            w(f'{ind}  <camera name="head_cam" pos="0.15 0 0.78" xyaxes="0 -1 0 0.3 0 1"/>')
        for c in children.get(l.name, []):
            body(c, depth + 1)
        w(f'{ind}</body>')

    body(links[0], 2)
    w('  </worldbody>')
    w('  <actuator>')
    for l in joint_order(links):
        js = l.jspec
        w(f'    <position name="{l.joint}" joint="{l.joint}" class="mhi" kp="{js.kp:g}" '
          f'ctrlrange="{js.lower_deg * math.pi / 180:.10g} {js.upper_deg * math.pi / 180:.10g}" '
          f'forcerange="{-js.effort:g} {js.effort:g}"/>')
    w('  </actuator>')
    # The hook latch: one connect equality per hook, inactive at load. sim/hook_latch.cc switches
    # one on (m->eq_active) only on the controller's request with the hook within 2 cm of a rung
    # or handrail axis, re-anchoring eq_data there; it emulates the mechanical hook (DESIGN.md).
    w('  <equality>')
    for l in joint_order(links):
        if l.jspec.suffix_index == 6 and "head" not in l.joint:
            limb = l.joint.rsplit("_", 2)[0]
            w(f'    <connect name="{limb}_hook_latch" body1="{l.name}" anchor="{fmt(HOOK_SITE)}"'
              ' active="false"/>')
    w('  </equality>')
    w('  <keyframe>')
    for name, (r, q) in (("stand", stand_pose()), ("crawl", crawl_pose())):
        vals = list(r) + [q[l.joint] for l in joint_order(links)]
        ctrl = [q[l.joint] for l in joint_order(links)]
        w(f'    <key name="{name}" qpos="{fmt(vals)}" ctrl="{fmt(ctrl)}"/>')
    w('  </keyframe>')
    w('</mujoco>')
    return "\n".join(out) + "\n"


# ---- URDF -------------------------------------------------------------------------------------
def urdf(links):
    out = []
    w = out.append
    w('<?xml version="1.0"?>')
    w('<!-- GENERATED by tools/model/gen_mhi_humanoid.py: the kinematic twin of mhi_humanoid.xml.')
    w('     Same joint names, axes, limits, frames, masses. The free root joint is not in URDF:')
    w('     the root link "torso" is the floating base. MJCF capsules appear here as a cylinder')
    w('     plus two end spheres (their exact union), named <capsule>_cyl/_a/_b. -->')
    w('<robot name="mhi_humanoid">')
    for l in links:
        w(f'  <link name="{l.name}">')
        ixx, iyy, izz = l.inertia
        w(f'    <inertial><origin xyz="{fmt(l.com)}" rpy="0 0 0"/><mass value="{l.mass:g}"/>'
          f'<inertia ixx="{ixx:.10g}" ixy="0" ixz="0" iyy="{iyy:.10g}" iyz="0" izz="{izz:.10g}"/>'
          '</inertial>')
        for name, c, half in l.boxes:
            size = fmt(tuple(2 * h for h in half))
            w(f'    <collision name="{name}"><origin xyz="{fmt(c)}" rpy="0 0 0"/>'
              f'<geometry><box size="{size}"/></geometry></collision>')
        for name, p0, p1, r in l.capsules:
            mid = tuple((a + b) / 2 for a, b in zip(p0, p1))
            d = tuple(b - a for a, b in zip(p0, p1))
            length = math.sqrt(sum(x * x for x in d))
            # Cylinder axis is z; rotate z onto d (d is along x or z in this robot).
            rpy = "0 1.570796326794897 0" if abs(d[0]) > 1e-12 else "0 0 0"
            w(f'    <collision name="{name}_cyl"><origin xyz="{fmt(mid)}" rpy="{rpy}"/>'
              f'<geometry><cylinder radius="{r:g}" length="{length:.10g}"/></geometry></collision>')
            for tag, p in (("a", p0), ("b", p1)):
                w(f'    <collision name="{name}_{tag}"><origin xyz="{fmt(p)}" rpy="0 0 0"/>'
                  f'<geometry><sphere radius="{r:g}"/></geometry></collision>')
        w('  </link>')
        if l.parent:
            js = l.jspec
            w(f'  <joint name="{l.joint}" type="revolute">')
            w(f'    <parent link="{l.parent}"/><child link="{l.name}"/>')
            w(f'    <origin xyz="{fmt(l.pos)}" rpy="0 0 0"/><axis xyz="{fmt(l.axis)}"/>')
            w(f'    <limit lower="{js.lower_deg * math.pi / 180:.12g}" '
              f'upper="{js.upper_deg * math.pi / 180:.12g}" effort="{js.effort:g}" '
              f'velocity="{js.velocity:g}"/>')
            w(f'    <dynamics damping="{js.damping:g}" friction="0"/>')
            w('  </joint>')
        for name, p in l.sites:
            w(f'  <link name="{name}"/>')
            w(f'  <joint name="{name}_fixed" type="fixed"><parent link="{l.name}"/>'
              f'<child link="{name}"/><origin xyz="{fmt(p)}" rpy="0 0 0"/></joint>')
    w('</robot>')
    return "\n".join(out) + "\n"


def main():
    links = all_links()
    with open(os.path.join(MODELS, "mhi_humanoid.xml"), "w") as f:
        f.write(mjcf(links))
    with open(os.path.join(MODELS, "mhi_humanoid.urdf"), "w") as f:
        f.write(urdf(links))
    mass = sum(l.mass for l in links)
    root, _ = stand_pose()
    top = root[2] + NECK_POS[2] + HEAD_PITCH_POS[2] + HEAD_BOX_CENTER[2] + HEAD_BOX_HALF[2]
    print(f"mass {mass:.2f} kg, standing height {top:.4f} m, stand root z {root[2]:.4f} m")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Generates the shipped locomotion-robot URDFs (robots/*.urdf).

The five PyBullet robots are transcribed here by hand (bodies, joints and capsule geoms as the
pybullet_envs MJCF models describe them) and converted the way Bullet's MJCF importer converts
them (docs/robots.md, "How the URDFs were made"):

* every number the importer parses is rounded to float32 (the importer stores them as float);
* a body with k joints becomes k massless links (one joint each) followed by a fixed joint to
  the massive body link; a body without a joint is attached by a fixed joint;
* mass = 1000 kg/m^3 * volume (one full sphere per capsule), unless given explicitly;
* COM = midpoint of the body's last fromto capsule (else the body origin);
* inertia = box inertia of the AABB of all the body's collision shapes in the inertial frame,
  where fromto capsules (btMultiSphereShape) add their 0.04 collision margin on every side, or
  the shape's own formula when the body has a single shape whose frame is the inertial frame.

Collision convention (read by selfmodel's builder): a <cylinder> collision named "capsule" is a
btMultiSphereShape of two spheres at +-length/2 along the collision frame's z axis (PyBullet's
fromto capsules); one named "capsule_z" is a btCapsuleShapeZ(radius, length) (PyBullet's
size-only MJCF capsules, the HalfCheetah head and legs).

Run from the repository root (needs Debian python3-numpy): /usr/bin/python3 robots/generate_robots.py
"""
import math
import os
import struct

import numpy as np

MARGIN = 0.04


def f32(x):
    return struct.unpack("f", struct.pack("f", float(x)))[0]


def v32(v):
    return np.array([f32(x) for x in v], dtype=float)


def fmt(x):
    r = repr(float(x))
    return "0" if r in ("0.0", "-0.0") else r


def fmtv(v):
    return " ".join(fmt(x) for x in v)


def rot_axis_angle(axis, angle):
    axis = np.asarray(axis, float)
    axis = axis / np.linalg.norm(axis)
    x, y, z = axis
    c, s = math.cos(angle), math.sin(angle)
    C = 1 - c
    return np.array([[c + x * x * C, x * y * C - z * s, x * z * C + y * s],
                     [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
                     [z * x * C - y * s, z * y * C + x * s, c + z * z * C]])


def quat_wxyz_to_mat(q):
    w, x, y, z = q
    n = w * w + x * x + y * y + z * z
    s = 2.0 / n
    return np.array([[1 - s * (y * y + z * z), s * (x * y - w * z), s * (x * z + w * y)],
                     [s * (x * y + w * z), 1 - s * (x * x + z * z), s * (y * z - w * x)],
                     [s * (x * z - w * y), s * (y * z + w * x), 1 - s * (x * x + y * y)]])


def mat_to_rpy(R):
    # URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll)
    pitch = math.asin(max(-1.0, min(1.0, -R[2, 0])))
    roll = math.atan2(R[2, 1], R[2, 2])
    yaw = math.atan2(R[1, 0], R[0, 0])
    return np.array([roll, pitch, yaw])


def shortest_arc_z_to(d):
    """Rotation taking +z to unit vector d (as a matrix)."""
    z = np.array([0.0, 0.0, 1.0])
    d = d / np.linalg.norm(d)
    c = float(np.dot(z, d))
    if c > 1 - 1e-12:
        return np.eye(3)
    if c < -1 + 1e-12:
        return rot_axis_angle([1, 0, 0], math.pi)
    axis = np.cross(z, d)
    return rot_axis_angle(axis, math.acos(c))


class Geom:
    def __init__(self, kind, radius, fromto=None, pos=(0, 0, 0), axisangle=None, halflen=None):
        self.kind = kind  # 'fromto' | 'capz' | 'sphere'
        self.r = f32(radius)
        self.fromto = None if fromto is None else v32(fromto)
        self.pos = v32(pos)
        self.R = np.eye(3)
        if axisangle is not None:
            aa = v32(axisangle)
            self.R = rot_axis_angle(aa[:3], aa[3])
        self.halflen = None if halflen is None else f32(halflen)

    def volume(self):
        r = self.r
        if self.kind == "sphere":
            return 4.0 / 3.0 * math.pi * r ** 3
        if self.kind == "fromto":
            h = float(np.linalg.norm(self.fromto[:3] - self.fromto[3:]))
        else:
            h = 2.0 * self.halflen
        return 4.0 / 3.0 * math.pi * r ** 3 + math.pi * r * r * h

    def aabb(self, com, with_margin=True):
        """AABB in the inertial frame (origin com, axes of the body frame)."""
        if self.kind == "sphere":
            c = self.pos - com
            e = np.array([self.r] * 3)
            return c - e, c + e
        if self.kind == "fromto":
            a, b = self.fromto[:3] - com, self.fromto[3:] - com
            m = self.r + (MARGIN if with_margin else 0.0)
            return np.minimum(a, b) - m, np.maximum(a, b) + m
        # btCapsuleShapeZ: box half extents (r, r, r + h) rotated
        he = np.array([self.r, self.r, self.r + self.halflen])
        ext = np.abs(self.R) @ he
        c = self.pos - com
        return c - ext, c + ext

    def identity_child(self, com):
        if self.kind == "fromto":
            return np.allclose(com, 0.0, atol=0)
        return np.allclose(self.pos - com, 0.0, atol=0) and np.allclose(self.R, np.eye(3))

    def own_inertia(self, mass, com):
        if self.kind == "sphere":
            return np.array([0.4 * mass * self.r ** 2] * 3)
        if self.kind == "fromto":
            lo, hi = self.aabb(com, with_margin=False)
            l = hi - lo
            return mass / 12.0 * np.array([l[1] ** 2 + l[2] ** 2, l[0] ** 2 + l[2] ** 2, l[0] ** 2 + l[1] ** 2])
        raise NotImplementedError

    def urdf(self, com):
        """<collision> element text in the URDF link frame (= MJCF body frame)."""
        if self.kind == "sphere":
            return (f'    <collision name="sphere">\n      <origin xyz="{fmtv(self.pos)}" rpy="0 0 0"/>\n'
                    f'      <geometry><sphere radius="{fmt(self.r)}"/></geometry>\n    </collision>\n')
        if self.kind == "fromto":
            a, b = self.fromto[:3], self.fromto[3:]
            mid = 0.5 * (a + b)
            d = b - a
            L = float(np.linalg.norm(d))
            R = shortest_arc_z_to(d) if L > 0 else np.eye(3)
            return (f'    <collision name="capsule">\n      <origin xyz="{fmtv(mid)}" rpy="{fmtv(mat_to_rpy(R))}"/>\n'
                    f'      <geometry><cylinder radius="{fmt(self.r)}" length="{fmt(L)}"/></geometry>\n    </collision>\n')
        return (f'    <collision name="capsule_z">\n      <origin xyz="{fmtv(self.pos)}" rpy="{fmtv(mat_to_rpy(self.R))}"/>\n'
                f'      <geometry><cylinder radius="{fmt(self.r)}" length="{fmt(2 * self.halflen)}"/></geometry>\n'
                f'    </collision>\n')


class Joint:
    def __init__(self, name, jtype, axis, pos=(0, 0, 0), range_=None, degree=True):
        self.name = name
        self.type = jtype  # 'slide' | 'hinge'
        self.axis = v32(axis)
        self.pos = v32(pos)
        self.range = None
        if range_ is not None:
            lo, hi = f32(range_[0]), f32(range_[1])
            if degree and jtype == "hinge":
                lo, hi = lo * math.pi / 180.0, hi * math.pi / 180.0
            self.range = (lo, hi)


class Body:
    def __init__(self, name, pos=(0, 0, 0), quat=None, joints=(), geoms=(), children=(), mass=None):
        self.name = name
        self.pos = v32(pos)
        self.R = np.eye(3) if quat is None else quat_wxyz_to_mat(v32(quat))
        self.joints = list(joints)
        self.geoms = list(geoms)
        self.children = list(children)
        self.mass = mass

    def inertial(self):
        com = np.zeros(3)
        for g in self.geoms:
            com = 0.5 * (g.fromto[:3] + g.fromto[3:]) if g.kind == "fromto" else np.zeros(3)
        mass = self.mass if self.mass is not None else 1000.0 * sum(g.volume() for g in self.geoms)
        if len(self.geoms) == 1 and self.geoms[0].identity_child(com):
            I = self.geoms[0].own_inertia(mass, com)
        else:
            lo = np.full(3, np.inf)
            hi = np.full(3, -np.inf)
            for g in self.geoms:
                a, b = g.aabb(com)
                lo, hi = np.minimum(lo, a), np.maximum(hi, b)
            l = hi - lo
            I = mass / 12.0 * np.array([l[1] ** 2 + l[2] ** 2, l[0] ** 2 + l[2] ** 2, l[0] ** 2 + l[1] ** 2])
        return mass, com, I


def origin_xml(p, R):
    return f'<origin xyz="{fmtv(p)}" rpy="{fmtv(mat_to_rpy(R))}"/>'


def emit(robot_name, root, fixed_world=False, comment=""):
    out = [f'<?xml version="1.0"?>\n<!-- {robot_name}: generated by robots/generate_robots.py; do not edit by hand.\n'
           f'     {comment} -->\n<robot name="{robot_name}">\n']
    table = []

    def link_xml(name, mass=0.0, com=None, I=None, geoms=(), gcom=None):
        s = f'  <link name="{name}">\n'
        if mass > 0:
            s += (f'    <inertial>\n      <origin xyz="{fmtv(com)}" rpy="0 0 0"/>\n      <mass value="{fmt(mass)}"/>\n'
                  f'      <inertia ixx="{fmt(I[0])}" ixy="0" ixz="0" iyy="{fmt(I[1])}" iyz="0" izz="{fmt(I[2])}"/>\n'
                  f'    </inertial>\n')
        for g in geoms:
            s += g.urdf(gcom)
        s += "  </link>\n"
        out.append(s)

    def joint_xml(name, jtype, parent, child, p, R, axis=None, rng=None):
        s = f'  <joint name="{name}" type="{jtype}">\n    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
        s += f"    {origin_xml(p, R)}\n"
        if axis is not None:
            s += f'    <axis xyz="{fmtv(axis)}"/>\n'
        if rng is None and jtype == "prismatic":
            rng = (-1000.0, 1000.0)  # URDF needs a limit; MJCF's unlimited root slides never reach it
        if rng is not None:
            s += f'    <limit lower="{fmt(rng[0])}" upper="{fmt(rng[1])}" effort="0" velocity="0"/>\n'
        s += "  </joint>\n"
        out.append(s)

    def jtype_of(j):
        if j.type == "slide":
            return "prismatic" if j.range else "prismatic"
        return "revolute" if j.range else "continuous"

    def body(b, parent_link, T_p=None):
        # T_p: (p, R) of the body frame relative to parent_link's frame
        p, R = (b.pos, b.R) if T_p is None else T_p
        cur = parent_link
        if b.joints:
            j0 = b.joints[0]
            jp, jR = p + R @ j0.pos, R
            for k, j in enumerate(b.joints):
                lname = f"{b.name}_{j.name}_link"
                link_xml(lname)
                if k == 0:
                    joint_xml(j.name, jtype_of(j), cur, lname, jp, jR, j.axis, j.range)
                else:
                    joint_xml(j.name, jtype_of(j), cur, lname, j.pos - j0.pos, np.eye(3), j.axis, j.range)
                cur = lname
            mass, com, I = b.inertial()
            link_xml(b.name, mass, com, I, b.geoms, com)
            joint_xml(f"{b.name}_fixed", "fixed", cur, b.name, -j0.pos, np.eye(3))
        else:
            mass, com, I = b.inertial()
            link_xml(b.name, mass, com, I, b.geoms, com)
            if parent_link is not None:
                joint_xml(f"{b.name}_fixed", "fixed", cur, b.name, p, R)
        table.append((b.name, mass, com, I))
        for c in b.children:
            body(c, b.name)

    if fixed_world:
        link_xml("world")
        body(root, "world")
    else:
        body(root, None, (np.zeros(3), np.eye(3)))
    out.append("</robot>\n")
    return "".join(out), table


def hopper_like(walker):
    def leg(suffix, foot_from, foot_to):
        return Body("thigh" + suffix,
                    joints=[Joint("thigh" + suffix + "_joint", "hinge", (0, -1, 0), (0, 0, 1.05), (-150, 0))],
                    geoms=[Geom("fromto", 0.05, (0, 0, 1.05, 0, 0, 0.6))],
                    children=[Body("leg" + suffix,
                                   joints=[Joint("leg" + suffix + "_joint", "hinge", (0, -1, 0), (0, 0, 0.6), (-150, 0))],
                                   geoms=[Geom("fromto", 0.04, (0, 0, 0.6, 0, 0, 0.1))],
                                   children=[Body("foot" + suffix,
                                                  joints=[Joint("foot" + suffix + "_joint", "hinge", (0, -1, 0),
                                                                (0, 0, 0.1), (-45, 45))],
                                                  geoms=[Geom("fromto", 0.06, (foot_from, 0, 0.1, foot_to, 0, 0.1))])])])

    root_joints = [Joint("ignorex", "slide", (1, 0, 0)), Joint("ignorez", "slide", (0, 0, 1)),
                   Joint("ignorey", "hinge", (0, 1, 0))]
    children = [leg("", 0.0, 0.2), leg("_left", 0.0, 0.2)] if walker else [leg("", -0.13, 0.26)]
    return Body("torso", joints=root_joints, geoms=[Geom("fromto", 0.05, (0, 0, 1.45, 0, 0, 1.05))],
                children=children)


def half_cheetah():
    r = 0.046
    rad = dict(degree=False)
    bfoot = Body("bfoot", pos=(-.28, 0, -.14), joints=[Joint("bfoot", "hinge", (0, 1, 0), range_=(-.4, .785), **rad)],
                 geoms=[Geom("capz", r, pos=(.03, 0, -.097), axisangle=(0, 1, 0, -.27), halflen=.094)], mass=10.0)
    bshin = Body("bshin", pos=(.16, 0, -.25), joints=[Joint("bshin", "hinge", (0, 1, 0), range_=(-.785, .785), **rad)],
                 geoms=[Geom("capz", r, pos=(-.14, 0, -.07), axisangle=(0, 1, 0, -2.03), halflen=.15)], children=[bfoot])
    bthigh = Body("bthigh", pos=(-.5, 0, 0), joints=[Joint("bthigh", "hinge", (0, 1, 0), range_=(-.52, 1.05), **rad)],
                  geoms=[Geom("capz", r, pos=(.1, 0, -.13), axisangle=(0, 1, 0, -3.8), halflen=.145)], children=[bshin])
    ffoot = Body("ffoot", pos=(.13, 0, -.18), joints=[Joint("ffoot", "hinge", (0, 1, 0), range_=(-3.1, -.3), **rad)],
                 geoms=[Geom("capz", r, pos=(.045, 0, -.07), axisangle=(0, 1, 0, -.6), halflen=.07)], mass=10.0)
    fshin = Body("fshin", pos=(-.14, 0, -.24), joints=[Joint("fshin", "hinge", (0, 1, 0), range_=(-1.2, 1.1), **rad)],
                 geoms=[Geom("capz", r, pos=(.065, 0, -.09), axisangle=(0, 1, 0, -.6), halflen=.106)], children=[ffoot])
    fthigh = Body("fthigh", pos=(.5, 0, 0), joints=[Joint("fthigh", "hinge", (0, 1, 0), range_=(-1.5, .8), **rad)],
                  geoms=[Geom("capz", r, pos=(-.07, 0, -.12), axisangle=(0, 1, 0, .52), halflen=.133)], children=[fshin])
    return Body("torso", pos=(0, 0, .7),
                joints=[Joint("ignorex", "slide", (1, 0, 0)), Joint("ignorez", "slide", (0, 0, 1)),
                        Joint("ignorey", "hinge", (0, 1, 0))],
                geoms=[Geom("fromto", r, (-.5, 0, 0, .5, 0, 0)),
                       Geom("capz", r, pos=(.6, 0, .1), axisangle=(0, 1, 0, .87), halflen=.15)],
                children=[bthigh, fthigh])


def ant():
    legs = []
    spec = [("front_left", 1, (1, 1), (-1, 1, 0), (30, 100), "aux_1", "hip_1", "ankle_1"),
            ("front_right", 2, (-1, 1), (1, 1, 0), (-100, -30), "aux_2", "hip_2", "ankle_2"),
            ("left_back", 3, (-1, -1), (-1, 1, 0), (-100, -30), "aux_3", "hip_3", "ankle_3"),
            ("right_back", 4, (1, -1), (1, 1, 0), (30, 100), "aux_4", "hip_4", "ankle_4")]
    for name, i, (sx, sy), ankle_axis, ankle_range, aux, hip, ankle in spec:
        foot = Body(name + "_foot", pos=(.2 * sx, .2 * sy, 0),
                    joints=[Joint(ankle, "hinge", ankle_axis, range_=ankle_range)],
                    geoms=[Geom("fromto", .08, (0, 0, 0, .4 * sx, .4 * sy, 0))])
        auxb = Body(aux, pos=(.2 * sx, .2 * sy, 0), joints=[Joint(hip, "hinge", (0, 0, 1), range_=(-40, 40))],
                    geoms=[Geom("fromto", .08, (0, 0, 0, .2 * sx, .2 * sy, 0))], children=[foot])
        legs.append(Body(name + "_leg", geoms=[Geom("fromto", .08, (0, 0, 0, .2 * sx, .2 * sy, 0))], children=[auxb]))
    return Body("torso", pos=(0, 0, .75), geoms=[Geom("sphere", .25)], children=legs)


def humanoid():
    def leg(side, s):
        # s = -1 right, +1 left
        foot = Body(side + "_foot", pos=(0, 0, -.45), geoms=[Geom("sphere", .075, pos=(0, 0, .1))])
        shin = Body(side + "_shin", pos=(0, .01 * -s, -.403),
                    joints=[Joint(side + "_knee", "hinge", (0, -1, 0), (0, 0, .02), (-160, -2))],
                    geoms=[Geom("fromto", .049, (0, 0, 0, 0, 0, -.3))], children=[foot])
        if s < 0:
            hips = [Joint("right_hip_x", "hinge", (1, 0, 0), range_=(-25, 5)),
                    Joint("right_hip_z", "hinge", (0, 0, 1), range_=(-60, 35)),
                    Joint("right_hip_y", "hinge", (0, 1, 0), range_=(-120, 20))]
        else:
            hips = [Joint("left_hip_x", "hinge", (-1, 0, 0), range_=(-25, 5)),
                    Joint("left_hip_z", "hinge", (0, 0, -1), range_=(-60, 35)),
                    Joint("left_hip_y", "hinge", (0, 1, 0), range_=(-120, 20))]
        return Body(side + "_thigh", pos=(0, .1 * s, -.04), joints=hips,
                    geoms=[Geom("fromto", .06, (0, 0, 0, 0, -.01 * s, -.34))], children=[shin])

    pelvis = Body("pelvis", pos=(0, 0, -.165), quat=(1.0, 0, -.002, 0),
                  joints=[Joint("abdomen_x", "hinge", (1, 0, 0), (0, 0, .1), (-35, 35))],
                  geoms=[Geom("fromto", .09, (-.02, -.07, 0, -.02, .07, 0))],
                  children=[leg("right", -1), leg("left", 1)])
    lwaist = Body("lwaist", pos=(-.01, 0, -.26), quat=(1.0, 0, -.002, 0),
                  joints=[Joint("abdomen_z", "hinge", (0, 0, 1), (0, 0, .065), (-45, 45)),
                          Joint("abdomen_y", "hinge", (0, 1, 0), (0, 0, .065), (-75, 30))],
                  geoms=[Geom("fromto", .06, (0, -.06, 0, 0, .06, 0))], children=[pelvis])
    rlow = Body("right_lower_arm", pos=(.18, -.18, -.18),
                joints=[Joint("right_elbow", "hinge", (0, -1, 1), range_=(-90, 50))],
                geoms=[Geom("fromto", .031, (.01, .01, .01, .17, .17, .17)), Geom("sphere", .04, pos=(.18, .18, .18))])
    rup = Body("right_upper_arm", pos=(0, -.17, .06),
               joints=[Joint("right_shoulder1", "hinge", (2, 1, 1), range_=(-85, 60)),
                       Joint("right_shoulder2", "hinge", (0, -1, 1), range_=(-85, 60))],
               geoms=[Geom("fromto", .04, (0, 0, 0, .16, -.16, -.16))], children=[rlow])
    llow = Body("left_lower_arm", pos=(.18, .18, -.18),
                joints=[Joint("left_elbow", "hinge", (0, -1, -1), range_=(-90, 50))],
                geoms=[Geom("fromto", .031, (.01, -.01, .01, .17, -.17, .17)), Geom("sphere", .04, pos=(.18, -.18, .18))])
    lup = Body("left_upper_arm", pos=(0, .17, .06),
               joints=[Joint("left_shoulder1", "hinge", (2, -1, 1), range_=(-60, 85)),
                       Joint("left_shoulder2", "hinge", (0, 1, 1), range_=(-60, 85))],
               geoms=[Geom("fromto", .04, (0, 0, 0, .16, .16, -.16))], children=[llow])
    return Body("torso", pos=(0, 0, 1.4),
                geoms=[Geom("fromto", .07, (0, -.07, 0, 0, .07, 0)), Geom("sphere", .09, pos=(0, 0, .19)),
                       Geom("fromto", .06, (-.01, -.06, -.12, -.01, .06, -.12))],
                children=[lwaist, rup, lup])


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    robots = [("hopper", hopper_like(False), True), ("walker2d", hopper_like(True), True),
              ("half_cheetah", half_cheetah(), True), ("ant", ant(), False), ("humanoid", humanoid(), False)]
    for name, root, fixed in robots:
        text, table = emit(name, root, fixed_world=fixed,
                           comment="Port of pybullet_envs' MJCF model with Bullet-importer masses and inertias.")
        with open(os.path.join(here, name + ".urdf"), "w") as f:
            f.write(text)
        print(name, "total mass %.4f" % sum(t[1] for t in table))
        for n, m, c, I in table:
            print("  %-18s m=%.4f com=%s I=%s" % (n, m, np.round(c, 4), np.round(I, 5)))


if __name__ == "__main__":
    main()


def quadruped12():
    """The paper-style 12-servo quadruped (docs/robots.md): box body, 4 legs x (hip abduction about x,
    hip flexion about y, knee about y). Inertias from the solid-shape formulas."""
    body = (0.24, 0.14, 0.05, 0.60)        # box lx, ly, lz (m), mass (kg)
    hip = (0.03, 0.03, 0.03, 0.06)         # small servo bracket box, mass
    thigh_len, thigh_r, thigh_m = 0.10, 0.015, 0.10
    shin_len, shin_r, shin_m = 0.10, 0.012, 0.06
    foot_r = 0.015

    def box_I(lx, ly, lz, m):
        return (m / 12 * (ly * ly + lz * lz), m / 12 * (lx * lx + lz * lz), m / 12 * (lx * lx + ly * ly))

    def rod_I(L, r, m):  # solid cylinder along z
        ix = m * (3 * r * r + L * L) / 12
        return (ix, ix, m * r * r / 2)

    def inertial(com, m, I):
        return (f'    <inertial>\n      <origin xyz="{fmtv(com)}" rpy="0 0 0"/>\n      <mass value="{fmt(m)}"/>\n'
                f'      <inertia ixx="{fmt(I[0])}" ixy="0" ixz="0" iyy="{fmt(I[1])}" iyz="0" izz="{fmt(I[2])}"/>\n'
                f'    </inertial>\n')

    out = ['<?xml version="1.0"?>\n<!-- quadruped12: generated by robots/generate_robots.py; design in docs/robots.md -->\n'
           '<robot name="quadruped12">\n']
    out.append('  <link name="base">\n' + inertial((0, 0, 0), body[3], box_I(*body)) +
               f'    <collision name="body">\n      <origin xyz="0 0 0" rpy="0 0 0"/>\n'
               f'      <geometry><box size="{fmt(body[0])} {fmt(body[1])} {fmt(body[2])}"/></geometry>\n    </collision>\n'
               '  </link>\n')
    legs = [("fl", 0.10, 0.06), ("fr", 0.10, -0.06), ("rl", -0.10, 0.06), ("rr", -0.10, -0.06)]
    for name, x, y in legs:
        out.append(f'  <link name="{name}_hip">\n' + inertial((0, 0, 0), hip[3], box_I(*hip)) + '  </link>\n')
        out.append(f'  <joint name="{name}_hip_abduction" type="revolute">\n    <parent link="base"/>\n'
                   f'    <child link="{name}_hip"/>\n    <origin xyz="{fmt(x)} {fmt(y)} 0" rpy="0 0 0"/>\n'
                   f'    <axis xyz="1 0 0"/>\n    <limit lower="-0.5" upper="0.5" effort="1.5" velocity="6"/>\n  </joint>\n')
        out.append(f'  <link name="{name}_thigh">\n' + inertial((0, 0, -thigh_len / 2), thigh_m, rod_I(thigh_len, thigh_r, thigh_m)) +
                   f'    <collision name="capsule">\n      <origin xyz="0 0 {fmt(-thigh_len / 2)}" rpy="0 0 0"/>\n'
                   f'      <geometry><cylinder radius="{fmt(thigh_r)}" length="{fmt(thigh_len)}"/></geometry>\n'
                   '    </collision>\n  </link>\n')
        out.append(f'  <joint name="{name}_hip_flexion" type="revolute">\n    <parent link="{name}_hip"/>\n'
                   f'    <child link="{name}_thigh"/>\n    <origin xyz="0 0 0" rpy="0 0 0"/>\n'
                   f'    <axis xyz="0 1 0"/>\n    <limit lower="-1.2" upper="1.2" effort="1.5" velocity="6"/>\n  </joint>\n')
        out.append(f'  <link name="{name}_shin">\n' + inertial((0, 0, -shin_len / 2), shin_m, rod_I(shin_len, shin_r, shin_m)) +
                   f'    <collision name="capsule">\n      <origin xyz="0 0 {fmt(-shin_len / 2)}" rpy="0 0 0"/>\n'
                   f'      <geometry><cylinder radius="{fmt(shin_r)}" length="{fmt(shin_len)}"/></geometry>\n'
                   f'    </collision>\n    <collision name="foot">\n      <origin xyz="0 0 {fmt(-shin_len)}" rpy="0 0 0"/>\n'
                   f'      <geometry><sphere radius="{fmt(foot_r)}"/></geometry>\n    </collision>\n  </link>\n')
        out.append(f'  <joint name="{name}_knee" type="revolute">\n    <parent link="{name}_thigh"/>\n'
                   f'    <child link="{name}_shin"/>\n    <origin xyz="0 0 {fmt(-thigh_len)}" rpy="0 0 0"/>\n'
                   f'    <axis xyz="0 1 0"/>\n    <limit lower="-2.4" upper="0" effort="1.5" velocity="6"/>\n  </joint>\n')
    out.append('</robot>\n')
    total = body[3] + 4 * (hip[3] + thigh_m + shin_m)
    return "".join(out), total


if __name__ == "__main__":
    text, total = quadruped12()
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "quadruped12.urdf"), "w") as f:
        f.write(text)
    print("quadruped12 total mass %.3f" % total)

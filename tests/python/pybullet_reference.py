"""The independent reference for graspsim's URDF import: PyBullet's reading of a URDF.

Usage: pybullet_reference.py ROBOT.urdf CONFIGS.txt OUT.txt

CONFIGS.txt has one configuration per line: "joint=position ..." (rad or m). OUT.txt gets
  root NAME                          the base link
  link NAME mass cx cy cz i00 i01 i02 i10 ... i22
                                     kg; COM in the link frame, m; inertia about the COM in
                                     link axes, kg m^2
  frame K NAME x y z qx qy qz qw     configuration K: the URDF link frame (getLinkState [4],
                                     [5]) in the base link's frame, the base at the origin
The robot is loaded with useFixedBase and URDF_USE_INERTIA_FROM_FILE (otherwise PyBullet
recomputes the inertia from the collision shapes), so mass, inertial origin and tensor are the
file's as PyBullet parsed them.
"""
import sys

import pybullet as p


def main():
    urdf, configs_file, out_file = sys.argv[1:4]
    configs = []
    with open(configs_file) as f:
        for line in f:
            if line.strip():
                configs.append({k: float(v) for k, v in
                                (item.split("=") for item in line.split())})
    p.connect(p.DIRECT)
    body = p.loadURDF(urdf, basePosition=[0, 0, 0], useFixedBase=True,
                      flags=p.URDF_USE_INERTIA_FROM_FILE)
    free = p.loadURDF(urdf, basePosition=[0, 0, 5], useFixedBase=False,
                      flags=p.URDF_USE_INERTIA_FROM_FILE)
    n = p.getNumJoints(body)
    joints = {}
    links = {}
    for i in range(n):
        info = p.getJointInfo(body, i)
        joints[info[1].decode()] = i
        links[i] = info[12].decode()
    root = p.getBodyInfo(body)[0].decode()
    links[-1] = root

    def inertial(index):
        # with a fixed base PyBullet reports the base's mass and inertia as 0: read them from
        # a free copy
        d = p.getDynamicsInfo(free if index == -1 else body, index)
        mass, diag, pos, orn = d[0], d[2], d[3], d[4]
        r = p.getMatrixFromQuaternion(orn)
        rot = [r[0:3], r[3:6], r[6:9]]
        tensor = [[sum(rot[a][k] * diag[k] * rot[b][k] for k in range(3)) for b in range(3)]
                  for a in range(3)]
        return {"mass": mass, "com": list(pos), "inertia": tensor}

    out = ["root " + root]
    for i, name in links.items():
        d = inertial(i)
        out.append("link %s %r %s %s" % (name, d["mass"], " ".join(repr(c) for c in d["com"]),
                                         " ".join(repr(v) for row in d["inertia"] for v in row)))
    for k, config in enumerate(configs):
        for name, q in config.items():
            p.resetJointState(body, joints[name], q)
        for i in range(n):
            s = p.getLinkState(body, i, computeForwardKinematics=True)
            out.append("frame %d %s %s" % (k, links[i], " ".join(repr(v) for v in
                                                                 list(s[4]) + list(s[5]))))
    with open(out_file, "w") as f:
        f.write("\n".join(out) + "\n")


main()

"""What a simulated robot's sensors read, from a ``World``: joint states, the base's pose
and velocity, the normal force on each foot, and whether it has fallen."""

import numpy as np

from cpg_ros.sim.world import FALL_TILT, euler


def joint_state(world):
    """(positions, velocities, applied torques) of the profile's joints, flat."""
    d = world.data
    return (d.qpos[world.qadr].copy(), d.qvel[world.vadr].copy(),
            d.ctrl[:len(world.qadr)].copy())


def base_pose(world):
    """Position (3,) and orientation quaternion (w, x, y, z) of the base in the world."""
    return world.base()


def base_twist(world):
    """Linear (3,) and angular (3,) velocity of the base, in the base's own frame (the
    ``child_frame_id`` convention of nav_msgs/Odometry)."""
    d = world.data
    return d.qvel[0:3].copy(), d.qvel[3:6].copy()


def world_velocity(world):
    """Linear velocity of the base (3,) in the world frame."""
    mj, d = world.mujoco, world.data
    out = np.empty(3)
    mj.mju_rotVecQuat(out, d.qvel[0:3], d.qpos[3:7])
    return out


def foot_forces(world):
    """The normal force (N) of the floor on each foot, legs in cell order."""
    mj, m, d = world.mujoco, world.model, world.data
    out = np.zeros(len(world.foot_geoms))
    where = {int(g): k for k, g in enumerate(world.foot_geoms)}
    f = np.zeros(6)
    for i in range(d.ncon):
        c = d.contact[i]
        g1, g2 = int(c.geom1), int(c.geom2)
        leg = where.get(g1) if g2 == world.floor else where.get(g2) if g1 == world.floor \
            else None
        if leg is None:
            continue
        mj.mj_contactForce(m, d, i, f)
        out[leg] += abs(f[0])            # the contact frame's x axis is the normal
    return out


def fallen(world, profile, tilt=FALL_TILT):
    """The base below the profile's fall height, or rolled or pitched beyond ``tilt``
    degrees."""
    pos, quat = world.base()
    roll, pitch, _ = euler(quat)
    return bool(pos[2] < profile.fall_height
                or max(abs(np.degrees(roll)), abs(np.degrees(pitch))) > tilt)

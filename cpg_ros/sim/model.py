"""The MJCF of a legged robot generated from its profile (no downloaded models).

A box trunk, and for every leg the chain of the profile's kinematics with the profile's
joint names, axes (the kinematic axis times the joint's sign, ``ref`` = its zero, so the
MuJoCo joint angle is the robot's), ranges and torque limits (one motor per joint), capsule
links and a sphere foot, on a flat ground. Masses: the profile's ``link_masses`` per leg
(defaults for a Go2-class leg), the trunk takes the rest of the profile's total ``mass``;
inertias are those of plausible solids (the links' centres of mass near their motors, as
on the real robot). Only the feet, links and trunk touching the ground collide (the robot
does not collide with itself).

Physics: a 2 ms step, the implicit-in-velocity integrator, elliptic friction cones with a
high ``impratio`` (little creep of a loaded foot), ground friction 0.8; joint armature,
damping and friction loss of each joint from the profile's leg controller (its
``joint_dynamics``).

A many-legged body (a profile with ``segments``) gets a rigid trunk drawn as one box per
segment. The yaw-pitch leg (two joints) is built like the insect leg without the femur.

A profile with an ``mjcf`` field names the robot's own model instead (Gymnasium's Ant:
``{package: gymnasium, file: envs/mujoco/assets/ant.xml}``, found without importing the
package); ``build`` loads it as it is and only sets the physics step. ``ModelError`` (a
``CpgError``, one line) says when the file or its package is missing.
"""

import importlib.util
import math
from pathlib import Path

import numpy as np

from cpg_ros.body.geometry import LINK_COM, THIGH_ROD
from cpg_ros.errors import CpgError
from cpg_ros.sim import terrain as terrain_mod

FRICTION = 0.8
TIMESTEP = 0.002


class ModelError(CpgError):
    """A robot model that cannot be built (a missing file or package)."""


def external_path(profile):
    """The file of ``profile``'s own MJCF model (its ``mjcf`` field), or None if the
    model is generated. Raises ``ModelError`` if it cannot be found."""
    spec = profile.body.mjcf
    if not spec:
        return None
    if 'path' in spec:
        path = Path(spec['path'])
    else:
        found = importlib.util.find_spec(spec['package'])     # locates, does not import
        if found is None or not found.submodule_search_locations:
            raise ModelError(f'{profile.name}: its model is {spec["file"]} of the Python '
                             f'package {spec["package"]!r}, which is not installed (pip '
                             f'install --no-deps {spec["package"]})')
        path = Path(list(found.submodule_search_locations)[0]) / spec['file']
    if not path.is_file():
        raise ModelError(f'{profile.name}: no model file {path}')
    return path


def _f(*values):
    return ' '.join(f'{v:.6g}' for v in values)


def _box_inertia(mass, size):
    x, y, z = size
    return (mass / 12.0 * (y * y + z * z), mass / 12.0 * (x * x + z * z),
            mass / 12.0 * (x * x + y * y))


def _rod_inertia(mass, length, radius, axis):
    """Diagonal inertia of a solid cylinder along ``axis`` (0, 1 or 2) about its CoM."""
    along = 0.5 * mass * radius * radius
    across = mass / 12.0 * (3.0 * radius * radius + length * length)
    out = [across, across, across]
    out[axis] = along
    return tuple(out)


def trunk_mass(profile):
    """The trunk's mass: the profile's total less the legs (or the profile's trunk mass if
    it gives no total)."""
    body = profile.body
    legs = body.n_legs * sum(body.leg_link_masses().values())
    if body.mass > legs:
        return body.mass - legs
    return body.trunk.mass


def _joint(j, drive, axis):
    """A hinge ``j`` (``JointSpec``) with the dynamics of its ``drive`` (``JointDrive``)."""
    a = np.asarray(axis, dtype=float) * j.sign
    return (f'<joint name="{j.name}" type="hinge" axis="{_f(*a)}" ref="{j.zero:.6g}" '
            f'range="{_f(j.lower, j.upper)}" limited="true" armature="{drive.armature:g}" '
            f'damping="{drive.damping:g}" frictionloss="{drive.friction_loss:g}"/>')


def _mammal_leg(profile, leg, m, indent):
    j0, j1, j2 = leg.joints
    d0, d1, d2 = profile.controller.drives[leg.cell - 1]
    l1, l2 = leg.dims['thigh'], leg.dims['calf']
    r = profile.body.foot_radius
    side = 1.0 if leg.left else -1.0
    hip_i = _rod_inertia(m['hip'], 0.04, 0.046, 1)
    th_i = _rod_inertia(m['thigh'], l1 * THIGH_ROD, 0.03, 2)
    ca_i = _rod_inertia(m['calf'], l2, 0.012, 2)
    p = indent
    return '\n'.join([
        f'{p}<body name="{leg.name}_hip" pos="{_f(*leg.origin)}">',
        f'{p}  <inertial pos="0 {LINK_COM["hip"] * leg.lateral:.6g} 0" mass="{m["hip"]:.6g}" '
        f'diaginertia="{_f(*hip_i)}"/>',
        f'{p}  {_joint(j0, d0, (1, 0, 0))}',
        f'{p}  <geom name="{leg.name}_hip_geom" type="cylinder" size="0.046 0.02" '
        f'pos="0 {side * 0.02:.6g} 0" zaxis="0 1 0" class="link"/>',
        f'{p}  <body name="{leg.name}_thigh" pos="0 {leg.lateral:.6g} 0">',
        f'{p}    <inertial pos="0 {-side * 0.02:.6g} {-LINK_COM["thigh"] * l1:.6g}" '
        f'mass="{m["thigh"]:.6g}" diaginertia="{_f(*th_i)}"/>',
        f'{p}    {_joint(j1, d1, (0, 1, 0))}',
        f'{p}    <geom name="{leg.name}_thigh_geom" type="capsule" '
        f'fromto="0 0 0 0 0 {-l1:.6g}" size="0.022" class="link"/>',
        f'{p}    <body name="{leg.name}_calf" pos="0 0 {-l1:.6g}">',
        f'{p}      <inertial pos="0 0 {-LINK_COM["calf"] * l2:.6g}" '
        f'mass="{m["calf"] + m["foot"]:.6g}" diaginertia="{_f(*ca_i)}"/>',
        f'{p}      {_joint(j2, d2, (0, 1, 0))}',
        f'{p}      <geom name="{leg.name}_calf_geom" type="capsule" '
        f'fromto="0 0 -0.02 0 0 {-(l2 - r - 0.005):.6g}" size="0.012" class="link"/>',
        f'{p}      <geom name="{leg.name}_foot" type="sphere" size="{r:.6g}" '
        f'pos="0 0 {-l2:.6g}" class="foot"/>',
        f'{p}    </body>',
        f'{p}  </body>',
        f'{p}</body>'])


def _insect_leg(profile, leg, m, indent):
    j0, j1, j2 = leg.joints
    d0, d1, d2 = profile.controller.drives[leg.cell - 1]
    lc, lf, lt = leg.dims['coxa'], leg.dims['femur'], leg.dims['tibia']
    r = max(profile.body.foot_radius, 0.005)
    yaw = leg.mount_yaw
    p = indent
    # the leg's frame: x out along the mount direction, z up; pitch axes about -y' so that
    # a positive angle raises the link (right-hand rule about the leg's -y axis)
    quat = (math.cos(0.5 * yaw), 0.0, 0.0, math.sin(0.5 * yaw))
    co_i = _rod_inertia(m['coxa'], max(lc, 0.01), 0.01, 0)
    fe_i = _rod_inertia(m['femur'], lf, 0.01, 0)
    ti_i = _rod_inertia(m['tibia'] + m['foot'], lt, 0.008, 0)
    return '\n'.join([
        f'{p}<body name="{leg.name}_coxa" pos="{_f(*leg.origin)}" quat="{_f(*quat)}">',
        f'{p}  <inertial pos="{0.5 * lc:.6g} 0 0" mass="{m["coxa"]:.6g}" '
        f'diaginertia="{_f(*co_i)}"/>',
        f'{p}  {_joint(j0, d0, (0, 0, 1))}',
        f'{p}  <body name="{leg.name}_femur" pos="{lc:.6g} 0 0">',
        f'{p}    <inertial pos="{0.5 * lf:.6g} 0 0" mass="{m["femur"]:.6g}" '
        f'diaginertia="{_f(*fe_i)}"/>',
        f'{p}    {_joint(j1, d1, (0, -1, 0))}',
        f'{p}    <geom name="{leg.name}_femur_geom" type="capsule" '
        f'fromto="0 0 0 {lf:.6g} 0 0" size="0.01" class="link"/>',
        f'{p}    <body name="{leg.name}_tibia" pos="{lf:.6g} 0 0">',
        f'{p}      <inertial pos="{0.5 * lt:.6g} 0 0" mass="{m["tibia"] + m["foot"]:.6g}" '
        f'diaginertia="{_f(*ti_i)}"/>',
        f'{p}      {_joint(j2, d2, (0, -1, 0))}',
        f'{p}      <geom name="{leg.name}_tibia_geom" type="capsule" '
        f'fromto="0 0 0 {lt - r:.6g} 0 0" size="0.008" class="link"/>',
        f'{p}      <geom name="{leg.name}_foot" type="sphere" size="{r:.6g}" '
        f'pos="{lt:.6g} 0 0" class="foot"/>',
        f'{p}    </body>',
        f'{p}  </body>',
        f'{p}</body>'])


def _yaw_pitch_leg(profile, leg, m, indent):
    j0, j1 = leg.joints
    d0, d1 = profile.controller.drives[leg.cell - 1]
    lc, lt = leg.dims['coxa'], leg.dims['tibia']
    r = max(profile.body.foot_radius, 0.005)
    yaw = leg.mount_yaw
    p = indent
    quat = (math.cos(0.5 * yaw), 0.0, 0.0, math.sin(0.5 * yaw))
    co_i = _rod_inertia(m['coxa'], max(lc, 0.01), 0.01, 0)
    ti_i = _rod_inertia(m['tibia'] + m['foot'], lt, 0.01, 0)
    return '\n'.join([
        f'{p}<body name="{leg.name}_coxa" pos="{_f(*leg.origin)}" quat="{_f(*quat)}">',
        f'{p}  <inertial pos="{0.5 * lc:.6g} 0 0" mass="{m["coxa"]:.6g}" '
        f'diaginertia="{_f(*co_i)}"/>',
        f'{p}  {_joint(j0, d0, (0, 0, 1))}',
        f'{p}  <geom name="{leg.name}_coxa_geom" type="capsule" '
        f'fromto="0 0 0 {max(lc, 1e-3):.6g} 0 0" size="0.01" class="link"/>',
        f'{p}  <body name="{leg.name}_tibia" pos="{lc:.6g} 0 0">',
        f'{p}    <inertial pos="{0.5 * lt:.6g} 0 0" mass="{m["tibia"] + m["foot"]:.6g}" '
        f'diaginertia="{_f(*ti_i)}"/>',
        f'{p}    {_joint(j1, d1, (0, -1, 0))}',
        f'{p}    <geom name="{leg.name}_tibia_geom" type="capsule" '
        f'fromto="0 0 0 {lt - r:.6g} 0 0" size="0.01" class="link"/>',
        f'{p}    <geom name="{leg.name}_foot" type="sphere" size="{r:.6g}" '
        f'pos="{lt:.6g} 0 0" class="foot"/>',
        f'{p}  </body>',
        f'{p}</body>'])


LEG_BUILDERS = {'mammal': _mammal_leg, 'insect': _insect_leg, 'yaw_pitch': _yaw_pitch_leg}


def _trunk_geoms(profile, size):
    """The trunk's box, or one box per segment of a many-legged body."""
    seg = profile.body.segments
    if seg is None:
        half = tuple(0.5 * s for s in size)
        return (f'      <geom name="trunk_geom" type="box" size="{_f(*half)}" density="0"\n'
                f'        rgba="0.2 0.4 0.8 1"/>')
    half = tuple(0.5 * s for s in seg.size)
    rows = []
    for k, x in enumerate(seg.centres()):
        shade = '0.2 0.4 0.8 1' if k % 2 == 0 else '0.25 0.5 0.9 1'
        rows.append(f'      <geom name="trunk_geom_{k + 1}" type="box" size="{_f(*half)}" '
                    f'pos="{x:.6g} 0 0" density="0" rgba="{shade}"/>')
    return '\n'.join(rows)


def mjcf(profile, timestep=TIMESTEP, friction=FRICTION, terrain=None, payload=0.0):
    """The MJCF text of ``profile``'s robot on a flat ground. The trunk's free joint is
    named ``root``, its body ``trunk``; the feet are geoms ``<leg>_foot``; actuator i drives
    ``profile.body.joint_names()[i]``. For a profile with its own model (``mjcf``): that file's
    text, as it is. ``terrain``: a ``terrain.Terrain`` (its gravity, boxes and friction);
    ``payload``: kg on the trunk's top."""
    path = external_path(profile)
    if path is not None:
        if terrain is not None or payload:
            raise ModelError(f'{profile.name}: terrain and payload need a generated model')
        return path.read_text(encoding='utf-8')
    gravity = ground = extra = ''
    if terrain is not None:
        if terrain.friction is not None:
            friction = terrain.friction
        if terrain.slope or terrain.cross_slope:
            gravity = f' gravity="{terrain_mod.gravity_text(terrain)}"'
        boxes = terrain_mod.geoms(terrain, friction)
        ground = f'\n{boxes}' if boxes else ''
    if payload:
        if not (math.isfinite(payload) and payload > 0.0):
            raise ValueError(f'payload: kg > 0, got {payload!r}')
        extra = '\n' + terrain_mod.payload_body(payload, profile.body.trunk.size)
    body = profile.body
    masses = body.leg_link_masses()
    tm = trunk_mass(profile)
    size = body.trunk.size
    ti = _box_inertia(tm, size)
    build = LEG_BUILDERS[body.leg_kind]
    legs = '\n'.join(build(profile, leg, masses, '      ') for leg in body.legs)
    motors = '\n'.join(
        f'    <motor name="{j.name}_motor" joint="{j.name}" gear="1" ctrllimited="true" '
        f'ctrlrange="{_f(-d.torque, d.torque)}"/>'
        for leg, drives in zip(body.legs, profile.controller.drives)
        for j, d in zip(leg.joints, drives))
    return f'''<mujoco model="{profile.name}">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="{timestep:g}" integrator="implicitfast" cone="elliptic"
    impratio="100"{gravity}/>
  <default>
    <geom contype="1" conaffinity="0" condim="3" friction="{friction:g} 0.02 0.01"/>
    <default class="link"><geom density="0" rgba="0.3 0.3 0.35 1"/></default>
    <default class="foot"><geom density="0" condim="6" priority="1"
      friction="{friction:g} 0.02 0.01" rgba="0.1 0.1 0.1 1"/></default>
  </default>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.85 0.85 0.85"
      rgb2="0.72 0.72 0.72" width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="2 2" texuniform="true"/>
  </asset>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="0 0 0.05" contype="1" conaffinity="1"
      friction="{friction:g} 0.02 0.01" material="grid"/>{ground}
    <body name="trunk" pos="0 0 {body.stance.body_height:.6g}">
      <freejoint name="root"/>
      <inertial pos="{_f(*body.trunk.com)}" mass="{tm:.6g}" diaginertia="{_f(*ti)}"/>
{_trunk_geoms(profile, size)}{extra}
{legs}
    </body>
  </worldbody>
  <actuator>
{motors}
  </actuator>
</mujoco>
'''


def build(profile, timestep=TIMESTEP, **kwargs):
    """``mujoco.MjModel`` of ``profile`` (imports mujoco); an external model with its physics
    step set to ``timestep``."""
    import mujoco
    path = external_path(profile)
    if path is None:
        return mujoco.MjModel.from_xml_string(mjcf(profile, timestep=timestep, **kwargs))
    m = mujoco.MjModel.from_xml_path(str(path))
    m.opt.timestep = timestep
    return m

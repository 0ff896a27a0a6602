"""What a simulated run measured: the time series of a run and its metrics.

``RunTrace`` keeps, step by step, the trunk's pose, the feet's contacts, the commanded
stance, the joints' distance from their targets and the actuators' mechanical power;
``measure`` turns it into ``RunMetrics`` (one run) with a ``SegmentMetrics`` per gait
between switches.

The mechanical cost of transport (Hoyt & Taylor's cost per distance, made dimensionless) is

    CoT = integral of sum_joints |tau q_dot| dt / (m g d)   = mean power / (m g v),

tau the actuator torques, q_dot the joint velocities (``World.joint_states``), m the
model's total mass, g gravity, d the distance along the initial heading over the same time:
a whole number of strides (the largest that fits the measured time), so that every phase of
the stride counts once. Negative work is counted as positive (|tau q_dot|: no recovery).
"""

import math
from dataclasses import asdict, dataclass, fields
from typing import Dict, List, Optional, Tuple

import numpy as np


def euler(quat):
    """Roll, pitch, yaw (rad) of MuJoCo quaternions (w, x, y, z), (..., 4)."""
    w, x, y, z = (quat[..., i] for i in range(4))
    roll = np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = np.arcsin(np.clip(2 * (w * y - z * x), -1.0, 1.0))
    yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return roll, pitch, yaw


def tilt_deg(roll, pitch):
    """The larger of |roll| and |pitch|, in degrees."""
    return np.degrees(np.maximum(np.abs(roll), np.abs(pitch)))


@dataclass(frozen=True)
class SegmentMetrics:
    """One gait between switches, measured from the end of its switch (transition and
    release left out; the first from the end of the warm-up)."""

    gait: str
    speed: float                  # m/s along the initial heading
    bl_per_stride: float          # speed / stride frequency / body length
    heading_drift: float          # deg, yaw at the segment's end less at its start
    cost_of_transport: float = float('nan')   # over its whole strides (module docstring)


@dataclass(frozen=True)
class Series:
    """The time series of a run (``simulate(..., record=True)``), one row a physics step."""

    t: np.ndarray                 # s after the start
    pos: np.ndarray               # (steps, 3) m, the trunk's position
    roll: np.ndarray              # rad
    pitch: np.ndarray             # rad
    yaw: np.ndarray               # rad, unwrapped
    contact: np.ndarray           # (steps, legs) the foot touches the floor
    stance: np.ndarray            # (steps, legs) the output stage's stance flags


@dataclass(frozen=True)
class RunMetrics:
    """A run of ``simulate``: what was asked, and what was measured after the warm-up
    (from ``measured_from`` s) unless said otherwise."""

    robot: str
    gait: str                     # the first gait
    stride_frequency: float       # strides/s
    seconds: float                # asked (a fall may end the run earlier)
    cmd_vel: Optional[tuple]      # (vx, vy, wz), or None: the gait's own step forward
    switches: list                # [(gait, t), ...] in time order
    speed: float                  # m/s along the initial heading
    bl_per_stride: float          # body lengths a stride
    lateral_speed: float          # m/s across the initial heading (+ left)
    yaw_rate: float               # rad/s
    lateral_drift: float          # m across the initial heading over the measured time
    measured_from: float          # s
    heading_drift: float          # deg, yaw at the end less at the start
    max_heading_drift: float      # deg, the largest |yaw - start| all along
    max_roll: float               # deg
    max_pitch: float              # deg
    duty: Dict[str, float]        # per leg: share of the time its foot touches the ground
    duty_commanded: Dict[str, float]   # the same from the output stage's stance flags
    fell: bool                    # below the fall height or beyond the fall tilt
    fell_at: Optional[float]      # s
    min_height: float             # m, the trunk's lowest, all along
    accepted: bool                # no fall, within the acceptance limits all along
    max_tilt: float               # deg, the largest roll or pitch, all along
    distance: float               # m, start to end, in the plane
    path_speed: float             # m/s along the path (for turns)
    clamped: int                  # joint targets clamped to their limits
    unreachable: int              # foot targets outside the workspace
    tracking_rms: float           # rad, the joints' distance from the path's targets, RMS
    tracking_max: float           # rad, and the largest
    cost_of_transport: float      # mechanical, over whole strides (module docstring)
    mechanical_power: float       # W, sum |tau q_dot| averaged over those strides
    cot_strides: int              # the whole strides it is averaged over
    segments: List[SegmentMetrics]
    wall: float                   # s of wall time, building the model included
    joint_damping: Optional[list] = None   # N m s/rad per joint: the compensation's at the end
    snapshots: Optional[List[Tuple[float, np.ndarray]]] = None   # (t, qpos) if asked
    trace: Optional[Series] = None    # if recorded

    def as_dict(self):
        """The run as plain data (the JSON record of ``cpg sim``): every field but
        ``wall``, ``snapshots`` and ``trace``."""
        skip = ('wall', 'snapshots', 'trace')
        out = {f.name: getattr(self, f.name) for f in fields(self) if f.name not in skip}
        out['segments'] = [asdict(s) for s in self.segments]
        return out


class RunTrace:
    """The run's samples, step 0 (after settling) to ``steps``, and the tracking error
    after step ``warm``."""

    def __init__(self, world, steps, warm):
        legs = world.profile.body.n_legs
        self.warm = warm
        self.pos = np.empty((steps + 1, 3))
        self.quat = np.empty((steps + 1, 4))
        self.contact = np.zeros((steps + 1, legs), dtype=bool)
        self.stance = np.zeros((steps + 1, legs), dtype=bool)
        self.pos[0], self.quat[0] = world.base()
        self.contact[0] = world.contacts()
        n = len(world.qadr)
        self.err2, self.err_max, self.n_err = np.zeros(n), np.zeros(n), 0
        self.power = np.zeros(steps + 1)    # W: sum |tau q_dot| after each step
        self.mass = float(np.sum(world.model.body_mass))
        self.gravity = float(np.linalg.norm(world.model.opt.gravity))

    def sample(self, j, world, q_target, stance):
        """After step ``j``: the world's state, the targets it tracked and the stance
        flags."""
        if j > self.warm:
            e = q_target - world.data.qpos[world.qadr]
            self.err2 += e * e
            self.err_max = np.maximum(self.err_max, np.abs(e))
            self.n_err += 1
        self.pos[j], self.quat[j] = world.base()
        self.contact[j] = world.contacts()
        self.stance[j] = stance
        d = world.data
        self.power[j] = float(np.abs(d.qfrc_actuator[world.vadr] * d.qvel[world.vadr]).sum())

    def first_fall(self, a, b, criteria):
        """The first step in a..b-1 below the fall height or beyond the fall tilt, or
        None."""
        roll, pitch, _ = euler(self.quat[a:b])
        bad = ((self.pos[a:b, 2] < criteria.fall_height)
               | (tilt_deg(roll, pitch) > criteria.fall_tilt))
        return a + int(np.argmax(bad)) if np.any(bad) else None


@dataclass(frozen=True)
class Run:
    """What ``measure`` needs to know of a run besides its trace."""

    gait: str
    stride_frequency: float
    seconds: float
    cmd_vel: Optional[tuple]
    switches: list
    dt: float
    steps: int                    # asked
    done: int                     # run (fewer after a fall)
    fell_at: Optional[float]
    settle_strides: float         # a switch's transition and release
    clamped: int
    unreachable: int


class Path:
    """The trunk's path up to step ``done``, seen along the initial heading."""

    def __init__(self, trace, done, dt):
        self.pos, self.done, self.dt = trace.pos[:done + 1], done, dt
        self.roll, self.pitch, yaw = euler(trace.quat[:done + 1])
        self.yaw = np.unwrap(yaw)
        self.heading0 = self.yaw[0]

    def window(self, a, b):
        """Forward and lateral speed (m/s) and yaw rate (rad/s) from step a to b, or None
        if too short."""
        a, b = min(a, self.done), min(b, self.done)
        if b - a < 2:
            return None
        dpos = self.pos[b, :2] - self.pos[a, :2]
        c, s = math.cos(self.heading0), math.sin(self.heading0)
        fwd = (c * dpos[0] + s * dpos[1]) / ((b - a) * self.dt)
        lat = (-s * dpos[0] + c * dpos[1]) / ((b - a) * self.dt)
        return fwd, lat, (self.yaw[b] - self.yaw[a]) / ((b - a) * self.dt)

    def speed_along(self, a, b, every=0.1):
        """Mean speed along the path (m/s) between steps a and b, from positions every
        0.1 s (the stride's sway averaged out)."""
        k = max(1, int(round(every / self.dt)))
        p = self.pos[a:b + 1:k, :2]
        if len(p) < 2:
            return float('nan')
        return float(np.sum(np.hypot(*np.diff(p, axis=0).T)) / ((len(p) - 1) * k * self.dt))


def cost_of_transport(trace, path, a, b, f, dt):
    """(CoT, mean power W, strides) from step ``a`` over the most whole strides at ``f``
    strides/s that end by step ``b`` (module docstring); NaN if not one stride fits or the
    robot does not move forward."""
    strides = int(math.floor((min(b, path.done) - a) * dt * f + 1e-9))
    if strides < 1:
        return float('nan'), float('nan'), 0
    end = a + int(round(strides / f / dt))
    w = path.window(a, end)
    power = float(np.mean(trace.power[a + 1:end + 1]))
    if w is None or not w[0] > 1e-3:
        return float('nan'), power, strides
    return power / (trace.mass * trace.gravity * w[0]), power, strides


def _segments(run, path, warm, body_length, trace):
    """Per gait between switches, from the end of each switch."""
    dt, f, done = run.dt, run.stride_frequency, run.done
    bounds = [0] + [int(round(ts / dt)) for _, ts in run.switches] + [run.steps]
    names = [run.gait] + [g for g, _ in run.switches]
    out = []
    for k, name in enumerate(names):
        a = bounds[k] + (warm if k == 0 else int(round(run.settle_strides / f / dt)))
        w = path.window(a, bounds[k + 1])
        if w is None:
            out.append(SegmentMetrics(name, float('nan'), float('nan'), float('nan')))
            continue
        cot = cost_of_transport(trace, path, a, bounds[k + 1], f, dt)[0]
        out.append(SegmentMetrics(name, w[0], w[0] / f / body_length, math.degrees(
            path.yaw[min(bounds[k + 1], done)] - path.yaw[min(a, done)]), cot))
    return out


def measure(profile, trace, run, wall, snapshots=None, record=False, joint_damping=None):
    """``RunMetrics`` of ``run`` (its ``RunTrace``) on ``profile``."""
    dt, f, done, warm = run.dt, run.stride_frequency, run.done, trace.warm
    path = Path(trace, done, dt)
    bl = profile.body.body_length
    meas = path.window(warm, done)
    if meas is not None:
        fwd, lat, yaw_rate = meas
        moved = dict(speed=fwd, bl_per_stride=fwd / f / bl, lateral_speed=lat,
                     yaw_rate=yaw_rate, lateral_drift=lat * (min(done, run.steps) - warm) * dt)
    else:
        moved = dict.fromkeys(('speed', 'bl_per_stride', 'lateral_speed', 'yaw_rate',
                               'lateral_drift'), float('nan'))
    after = slice(min(warm, done), done + 1)
    pos, yaw = path.pos, path.yaw
    tilt = tilt_deg(path.roll, path.pitch)
    contact, stance = trace.contact[:done + 1], trace.stance[:done + 1]
    legs = profile.body.leg_names()
    n_err = trace.n_err
    min_height, max_tilt = float(np.min(pos[:, 2])), float(np.max(tilt))
    cot, power, cot_strides = cost_of_transport(trace, path, min(warm, done), done, f, dt)
    series = None
    if record:
        series = Series(t=np.arange(done + 1) * dt, pos=pos, roll=path.roll,
                        pitch=path.pitch, yaw=yaw, contact=contact, stance=stance)
    return RunMetrics(
        robot=profile.name, gait=run.gait, stride_frequency=f, seconds=run.seconds,
        cmd_vel=run.cmd_vel, switches=run.switches, **moved,
        measured_from=min(warm, done) * dt,
        heading_drift=math.degrees(yaw[-1] - path.heading0),
        max_heading_drift=math.degrees(float(np.max(np.abs(yaw - path.heading0)))),
        max_roll=float(np.degrees(np.max(np.abs(path.roll[after])))),
        max_pitch=float(np.degrees(np.max(np.abs(path.pitch[after])))),
        duty={leg: float(np.mean(contact[after, k])) for k, leg in enumerate(legs)},
        duty_commanded={leg: float(np.mean(stance[after, k])) for k, leg in enumerate(legs)},
        fell=run.fell_at is not None, fell_at=run.fell_at, min_height=min_height,
        accepted=run.fell_at is None and profile.criteria.accepts(min_height, max_tilt),
        max_tilt=max_tilt, distance=float(np.hypot(*(pos[-1, :2] - pos[0, :2]))),
        path_speed=path.speed_along(warm, done),
        clamped=run.clamped, unreachable=run.unreachable,
        tracking_rms=float(np.sqrt(np.mean(trace.err2) / n_err)) if n_err else float('nan'),
        tracking_max=float(np.max(trace.err_max)) if n_err else float('nan'),
        cost_of_transport=cot, mechanical_power=power, cot_strides=cot_strides,
        segments=_segments(run, path, warm, bl, trace), wall=wall, snapshots=snapshots,
        trace=series, joint_damping=joint_damping)

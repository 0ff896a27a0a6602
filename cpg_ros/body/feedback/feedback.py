"""The closed loop between the body and the CPG's output stage, one batch at a time.

``Feedback`` takes the node's measurements as they arrive (``joint_states``, ``imu``,
``odom``, ``foot_forces``; see ``state``) and, when ``Locomotion.run`` computes a batch,
acts on it in three places:

1. the legs' phases (``phase_events``): touch-down and lift-off from load;
2. the stride (``speed_hold``): a velocity correction added to the command before the
   reach bounds the stride;
3. the feet (``foot_placement``, ``stance_height``, ``posture``): touch-down shifts
   against the velocity error, stance heights for early and late touch-downs, the ground
   plane levelling the trunk.

Everything is decided at the batch's start from the state measured then (the latest
inputs: at most one batch old in a node that measures every batch), then applied to the
batch's samples in closed form. Inputs missing or older than ``Gains.stale`` leave their
terms open loop (the integrals decay, the events stop); a gait that is not moving
steadily (the stand, a switch, the standing start) holds the events and the integrals.
``enabled = False``: ``Locomotion`` does not call it at all (today's output exactly).
Every output is bounded and finite: a non-finite offset is replaced by 0.
"""

import numpy as np

from cpg_ros.body.feedback.foot_placement import FootPlacement
from cpg_ros.body.feedback.phase_events import PhaseEvents
from cpg_ros.body.feedback.posture import Posture
from cpg_ros.body.feedback.speed_hold import SpeedHold
from cpg_ros.body.feedback.stance_height import StanceHeight
from cpg_ros.body.feedback.state import Inputs, StateEstimate
from cpg_ros.body.leg_output import SHAPE_INDEX

MOVING = 0.999        # the shaping's ``moving`` at or above which the gait moves


def level(points, roll, pitch):
    """Trunk-frame points (..., 3) in the level frame (the trunk's heading, z against
    gravity): R_y(pitch) R_x(roll) p."""
    cr, sr, cp, sp = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch)
    rot = np.array([[cp, sp * sr, sp * cr], [0.0, cr, -sr], [-sp, cp * sr, cp * cr]])
    return points @ rot.T


def _finite(a):
    return np.where(np.isfinite(a), a, 0.0)


class Feedback:
    """The feedback of one robot (see the module docstring).

    ``profile``: the robot (its legs, mass, kinematics); ``gains``: a ``Gains`` (default:
    the profile's ``feedback`` section); ``enabled``: the switch."""

    def __init__(self, profile, gains=None, enabled=True):
        self.profile = profile
        self.gains = gains if gains is not None else profile.feedback
        self.enabled = bool(enabled)
        legs = profile.body.n_legs
        self.inputs = Inputs(profile)
        self.state = StateEstimate(profile)
        self.events = PhaseEvents(legs)
        self.height = StanceHeight(legs)
        self.placement = FootPlacement(legs)
        self.posture = Posture()
        self.speed = SpeedHold()
        self.time = 0.0               # the clock: the start of the next batch (s)
        self._last = None             # when the estimate was last updated
        self._duty = 0.5
        self._active = False
        self.network_rate = None      # the batch's leg phase rates before the feedback

    # -- the inputs, as the node receives them (``age``: s before now) -----------------

    def joint_states(self, position, velocity=None, effort=None, age=0.0):
        self.inputs.joint_states(self.time, position, velocity, effort, age)

    def imu(self, orientation=None, angular_velocity=None, linear_acceleration=None,
            age=0.0):
        self.inputs.imu(self.time, orientation, angular_velocity, linear_acceleration, age)

    def odom(self, linear, angular=None, age=0.0):
        self.inputs.odom(self.time, linear, angular, age)

    def foot_forces(self, forces, age=0.0):
        self.inputs.foot_forces(self.time, forces, age)

    def set_gains(self, **values):
        """Replace some gains (a node parameter): ValueError on an unknown name or a value
        out of its range (the gains in use stay)."""
        self.gains = self.gains.replace(**values)

    # -- the batch (called by Locomotion and LegOutput) ---------------------------------

    def begin(self, dt, n, output):
        """Update the estimate and the controllers for the batch of ``n`` samples ``dt``
        apart that ``output`` (the ``LegOutput``) is about to draw."""
        g = self.gains
        shape = output.current_shape()
        self._duty = float(shape[SHAPE_INDEX['duty']])
        moving = float(shape[SHAPE_INDEX['moving']])
        self._active = moving >= MOVING and not output.switching
        f = output.stride_frequency
        cmd = output.command_velocity()
        elapsed = n * dt if self._last is None else self.time - self._last
        self._last = self.time
        st = self.state.update(self.inputs, self.time, max(elapsed, 0.0), f, g)
        contact = st.contact if self._active else np.full(self.profile.body.n_legs, -1, np.int8)
        feet = st.feet
        if feet is not None and st.roll is not None:
            feet = level(feet, st.roll, st.pitch)
        heights = self.height.foot_heights(contact, self.events.psi_last, self._duty, feet,
                                           g)
        landed = self.height.early_landings(contact, heights, self.events.psi_last,
                                            self._duty, g)
        self.events.begin(contact, landed, self._duty, g)
        self.height.begin(contact, landed, heights, self.events.psi_last, self._duty, g)
        self.posture.begin(st.roll, st.pitch, elapsed, g, True,
                           float(shape[SHAPE_INDEX['body_pitch']]))
        self.speed.begin(st.velocity, st.yaw_rate, cmd, self.posture.slopes, elapsed, g,
                         self._active, moving > 0.0)
        self.placement.begin(st.velocity_fast, cmd, g, self._active)
        self.time += n * dt

    def phases(self, phase, rate):
        """The legs' phases and rates (n, legs) after the touch-down and lift-off events."""
        self.network_rate = rate
        psi, out = self.events.apply(phase, rate, self._duty, self.gains)
        return _finite(psi), _finite(out)

    def correct_strides(self, strides, f, reach):
        """The stride vectors (n, 3) with the speed loop's correction (``stride_share`` of
        the reach-limited stride ``reach`` (n, 2) at most, or the commanded one if
        longer), for the stride frequencies ``f`` (n,)."""
        base = strides
        out = base + self.speed.correction[None, :] / np.maximum(f, 1e-6)[:, None]
        asked = out[-1].copy()
        cap = np.maximum(np.abs(base[:, :2]), self.gains.stride_share * reach)
        out[:, :2] = np.clip(out[:, :2], -cap, cap)
        turn = np.maximum(np.abs(base[:, 2]), self.gains.yaw_step)
        out[:, 2] = np.clip(out[:, 2], -turn, turn)
        self.speed.limited(asked, out[-1])
        return _finite(out)

    def feet(self, phase, rate, col, px, foot, velocity, foot_radius):
        """The foot targets and velocities (n, legs, 3) with the placement, stance height
        and posture offsets."""
        g = self.gains
        duty = col['duty']
        ground = -col['body_height'] + foot_radius + np.tan(col['body_pitch']) * px
        lift = foot[..., 2] - ground
        xy, xy_rate = self.placement.apply(phase, rate, duty)
        z, z_rate = self.height.apply(phase, rate, duty, lift, velocity[..., 2], g)
        foot = foot.copy()
        velocity = velocity.copy()
        foot[..., :2] += _finite(xy)
        velocity[..., :2] += _finite(xy_rate)
        pz, pz_rate = self.posture.apply(foot, velocity, g)
        foot[..., 2] += _finite(z) + _finite(pz)
        velocity[..., 2] += _finite(z_rate) + _finite(pz_rate)
        return foot, velocity

    def input_status(self):
        """Per input (``state.INPUTS``): 'fresh', 'stale: open loop' (older than the
        ``stale`` gain) or 'none: open loop' (never arrived), at the feedback's present."""
        out = {}
        for name, stamp in self.inputs.stamp.items():
            if self.inputs.fresh(name, self.time, self.gains.stale):
                out[name] = 'fresh'
            else:
                out[name] = 'stale: open loop' if np.isfinite(stamp) else 'none: open loop'
        return out

    def diagnostics(self):
        """What the loop sees and does now (for logs and the node's diagnostics)."""
        st = self.state
        return {'roll': st.roll, 'pitch': st.pitch,
                'velocity': None if st.velocity is None else st.velocity.tolist(),
                'contact': st.contact.tolist(), 'load': st.load.tolist(),
                'phase_offset': self.events.delta.tolist(),
                'stance_height': self.height.value_last.tolist(),
                'placement': self.placement.target.tolist(),
                'ground_slopes': self.posture.slopes.tolist(),
                'speed_correction': self.speed.correction.tolist()}

    def save(self):
        st = self.state
        return (self.time, self._last, self._duty, self._active,
                (st._tilt.value.copy(), st._vel.value.copy(), st._fast.value.copy(),
                 st._yaw.value.copy(), st.contact.copy()),
                self.events.save(), self.height.save(), self.placement.save(),
                self.posture.save(), self.speed.save())

    def restore(self, saved):
        (self.time, self._last, self._duty, self._active, est, events, height, placement,
         posture, speed) = saved
        st = self.state
        (st._tilt.value, st._vel.value, st._fast.value, st._yaw.value,
         st.contact) = (np.copy(x) for x in est)
        self.events.restore(events)
        self.height.restore(height)
        self.placement.restore(placement)
        self.posture.restore(posture)
        self.speed.restore(speed)

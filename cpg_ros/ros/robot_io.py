"""The robot-profile side of ``cpg_node``: its parameters and ``cmd_vel``.

With a ``robot`` profile the node publishes the robot's joints (``scheduling.sources.
RobotSource``) and takes a body velocity on ``cmd_vel`` (``geometry_msgs/Twist``:
linear.x forward, linear.y sideways, angular.z the turn rate; the other fields are not a
legged robot's to follow and are ignored). A command ramps in over a stride (the output
stage's ramp). After ``cmd_vel_timeout`` seconds without a command the robot steps in
place; before any command it walks at its gait's step (``step_length``). A command that
is not finite, or absurd (``body.command``: faster than ``MAX_SPEED`` or ``MAX_TURN``), is
dropped with a WARN.
"""

import time

from geometry_msgs.msg import Twist

from cpg_ros.body.command import refusal
from cpg_ros.ros.parameters import Spec


def robot_specs(profile):
    """The parameters that exist with a robot profile (ranges from the profile)."""
    reach = profile.body.leg_reach()
    return [
        Spec('step_length', 0.0, 'body travel a stride without a velocity command, m; 0 = '
             'each gait\'s own (the profile\'s); ramped over a stride', 0.0,
             round(4.0 * max(profile.shaping.default.reach), 3)),
        Spec('swing_height', 0.0, 'foot lift at mid-swing, m; 0 = each gait\'s own (the '
             'profile\'s); ramped over a stride', 0.0, round(0.5 * reach, 3)),
        Spec('body_height', 0.0, 'trunk above the ground, m; 0 = the profile\'s; ramped over '
             'a stride', 0.0, round(reach, 3)),
        Spec('cmd_vel_timeout', 0.5, 'seconds without cmd_vel after which the robot steps '
             'in place', 0.05, 60.0),
        Spec('joint_compensation', True, 'the targets compensate for how the joints follow '
             'them through the profile\'s leg controller (where the profile states its '
             'joints\' dynamics); false: the foot paths\' joint angles as they are',
             read_only=True),
        Spec('joint_adaptation', True, 'estimate the joints\' damping from joint_states and '
             'compensate with it (false: the profile\'s)'),
        Spec('joint_states_timeout', 0.1, 'seconds after which joint_states are stale: no '
             'adaptation', 0.01, 10.0),
        Spec('feedback', True, 'close the loop: the rhythm and the feet listen to '
             'joint_states, imu, odom and foot_contacts as they arrive (body/feedback); '
             'false: open loop, the targets of no feedback exactly'),
        Spec('feedback_timeout', 0.1, 'seconds after which a feedback input is stale: its '
             'terms fall back to open loop', 0.01, 10.0),
    ]


OVERRIDE_PARAMS = ('step_length', 'swing_height', 'body_height')


class CommandInput:
    """``cmd_vel`` for a node: ``apply(vx, vy, wz)`` is called (in the subscription's or
    the timer's callback) with each accepted command, and with (0, 0, 0) once the commands
    stop for ``timeout`` seconds."""

    def __init__(self, node, apply, timeout):
        self.node, self.apply = node, apply
        self.timeout = float(timeout)
        self.last = None          # monotonic time of the last accepted command
        self.command = None       # (vx, vy, wz) of the last accepted one
        self.timed_out = False
        self.dropped = 0
        self.sub = node.create_subscription(Twist, 'cmd_vel', self._on_twist, 10)
        self.timer = node.create_timer(0.05, self._check, clock=node.steady_clock)

    def _on_twist(self, msg):
        v = (msg.linear.x, msg.linear.y, msg.angular.z)
        reason = refusal(*v)
        if reason:
            self.dropped += 1
            self.node.get_logger().warning(
                f'cmd_vel dropped: linear ({v[0]!r}, {v[1]!r}) m/s, angular {v[2]!r} rad/s: '
                f'{reason}', throttle_duration_sec=5.0)
            return
        self.last = time.monotonic()
        self.command = v
        self.timed_out = False
        self.apply(*v)

    def _check(self):
        if self.last is None or self.timed_out:
            return
        if time.monotonic() - self.last > self.timeout:
            self.timed_out = True
            self.node.get_logger().info(f'no cmd_vel for {self.timeout:g} s: stepping in '
                                        'place')
            self.apply(0.0, 0.0, 0.0)

    def status(self):
        """Key-value pairs for the node's diagnostics."""
        if self.command is None:
            state = 'none (walking at the step length)'
        elif self.timed_out:
            state = 'timed out (stepping in place)'
        else:
            state = 'vx {:.3f} m/s, vy {:.3f} m/s, wz {:.3f} rad/s'.format(*self.command)
        return {'cmd_vel': state, 'cmd_vel_dropped': str(self.dropped)}

    def destroy(self):
        self.node.destroy_subscription(self.sub)
        self.node.destroy_timer(self.timer)

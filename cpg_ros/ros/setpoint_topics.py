"""The setpoint topics of ``cpg_node``: ``~/joint_setpoints``, ``~/legs/<leg>`` and, with a
robot profile, ``~/leg_phases``.

One message per topic is made once and refilled each tick (the hot path: no allocation
beyond the message's own arrays). The topics are volatile (a message nobody hears is
lost), so a tick sends only to topics with a subscriber; which ones have one is looked up
by ``refresh`` (the node calls it at a new batch, at most every 25 ms).
"""

from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray, MultiArrayDimension

OFFSET_READ_NS = 20_000  # a clock offset read taking longer is not trusted


class SetpointTopics:
    """The lifecycle publishers of one node's setpoints: legs ``leg_names`` with the joints
    ``joints[k]`` (names, chain order) of leg k; ``states``: ``~/joint_setpoints`` and,
    with ``per_leg``, ``~/legs/<leg>``; ``phases``: also ``~/leg_phases`` (one row per leg:
    phase, stance flag)."""

    def __init__(self, node, leg_names, joints, per_leg=True, phases=False, states=True):
        self.node = node
        self.width = len(joints[0])
        names = [j for leg in joints for j in leg]
        self.all = (node.create_lifecycle_publisher(JointState, '~/joint_setpoints', 10)
                    if states else None)
        self.legs = [node.create_lifecycle_publisher(JointState, f'~/legs/{leg}', 10)
                     for leg in leg_names] if per_leg and states else []
        self.msg = JointState(name=names)
        self.leg_msgs = [JointState(name=list(leg)) for leg in joints]
        self.phases = None
        if phases:
            self.phases = node.create_lifecycle_publisher(Float64MultiArray, '~/leg_phases',
                                                          10)
            n = len(leg_names)
            self.phase_msg = Float64MultiArray()
            self.phase_msg.layout.dim = [
                MultiArrayDimension(label='legs', size=n, stride=2 * n),
                MultiArrayDimension(label='phase_stance', size=2, stride=2)]
        self.heard = self.phases_heard = False
        self.legs_heard = []      # (publisher, message, first index) of legs with listeners
        self.offset_ns = 0        # node clock minus tick clock

    def refresh(self, tick_clock, ros_clock):
        """Which topics have subscribers now, and the stamps' offset (``ros_clock`` less
        ``tick_clock``: the node clock's time of a sample on the tick grid). The offset is
        read between two reads of the tick clock: a read interrupted by more than
        ``OFFSET_READ_NS`` keeps the last offset."""
        offset = 0
        if tick_clock is not ros_clock:
            before = tick_clock.now().nanoseconds
            offset = ros_clock.now().nanoseconds
            after = tick_clock.now().nanoseconds
            offset -= (before + after) // 2
            if after - before > OFFSET_READ_NS and self.offset_ns:
                offset = self.offset_ns
        self.offset_ns = offset
        self.heard = self.all is not None and self.all.get_subscription_count() > 0
        self.phases_heard = bool(self.phases and self.phases.get_subscription_count())
        w = self.width
        self.legs_heard = [(pub, m, w * k) for k, (pub, m) in enumerate(
            zip(self.legs, self.leg_msgs)) if pub.get_subscription_count()]

    def publish(self, pos, vel, t_ns, extra=None):
        """One tick: positions and velocities of every joint (``array('d')`` rows), stamped
        with the sample's time ``t_ns`` on the tick clock; ``extra``: the robot source's
        row (leg phases and stance flags first)."""
        msg = self.msg
        stamp = msg.header.stamp
        stamp.sec, stamp.nanosec = divmod(t_ns + self.offset_ns, 1_000_000_000)
        msg.position = pos
        msg.velocity = vel
        if self.heard:
            self.all.publish(msg)
        w = self.width
        for pub, leg_msg, i in self.legs_heard:
            leg_msg.header.stamp = stamp
            leg_msg.position = pos[i:i + w]
            leg_msg.velocity = vel[i:i + w]
            pub.publish(leg_msg)
        if self.phases_heard:
            m = self.phase_msg
            m.data = extra[:m.layout.dim[0].stride]
            self.phases.publish(m)

    def destroy(self):
        for pub in [p for p in [self.all, self.phases] if p is not None] + self.legs:
            self.node.destroy_lifecycle_publisher(pub)
        self.legs = []

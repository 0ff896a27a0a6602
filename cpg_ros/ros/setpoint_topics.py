"""The setpoint topics of ``cpg_node``: ``~/joint_setpoints`` and ``~/legs/<leg>``.

One JointState message per topic is made once and refilled each tick (the hot path: no
allocation beyond the message's own arrays). The topics are volatile (a message nobody
hears is lost), so a tick sends only to topics with a subscriber; which ones have one is
looked up by ``refresh`` (the node calls it at a new batch, at most every 25 ms).
"""

from sensor_msgs.msg import JointState


class SetpointTopics:
    """The lifecycle publishers of one node's setpoints, for legs ``leg_names`` whose
    joints are ``joints`` (per leg, in chain order)."""

    def __init__(self, node, leg_names, joints=('hip', 'knee'), per_leg=True):
        self.node = node
        self.width = len(joints)
        names = [f'{leg}_{j}' for leg in leg_names for j in joints]
        self.all = node.create_lifecycle_publisher(JointState, '~/joint_setpoints', 10)
        self.legs = [node.create_lifecycle_publisher(JointState, f'~/legs/{leg}', 10)
                     for leg in leg_names] if per_leg else []
        self.msg = JointState(name=names)
        self.leg_msgs = [JointState(name=names[k * self.width:(k + 1) * self.width])
                         for k in range(len(leg_names))]
        self.heard = False
        self.legs_heard = []      # (publisher, message, first index) of legs with listeners
        self.offset_ns = 0        # node clock minus tick clock

    def refresh(self, offset_ns):
        """Which topics have subscribers now, and the clock offset of the stamps."""
        self.offset_ns = offset_ns
        self.heard = self.all.get_subscription_count() > 0
        w = self.width
        self.legs_heard = [(pub, m, w * k) for k, (pub, m) in enumerate(
            zip(self.legs, self.leg_msgs)) if pub.get_subscription_count()]

    def publish(self, pos, vel, t_ns):
        """One tick: positions and velocities of every joint (``array('d')`` rows), stamped
        with the sample's time ``t_ns`` on the tick clock."""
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

    def destroy(self):
        for pub in [self.all] + self.legs:
            self.node.destroy_lifecycle_publisher(pub)
        self.legs = []

"""cpg_node's ``per_leg_topics`` parameter: false publishes only ``~/joint_setpoints``."""

import pytest
from rclpy.parameter import Parameter

from cpg_ros.ros.cpg_node import CpgNode
from rosharness import JointState, started

pytestmark = pytest.mark.usefixtures('ros')  # conftest: rclpy for this module


@pytest.mark.parametrize('per_leg', [True, False])
def test_per_leg_topics(per_leg):
    node = CpgNode(node_name=f'cpg_node_legs_{int(per_leg)}', parameter_overrides=[
        Parameter('per_leg_topics', value=per_leg)])
    h = started(node)
    try:
        ns = '/' + node.get_name()
        msgs = h.collect(JointState, ns + '/joint_setpoints')
        assert h.spin_until(lambda: len(msgs) > 20)
        topics = {name for name, _ in node.get_topic_names_and_types()
                  if name.startswith(ns + '/legs/')}
        assert len(node.outputs.topics.legs) == (4 if per_leg else 0)
        assert (len(topics) == 4) == per_leg
        assert len(msgs[-1].position) == 8
        assert node.get_parameter('per_leg_topics').value is per_leg
        result = node.set_parameters([Parameter('per_leg_topics', value=not per_leg)])[0]
        assert not result.successful and 'read-only' in result.reason
    finally:
        h.close()


def test_only_topics_with_subscribers_are_sent_and_a_late_subscriber_is_served():
    node = CpgNode(node_name='cpg_node_heard', parameter_overrides=[
        Parameter('rate_hz', value=500.0)])
    h = started(node)
    try:
        ns = '/' + node.get_name()
        allm = h.collect(JointState, ns + '/joint_setpoints')
        assert h.spin_until(lambda: len(allm) > 20)
        topics = node.outputs.topics
        assert topics.legs_heard == []          # no subscriber on ~/legs/*: nothing sent
        fore = h.collect(JointState, ns + '/legs/left_fore')
        assert h.spin_until(lambda: len(fore) > 20, 30.0)
        assert [p for p, _, _ in topics.legs_heard] == [topics.legs[2]]
        m = fore[-1]
        assert list(m.name) == ['left_fore_hip', 'left_fore_knee']
        same = [a for a in allm if a.header.stamp == m.header.stamp]
        assert same and list(same[0].position[4:6]) == list(m.position)
    finally:
        h.close()

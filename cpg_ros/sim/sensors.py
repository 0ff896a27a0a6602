"""The simulated robot's sensors, fed to the feedback as a node feeds it from topics.

``feed(world, feedback, inputs)`` reads the ``World`` now and gives the ``Feedback``
what the node's subscriptions would: ``joints`` (joint_states: positions, velocities,
efforts), ``imu`` (orientation against gravity, angular velocity, specific force),
``odom`` (the trunk's twist in its own frame; the simulator's truth, as a good state
estimator's), ``forces`` (each foot's normal force: foot_contacts). Leaving ``forces``
out makes the feedback read the loads from the efforts.
"""

from cpg_ros.body.feedback.state import INPUTS


def feed(world, feedback, inputs=INPUTS):
    if 'joints' in inputs:
        feedback.joint_states(*world.joint_states())
    if 'imu' in inputs:
        feedback.imu(*world.imu())
    if 'odom' in inputs:
        feedback.odom(*world.base_twist(frame='body'))
    if 'forces' in inputs:
        feedback.foot_forces(world.foot_forces())

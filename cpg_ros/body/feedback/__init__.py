"""Closed-loop locomotion: the body's measurements acting on the CPG's output stage.

``feedback.Feedback`` is what a node (or the simulator) owns beside ``Locomotion``: it
takes the measurements (``state``), and ``Locomotion.run`` lets it act on the legs'
phases (``phase_events``: touch-down and lift-off), the stride (``speed_hold``) and the
feet (``foot_placement``, ``stance_height``, ``posture``); ``gains`` holds its numbers
(defaults, a profile's ``feedback:`` section, node parameters). No ROS.

For a node::

    fb = Feedback(profile)                      # gains: the profile's; enabled=True
    loco = Locomotion(profile, ..., feedback=fb)
    # in the topic callbacks (any rate; ``age``: seconds the values are older than the
    # engine's present, e.g. now - header.stamp plus the lookahead)
    fb.joint_states(position, velocity, effort, age=...)   # the profile's joint order
    fb.imu(orientation_wxyz, angular_velocity, linear_acceleration, age=...)
    fb.odom(twist_linear_body, twist_angular_body, age=...)
    fb.foot_forces(normal_forces_N, age=...)    # cell order; optional
    # per batch: nothing more than today's
    batch = loco.run(dt, n)
    # parameters
    fb.enabled = False                          # today's targets exactly
    fb.set_gains(speed_ki=1.0, ...)             # ValueError names a bad one
    fb.diagnostics()                            # what it sees and does, for /diagnostics

Each input may be missing or stale (older than ``Gains.stale``): its terms are open loop
(the integrals decay, the events stop). ``Locomotion.save``/``restore`` (the lookahead's
rewinding) include the feedback's state.
"""

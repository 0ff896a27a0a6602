"""The robot's body: its profile, leg kinematics, each leg's phase from its cell, foot
paths and joint targets (``locomotion`` ties the chain together). No ROS, no physics."""

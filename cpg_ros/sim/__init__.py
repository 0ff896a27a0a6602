"""Offline physics (MuJoCo, no ROS): a robot model generated from its profile and the loop
engine -> output stage -> joint-space PD -> physics, with locomotion metrics."""

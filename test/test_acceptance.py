"""The physics figures that README.md and BENCHMARKS.md (sections 6 and 7) state, asserted.

The documents' figures come from ``bench/locomotion.py`` (10 s runs from a standing start,
the profile's PD gains); the runs here are shorter (3-6 s, or the documented 24 s switch
sequence) but measure the same way, after the standing start's blend of 3 strides and
one stride more (at 1 stride/s after the blend alone, to keep the runs short), and land
within 2 % of the 10 s figures. Each bound sits within 15 % of the stated figure
(``REL``); every run must not fall and stay within the profile's acceptance limits.

The Go2's figures are those of its model with the realistic joint dynamics (damping 2 N m
s/rad, friction loss 0.2 N m, the profile's since issue 21) and the output stage's joint
compensation (the default), measured by these runs; the documents' older figures were for
damping 0.1 without the compensation (trot 0.551 and 0.680 BL/stride at 1.5 and 2
strides/s, walk 0.501 and 0.609, pace 0.503; yaw rates 0.477 and 0.482 rad/s; backward
-0.296 and -0.222 m/s). The hexapod's and the 40 legs' figures are the documents' (their
profiles' damping 0.1; compensated, the runs land within 5 % of them).
"""

import pytest

from cpg_ros.body.robot_profile import load_profile
from cpg_ros.sim.world import simulate

REL = 0.15
PROFILES = {}


def run(robot, gait, f, seconds, **kwargs):
    if robot not in PROFILES:
        PROFILES[robot] = load_profile(robot)
    r = simulate(PROFILES[robot], gait, f, seconds, kp='profile', kd='profile', **kwargs)
    assert not r.fell and r.accepted, (r.fell_at, r.min_height, r.max_tilt)
    return r


def near(value, stated):
    return abs(value - stated) <= REL * abs(stated)


# README "Measured on the Go2" and BENCHMARKS.md section 6: BL/stride, heading within 3 deg
@pytest.mark.parametrize('gait, f, seconds, warmup, stated', [
    ('trot', 1.5, 4.0, None, 0.717),
    ('trot', 2.0, 3.0, None, 0.747),
    ('walk', 1.0, 5.0, 3.0, 0.598),
    ('walk', 1.5, 4.0, None, 0.597),
    ('pace', 2.0, 3.0, None, 0.599),
])
def test_go2_gait_speeds(gait, f, seconds, warmup, stated):
    r = run('unitree_go2', gait, f, seconds, warmup=warmup)
    assert near(r.bl_per_stride, stated), r.bl_per_stride
    assert abs(r.heading_drift) < 3.0, r.heading_drift


# BENCHMARKS.md section 6, commands: the yaw rate of a turn (rad/s), the speed backward (m/s)
@pytest.mark.parametrize('gait, f, seconds, warmup, cmd, what, stated', [
    ('trot', 2.0, 3.0, None, (0.0, 0.0, 0.5), 'yaw_rate', 0.425),
    ('walk', 1.0, 5.0, 3.0, (0.0, 0.0, 0.5), 'yaw_rate', 0.465),
    ('trot', 2.0, 3.0, None, (-0.2, 0.0, 0.0), 'speed', -0.180),
    ('walk', 1.0, 5.0, 3.0, (-0.2, 0.0, 0.0), 'speed', -0.185),
])
def test_go2_turns_and_walks_backward(gait, f, seconds, warmup, cmd, what, stated):
    r = run('unitree_go2', gait, f, seconds, warmup=warmup, cmd_vel=cmd)
    assert near(getattr(r, what), stated), getattr(r, what)


def test_go2_switch_sequence_without_a_fall():
    # BENCHMARKS.md section 6: trot -> walk -> pace -> trot -> walk -> trot, 4 s each, at 2
    # strides/s: no fall, within the acceptance limits, and each gait's BL/stride (damping
    # 0.1 uncompensated: 0.68, 0.65, 0.51, 0.67, 0.65, 0.68)
    gaits = ['trot', 'walk', 'pace', 'trot', 'walk', 'trot']
    stated = [0.746, 0.561, 0.600, 0.740, 0.560, 0.741]
    r = run('unitree_go2', 'trot', 2.0, 24.0,
            switches=[(g, 4.0 * i) for i, g in enumerate(gaits) if i > 0])
    assert [s.gait for s in r.segments] == gaits
    for s, v in zip(r.segments, stated):
        assert near(s.bl_per_stride, v), (s.gait, s.bl_per_stride)


# BENCHMARKS.md section 7 (README "The robots"): BL/stride at 1, 1.5 and 2 strides/s, the
# heading at the end within 0.3 deg (tripod) and 0.9 deg (metachronal) over 10 s
@pytest.mark.parametrize('gait, f, seconds, stated, heading', [
    ('tripod', 1.0, 6.0, 0.670, 0.3),
    ('tripod', 1.5, 4.0, 0.678, 0.3),
    ('tripod', 2.0, 3.0, 0.685, 0.3),
    ('metachronal', 1.0, 6.0, 0.650, 0.9),
    ('metachronal', 1.5, 4.0, 0.679, 0.9),
    ('metachronal', 2.0, 3.0, 0.706, 0.9),
])
def test_hexapod_tripod_and_metachronal(gait, f, seconds, stated, heading):
    r = run('hexapod', gait, f, seconds)
    assert near(r.bl_per_stride, stated), r.bl_per_stride
    assert abs(r.heading_drift) <= (1.0 + REL) * heading, r.heading_drift


# BENCHMARKS.md section 7: 40 legs, waves 3 and 4 forward at 0.058 m/s at 1 stride/s and
# 0.088 m/s at 1.5
@pytest.mark.parametrize('gait, f, seconds, warmup, stated', [
    ('wave_3', 1.0, 4.0, 3.0, 0.058),
    ('wave_4', 1.5, 4.0, None, 0.088),
])
def test_forty_legs_forward(gait, f, seconds, warmup, stated):
    r = run('millipede_40', gait, f, seconds, warmup=warmup)
    assert near(r.speed, stated), r.speed

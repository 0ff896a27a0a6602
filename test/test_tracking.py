"""Issue 21's acceptance: on the project's Go2 model with its joints' realistic damping (2 N m
s/rad, the profile's default), the trot's measured speed follows the command through the
compensated output stage, and with the online adaptation from a profile told damping 0.5;
the path sent as it is does not. A subset of bench/tracking.py's matrix (3 s runs, measured
after the warm-up as there); each bound sits near the figure the bench measured (in the
comments), every run within issue 21's 15 %.
"""

import pytest

from cpg_ros.body.robot_profile import load_profile
from cpg_ros.sim.world import simulate

GO2 = load_profile('unitree_go2')
NEAR = 0.07          # the bench's worst at damping 2: 0.944 of the command (0.708 at 0.75)
_RUNS = {}


def speed(f, v, damping=2.0, mode='on'):
    """The measured speed of a 3 s trot at ``f`` strides/s commanded ``v`` m/s on the model
    with joint damping ``damping``: ``mode`` off (the path as it is), on (compensated, told
    the model's damping), adapt (told 0.5, adapted online)."""
    key = (f, v, damping, mode)
    if key not in _RUNS:
        told = {'off': None, 'on': damping, 'adapt': 0.5}[mode]
        r = simulate(GO2, 'trot', f, 3.0, cmd_vel=(v, 0.0, 0.0),
                     joint_dynamics=None if damping == 2.0 else {'damping': damping},
                     compensation=mode != 'off',
                     told=None if told is None else {'damping': told},
                     adaptation=mode == 'adapt')
        assert not r.fell, key
        _RUNS[key] = r
    return _RUNS[key].speed


def test_the_go2_model_has_the_realistic_damping_and_is_compensated_by_default():
    r = simulate(GO2, 'trot', 2.0, 3.0, cmd_vel=(0.5, 0.0, 0.0))
    assert r.joint_damping == [2.0] * 12                  # the compensation's, in use
    assert r.speed == pytest.approx(speed(2.0, 0.5), abs=1e-12)


# bench: 0.10, 0.49, 0.71 at 2 strides/s; 0.97 at 3 strides/s, 1 m/s
@pytest.mark.parametrize('f, v', [(2.0, 0.1), (2.0, 0.5), (2.0, 0.75), (3.0, 1.0)])
def test_compensated_the_speed_is_the_command(f, v):
    assert speed(f, v) == pytest.approx(v, rel=NEAR)


def test_compensated_the_speed_grows_with_the_command():
    assert speed(2.0, 0.1) < speed(2.0, 0.5) < speed(2.0, 0.75)


# bench: 0.49 (0.5 m/s at 2 strides/s) and 0.97 (1 m/s at 3 strides/s); the damping in use
# at the end 2.02 .. 2.05 (hip pitch and knee)
@pytest.mark.parametrize('f, v', [(2.0, 0.5), (3.0, 1.0)])
def test_adapted_from_a_damping_told_four_times_too_small(f, v):
    assert speed(f, v, mode='adapt') == pytest.approx(v, rel=NEAR)
    used = _RUNS[(f, v, 2.0, 'adapt')].joint_damping
    assert all(d == pytest.approx(2.0, abs=0.1) for k, d in enumerate(used) if k % 3)


# bench: 0.30 at 0.5 m/s, 0.11 at 0.75 m/s
def test_the_path_as_it_is_walks_slower_the_more_is_asked():
    assert speed(2.0, 0.5, mode='off') < 0.7 * 0.5
    assert speed(2.0, 0.75, mode='off') < 0.5 * speed(2.0, 0.5, mode='off')


# bench: damping 1, 0.71 at 0.75 m/s (2 strides/s); damping 0.5, 0.95 at 1 m/s (3
# strides/s); damping 0.1, 0.48 at 0.5 m/s (2 strides/s)
@pytest.mark.parametrize('f, v, damping', [(2.0, 0.75, 1.0), (3.0, 1.0, 0.5),
                                           (2.0, 0.5, 0.1)])
def test_compensated_at_other_dampings(f, v, damping):
    assert speed(f, v, damping) == pytest.approx(v, rel=NEAR)

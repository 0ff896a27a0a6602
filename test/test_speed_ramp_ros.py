"""Issue 19's acceptance ramp over ROS (``ros_ramp``, as ``bench/gait_speed_ros.py`` runs
it): cpg_sim's Go2 in lockstep with cpg_node (``gait:=auto``, feedback on,
``use_sim_time``), a forward cmd_vel from 0.1 to 1.0 m/s and back over 60 s of simulated
time. The bounds are near what BENCHMARKS.md states for it (Gait by speed, over ROS: five
runs of the tree with the yaw loop's heading kept, two of them with the step gain): no
fall, the rotary gallop, the trot and the rotary gallop again; 86-93 % of the 2 s windows
within 15 % of the command (90-93 % with the step gain; before the heading was kept 69-83
%, and 69 % failed the landing CI run of 17e2195), the worst 0.78 or 1.20; the cost of
transport against the table's cheapest fixed gait +5-9 % at 0.2 m/s, +10-15 % at 0.5
(issue 19's 10 % missed), -4 to -1 % at 1.0; once, before the heading was kept, a stumble
at 0.5 m/s on the way down cost 75 % more there."""

from types import SimpleNamespace

import pytest

from cpg_ros.body.gait_choice import load_cost_table
from ros_ramp import measure, run

pytestmark = pytest.mark.usefixtures('ros')  # conftest: rclpy for this module


@pytest.fixture(scope='module')
def ramp():
    args = SimpleNamespace(low=0.1, top=1.0, seconds=60.0, feedback='on', gait='auto',
                           stride_frequency=2.0, rate=200.0, lead=0.007)
    return measure(args, *run(args)[:6])


def test_over_ros_auto_never_falls_and_changes_gait_once_each_way(ramp):
    assert not ramp.fell, ramp.fell_at
    assert [g for _, g in ramp.gaits_used] == ['rotary_gallop', 'trot', 'rotary_gallop']


def _ratios(ramp):
    return [(w['t'], round(float(w['command']), 2), round(float(w['ratio']), 2))
            for w in ramp.windows]


def test_over_ros_auto_holds_the_speed_in_most_windows(ramp):
    assert ramp.within(0.15) >= 0.8, _ratios(ramp)
    assert ramp.worst_ratio(lo=0.1)['ratio'] >= 0.5, ramp.worst_ratio(lo=0.1)


@pytest.mark.parametrize('speed, share', [(0.2, 1.2), (0.5, 1.3), (1.0, 1.1)])
def test_over_ros_auto_costs_near_the_cheapest_fixed_gait(ramp, speed, share):
    cheapest = load_cost_table('unitree_go2').cheapest(speed)[1]
    up, down = ramp.cot[speed]
    assert up <= share * cheapest and down <= share * cheapest, (ramp.cot, cheapest)

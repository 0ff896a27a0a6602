"""Issue 19's acceptance ramp over ROS (``ros_ramp``, as ``bench/gait_speed_ros.py`` runs
it): cpg_sim's Go2 in lockstep with cpg_node (``gait:=auto``, feedback on,
``use_sim_time``), a forward cmd_vel from 0.1 to 1.0 m/s and back over 60 s of simulated
time. The bounds are near what BENCHMARKS.md states for it (Gait by speed, over ROS: four
runs of the final tree): no fall, the rotary gallop, the trot and the rotary gallop again;
83-97 % of the 2 s windows within 15 % of the command, the worst 0.52-0.85; the cost of
transport against the table's cheapest fixed gait on the way up +3-6 % at 0.2 m/s, +9-10 %
at 0.5, at most +0.4 % at 1.0. On the way down the rotary gallop over ROS stumbles now and
then after the switch back (one run of the four: 0.52 of the command at 0.61 m/s, its cost
+27 % at 0.2 and +29 % at 0.5 m/s; one earlier run +75 % at 0.5), so there the bound is
twice the cheapest. Before the yaw loop kept the heading the ramp held 69-83 % of its
windows (69 % failed the landing CI run of 17e2195, where 70 % was asserted)."""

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
    assert ramp.within(0.15) >= 0.75, _ratios(ramp)
    assert ramp.worst_ratio(lo=0.1)['ratio'] >= 0.45, ramp.worst_ratio(lo=0.1)


@pytest.mark.parametrize('speed, up_share, down_share', [(0.2, 1.15, 2.0), (0.5, 1.2, 2.0),
                                                         (1.0, 1.1, 1.1)])
def test_over_ros_auto_costs_near_the_cheapest_fixed_gait(ramp, speed, up_share, down_share):
    cheapest = load_cost_table('unitree_go2').cheapest(speed)[1]
    up, down = ramp.cot[speed]
    assert up <= up_share * cheapest and down <= down_share * cheapest, (ramp.cot, cheapest)

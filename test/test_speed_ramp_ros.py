"""Issue 19's acceptance ramp over ROS (``ros_ramp``, as ``bench/gait_speed_ros.py`` runs
it): cpg_sim's Go2 in lockstep with cpg_node (``gait:=auto``, feedback on,
``use_sim_time``), a forward cmd_vel from 0.1 to 1.0 m/s and back over 60 s of simulated
time. What it asserts is what every run of this tree did (BENCHMARKS.md, Gait by speed,
over ROS: sixteen bench runs, 2026-12-22): the rotary gallop, the trot and the rotary
gallop again, no fall, 90-100 % of the 2 s windows within 15 % of the command, the slowest
0.5 s after the switch back into the rotary gallop 0.77-0.85 of the command (two of five
runs stumbled there and one fell with the switch begun at once), the cost of transport
(in the fourteen runs whose costs were read) -2 to +10 % over the table's cheapest fixed
gait at 0.2 m/s and +8-14 % at 0.5. One run of the sixteen and a CI run slowed in the trot
at the top (to 0.69 and 0.59 of the command, the cost at 1.0 m/s +23 and +35 %; the
others -5 to -1 %), so the bounds there are loose. A CI run fell at 28.3 s after the
switch up into the trot: one fall in twenty ramps of this code, a real failure of issue
19's "never falls" when it happens."""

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


def _ratios(ramp):
    return [(w['t'], round(float(w['command']), 2), round(float(w['ratio']), 2))
            for w in ramp.windows]


def test_over_ros_auto_changes_gait_once_each_way_and_never_falls(ramp):
    assert [g for _, g in ramp.gaits_used] == ['rotary_gallop', 'trot', 'rotary_gallop']
    assert not ramp.fell, (ramp.fell_at, _ratios(ramp))


def test_over_ros_auto_holds_the_speed(ramp):
    assert len(ramp.windows) >= 28, _ratios(ramp)
    assert ramp.within(0.15) >= 0.85, _ratios(ramp)
    assert min(w['ratio'] for w in ramp.windows) >= 0.5, _ratios(ramp)


def test_over_ros_the_switch_back_begun_at_the_tables_phase_keeps_the_speed(ramp):
    back = ramp.dips[-1]
    assert back['gait'] == 'rotary_gallop' and back['t'] > 30.0, ramp.dips
    assert back['ratio'] >= 0.7, ramp.dips


@pytest.mark.parametrize('speed, share', [(0.2, 1.15), (0.5, 1.2), (1.0, 1.5)])
def test_over_ros_auto_costs_near_the_cheapest_fixed_gait(ramp, speed, share):
    cheapest = load_cost_table('unitree_go2').cheapest(speed)[1]
    up, down = ramp.cot[speed]
    assert up <= share * cheapest and down <= share * cheapest, (ramp.cot, cheapest)

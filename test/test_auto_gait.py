"""gait:=auto without ROS (cpg_ros.body.auto_gait): the switches it asks for, the
stride frequency it takes from a cost table, and the reasons it gives."""

import math

import pytest

from cpg_ros.body.gait_choice import (CostCurve, CostPoint, CostTable, GaitChooser,
                                      leg_length)
from cpg_ros.body.robot_profile import load_profile
from cpg_ros.body.auto_gait import AutoGait, longest_steps

# the Go2's hip height is 0.28 m (its profile's stance): the Froude rule's walk-trot
# speed sqrt(0.35 g h) = 0.980 m/s, trot-gallop sqrt(2.5 g h) = 2.620 m/s
WALK_TROT = math.sqrt(0.35 * 9.81 * 0.28)


def table():
    """Walk cheaper below 0.5 m/s (made at 1.2 strides/s), trot above (2.4 strides/s)."""
    def pts(freq, cots):
        return tuple(CostPoint(v, c, freq, v, '') for v, c in cots)
    return CostTable('t', {
        'walk': CostCurve('walk', pts(1.2, [(0.2, 1.0), (0.4, 1.0), (0.6, 2.0)]), 0.6),
        'trot': CostCurve('trot', pts(2.4, [(0.2, 2.0), (0.4, 1.5), (0.6, 1.0), (1.0, 1.0)]),
                          1.0)})


class Recorder:
    def __init__(self):
        self.requests, self.frequencies, self.gains = [], [], []

    def gain(self, g, step):
        self.gains.append(g)

    def request(self, gait):
        self.requests.append(gait)

    def frequency(self, hz, step):
        self.frequencies.append(hz)


def test_the_froude_rule_on_the_go2_switches_after_a_stride_past_the_margin():
    rec = Recorder()
    chooser = GaitChooser(leg_length=leg_length(load_profile('unitree_go2')),
                          gaits=['walk', 'trot', 'pace', 'transverse_gallop', 'stand'])
    auto = AutoGait(chooser, rec.request, None)
    auto.enable('walk')
    assert rec.requests == [] and auto.gait == 'walk'
    # past the walk-trot speed but within the margin (Fr x 1.1): no switch, ever
    for _ in range(50):
        auto.step(WALK_TROT * 1.02, 0.1, 2.0)
    assert rec.requests == []
    # past it by the margin: after one whole stride (0.5 s at 2 strides/s), not before
    for _ in range(4):
        auto.step(WALK_TROT * 1.1, 0.1, 2.0)
    assert rec.requests == []
    auto.step(WALK_TROT * 1.1, 0.1, 2.0)
    assert rec.requests == ['trot'] and auto.gait == 'trot'
    assert 'Froude number' in auto.why() and 'no cost table' in auto.why()
    assert rec.frequencies == []       # the rule has no stride frequency to give


def test_a_cost_table_sets_the_gait_and_its_stride_frequency():
    rec = Recorder()
    auto = AutoGait(GaitChooser(table(), hold_strides=1.0), rec.request, rec.frequency)
    auto.enable('walk')
    assert rec.frequencies == [1.2]
    for _ in range(10):                # 0.8 m/s: trot costs 1.0, walk beyond its top
        auto.step(0.8, 0.1, 1.2)
    assert rec.requests == ['trot']
    assert rec.frequencies[-1] == 2.4
    assert 'cost of transport' in auto.why() and 'trot 1.00' in auto.why()
    # back to 0.2 m/s: walk 1.0 against trot 2.0
    for _ in range(10):
        auto.step(0.2, 0.1, 2.4)
    assert rec.requests == ['trot', 'walk'] and rec.frequencies[-1] == 1.2


def test_off_it_asks_for_nothing_and_on_it_starts_from_the_running_gait():
    rec = Recorder()
    auto = AutoGait(GaitChooser(table()), rec.request, rec.frequency)
    for _ in range(20):
        auto.step(0.9, 0.1, 2.0)
    assert rec.requests == [] and not auto.on
    auto.enable('pace')                # not a gait it chooses from: it takes its own
    assert rec.requests == ['trot']    # the cheapest at the last speed, 0.9 m/s


def test_without_walk_trot_and_a_gallop_the_rule_cannot_choose():
    assert AutoGait.for_profile(load_profile('hexapod'), ['tripod', 'metachronal',
                                                          'stand']) is None


def test_the_stride_frequency_rises_where_the_step_would_not_fit_the_reach():
    # the table's trot: 2 strides/s up to 0.8 m/s, 2.5 at its top; steps of at most 0.4 m
    pts = (CostPoint(0.5, 1.0, 2.0, 0.5, ''), CostPoint(0.8, 1.0, 2.0, 0.8, ''),
           CostPoint(1.2, 1.0, 2.5, 1.2, ''))
    t = CostTable('t', {'trot': CostCurve('trot', pts, 1.2)})
    rec = Recorder()
    auto = AutoGait(GaitChooser(t), rec.request, rec.frequency, rec.gain,
                    longest_step={'trot': 0.4})
    auto.speed = 0.6
    auto.enable('trot')
    assert rec.frequencies == [2.0]           # 0.3 m a stride fits
    auto.step(0.9, 0.1, 2.0)                  # the table's 2.125; 0.9 / 0.4 = 2.25
    assert rec.frequencies[-1] == pytest.approx(2.25)
    auto.step(1.4, 0.1, 2.25)                 # 3.5 needed: no faster than the table's 2.5
    assert rec.frequencies[-1] == pytest.approx(2.5)
    # without a limit for the gait: the table's
    free = AutoGait(GaitChooser(t), rec.request, rec.frequency, rec.gain, longest_step={})
    free.speed = 0.9
    free.enable('trot')
    assert rec.frequencies[-1] == pytest.approx(2.125)


def test_the_go2s_longest_steps_are_its_output_stages_limits():
    # config/robots/unitree_go2.yaml: reach_x 0.14 m; trot duty 0.7, rotary gallop 0.75;
    # the limit 2 reach_x / duty (leg_output.stride_vectors)
    steps = longest_steps(load_profile('unitree_go2'), ['trot', 'rotary_gallop'])
    assert steps == {'trot': pytest.approx(0.4), 'rotary_gallop': pytest.approx(0.28 / 0.75)}


def test_a_cost_table_draws_the_step_longer_by_its_shortfall_short_of_the_reach():
    # the trot commanded 0.63 m/s made 0.6 (gain 1.05), 1.0 made 1.0; reach 0.8 of 1.0
    pts = (CostPoint(0.6, 1.0, 2.0, 0.63, ''), CostPoint(1.0, 1.0, 2.0, 1.0, ''))
    t = CostTable('t', {'trot': CostCurve('trot', pts, 1.0)}, reach=0.8)
    rec = Recorder()
    auto = AutoGait(GaitChooser(t), rec.request, rec.frequency, rec.gain)
    auto.speed = 0.6
    auto.enable('trot')
    assert rec.gains == [pytest.approx(1.05)]
    auto.step(0.7, 0.1, 2.0)                  # 0.7 m/s: a quarter of the way to 1.0
    assert rec.gains[-1] == pytest.approx(1.0375)
    assert 'step x1.038 at 2.00 strides/s' in auto.why()
    # fading over the last tenth of the reach's speed (0.72 to 0.8 m/s): at 0.76 half of
    # the table's 1.03
    auto.step(0.76, 0.1, 2.0)
    assert rec.gains[-1] == pytest.approx(1.015)
    auto.step(0.85, 0.1, 2.0)                 # beyond the reach (0.8 m/s): as commanded
    assert rec.gains[-1] == 1.0
    auto.step(0.6, 0.1, 2.0)
    auto.disable()                            # off: as commanded again
    assert rec.gains[-2:] == [pytest.approx(1.05), 1.0]


def trotting_with_walk_due_at(phase):
    """AutoGait on the table with switch_phase {walk: phase}, trotting at 0.8 m/s, no hold."""
    t = table()
    t.switch_phase['walk'] = phase
    rec = Recorder()
    auto = AutoGait(GaitChooser(t, hold_strides=0.0), rec.request, rec.frequency)
    auto.speed = 0.8
    auto.enable('trot')
    return auto, rec


def test_a_switch_phase_starts_the_switch_when_cell_1_reaches_it():
    # the table's switch_phase {walk: 0.55}: the chooser takes the walk at once, the
    # request waits for cell 1's phase to pass x.55 (here 3.20 -> 3.55), then goes
    auto, rec = trotting_with_walk_due_at(0.55)
    assert rec.frequencies == [2.4]
    auto.step(0.2, 0.02, 2.4, phase=3.20)           # chosen here, at phase 3.20
    assert auto.gait == 'walk' and rec.requests == []
    assert 'walk from cell 1\'s phase 0.55' in auto.why()
    assert rec.frequencies[-1] == 2.4               # the trot plays on at its frequency
    for phase in (3.30, 3.40, 3.54):
        auto.step(0.2, 0.02, 2.4, phase=phase)
    assert rec.requests == []
    auto.step(0.2, 0.02, 2.4, phase=3.56)
    assert rec.requests == ['walk'] and rec.frequencies[-1] == 1.2
    # into the trot (no switch_phase): at once, whatever the phase
    auto.step(0.8, 0.02, 1.2, phase=3.60)
    assert rec.requests == ['walk', 'trot']


def test_a_switch_due_at_a_phase_is_dropped_if_the_choice_goes_back():
    auto, rec = trotting_with_walk_due_at(0.9)
    auto.step(0.2, 0.02, 2.4, phase=0.1)            # the walk, due at 0.9
    auto.step(0.8, 0.02, 2.4, phase=0.2)            # the trot again, before it
    for phase in (0.5, 0.95, 1.95):
        auto.step(0.8, 0.02, 2.4, phase=phase)
    assert rec.requests == [] and auto.gait == 'trot'
    # without a phase (a caller that has none) the switch goes at once
    auto.step(0.2, 0.02, 2.4)
    assert rec.requests == ['walk']

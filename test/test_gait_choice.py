"""Gait choice by speed (cpg_ros.body.gait_choice): the cheapest gait of a cost table with
hysteresis, and the Froude-number fallback, against expectations worked out by hand."""

import math

import numpy as np
import pytest

from cpg_ros.body.gait_choice import (CostCurve, CostPoint, CostTable, CostTableError,
                                      STEP_GAIN, GaitChooser, froude, leg_length,
                                      load_cost_table, parse_cost_table)
from cpg_ros.body.robot_profile import load_profile


def u_curve(gait, best_speed, best_cot, top, width=0.4):
    """A Hoyt & Taylor U: cot = best (1 + ((v - v*) / width)^2), points every 0.05 m/s."""
    speeds = np.arange(0.05, top + 1e-9, 0.05)
    pts = tuple(CostPoint(float(v), best_cot * (1 + ((v - best_speed) / width) ** 2), 1.0,
                          float(v), '') for v in speeds)
    return CostCurve(gait, pts, float(top))


# walk cheapest to 0.7 m/s, trot to 1.6 m/s, the gallop above (crossings solved below)
TABLE = CostTable('synthetic', {'walk': u_curve('walk', 0.4, 1.0, 1.2),
                                'trot': u_curve('trot', 1.1, 1.1, 2.2),
                                'transverse_gallop': u_curve('transverse_gallop', 2.0, 1.2,
                                                             3.0)})


def crossing(a, b, lo, hi):
    """Where the gaits a and b of TABLE cost the same, by bisection on the curves' own
    formula (not the table's interpolation)."""
    f = {'walk': (0.4, 1.0), 'trot': (1.1, 1.1), 'transverse_gallop': (2.0, 1.2)}

    def cot(g, v):
        s, c = f[g]
        return c * (1 + ((v - s) / 0.4) ** 2)
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if (cot(a, mid) - cot(b, mid)) * (cot(a, lo) - cot(b, lo)) > 0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def test_the_choice_follows_the_minimum():
    """Held at each speed for a few strides, the chooser ends on the cheapest gait, except
    within the margin of a crossing, where it keeps the gait it had."""
    walk_trot = crossing('walk', 'trot', 0.5, 1.0)
    trot_gallop = crossing('trot', 'transverse_gallop', 1.2, 2.0)
    for v in np.arange(0.1, 2.9, 0.05):
        ch = GaitChooser(TABLE, start='walk' if v < 1.5 else 'transverse_gallop')
        for _ in range(5):
            ch.update(v, 0.5)
        costs = {g: TABLE.cost(g, v) for g in TABLE.gaits()}
        cheapest = min(costs, key=costs.get)
        if costs[ch.current] > 1.1 * costs[cheapest]:
            pytest.fail(f'{v:.2f} m/s: kept {ch.current}, {cheapest} is cheaper by more '
                        'than the margin')
        if abs(v - walk_trot) > 0.1 and abs(v - trot_gallop) > 0.1:
            assert ch.current == cheapest, v


def test_a_gait_is_kept_until_the_other_is_cheaper_for_a_whole_stride():
    ch = GaitChooser(TABLE, start='walk')
    ch.update(1.3, 0.6)              # trot is far cheaper, but not for a stride yet
    assert ch.current == 'walk'
    ch.update(0.3, 0.1)              # back where walking is best: the count restarts
    ch.update(1.3, 0.6)
    assert ch.current == 'walk'
    ch.update(1.3, 0.5)              # 1.1 strides in a row
    assert ch.current == 'trot' and ch.changes == 1


def test_hysteresis_prevents_chattering_on_a_noisy_ramp():
    """Up from 0.1 to 2.8 m/s and down again over 200 strides, with +-0.1 m/s noise: one
    change per crossing each way, four in all."""
    rng = np.random.default_rng(0)
    ramp = np.concatenate([np.linspace(0.1, 2.8, 2000), np.linspace(2.8, 0.1, 2000)])
    noisy = ramp + rng.uniform(-0.1, 0.1, ramp.size)
    ch = GaitChooser(TABLE)
    seen = [ch.current]
    for v in noisy:
        g = ch.update(v, 0.05)
        if g != seen[-1]:
            seen.append(g)
    assert seen == ['walk', 'trot', 'transverse_gallop', 'trot', 'walk']
    assert ch.changes == 4
    # without the margin and the hold the same ramp chatters
    raw = GaitChooser(TABLE, margin=0.0, hold_strides=0.0)
    for v in noisy:
        raw.update(v, 0.05)
    assert raw.changes > 10


def test_froude_thresholds_at_the_go2s_leg_length():
    """The Go2's hip height is its stance body height, 0.28 m: walk-trot at Fr 0.35 is
    sqrt(0.35 * 9.81 * 0.28) = 0.9805 m/s, trot-gallop at Fr 2.5 is 2.6205 m/s."""
    h = leg_length(load_profile('unitree_go2'))
    assert h == 0.28
    assert froude(0.9805, h) == pytest.approx(0.35, abs=1e-4)
    ch = GaitChooser(leg_length=h)
    assert [ch.preferred(v) for v in (0.97, 0.99, 2.61, 2.63)] == [
        'walk', 'trot', 'trot', 'transverse_gallop']
    # with hysteresis: up past 0.9805 * sqrt(1.1) = 1.0284 m/s, down below 0.9805 /
    # sqrt(1.1) = 0.9349 m/s
    ch = GaitChooser(leg_length=h, start='walk')
    for v in (1.0, 1.02):
        ch.update(v, 2.0)
        assert ch.current == 'walk'
    ch.update(1.04, 2.0)
    assert ch.current == 'trot'
    ch.update(0.95, 2.0)
    assert ch.current == 'trot'
    ch.update(0.93, 2.0)
    assert ch.current == 'walk'
    ch.update(2.8, 1.0)
    assert ch.current == 'transverse_gallop'


def test_froude_rule_takes_the_gallop_the_library_has():
    ch = GaitChooser(leg_length=0.28, gaits=['walk', 'trot', 'bound', 'pace'])
    assert ch.preferred(3.0) == 'bound'
    with pytest.raises(ValueError):
        GaitChooser(leg_length=0.28, gaits=['walk', 'pace'])


def test_a_gait_beyond_its_top_speed_is_left():
    ch = GaitChooser(TABLE, start='walk')
    assert TABLE.cost('walk', 1.25) == math.inf
    ch.update(1.25, 1.0)
    assert ch.current == 'trot'


def test_cost_table_file_round_trip_and_errors(tmp_path):
    doc = {'robot': 'r', 'source': 'cmd', 'gaits': {'trot': {'top_speed': 0.5, 'points': [
        {'speed': 0.4, 'cot': 2.0, 'stride_frequency': 1.5, 'command': 0.4, 'source': 'a'},
        {'speed': 0.2, 'cot': 3.0, 'stride_frequency': 1.0, 'command': 0.2, 'source': 'b'}]}}}
    t = parse_cost_table(doc)
    assert [p.speed for p in t.curves['trot'].points] == [0.2, 0.4]
    assert t.cost('trot', 0.3) == pytest.approx(2.5)
    assert t.cost('trot', 0.1) == 3.0 and t.cost('trot', 0.6) == math.inf
    assert t.curves['trot'].nearest(0.35).source == 'a'
    doc['gaits']['trot']['points'][0]['cot'] = 'x'
    with pytest.raises(CostTableError, match='cot'):
        parse_cost_table(doc, 'f.yaml')
    assert load_cost_table(tmp_path / 'none.yaml') is None


def test_the_tables_margin_is_the_choosers_hysteresis(tmp_path):
    def curve(cot, f):
        return {'top_speed': 1.0, 'points': [{'speed': 0.5, 'cot': cot, 'stride_frequency': f,
                                              'command': 0.5}]}
    doc = {'robot': 'r', 'margin': 0.2, 'gaits': {'walk': curve(1.0, 1), 'trot': curve(0.85, 2)}}
    table = parse_cost_table(doc)
    ch = GaitChooser(table, start='walk')
    assert ch.margin == 0.2
    for _ in range(10):       # trot 15 % cheaper: within the table's margin, walk stays
        ch.update(0.5, 0.5)
    assert ch.current == 'walk'
    assert GaitChooser(table, start='walk', margin=0.1).update(0.5, 2.0) == 'trot'
    with pytest.raises(CostTableError, match='margin must be in'):
        parse_cost_table(dict(doc, margin=1.5))


def _flat(gait, cots, top=1.0):
    """A curve through (0.1, cots[0]), (0.2, cots[1]), ... m/s."""
    return {'top_speed': top, 'points': [
        {'speed': round(0.1 * (k + 1), 3), 'cot': c, 'stride_frequency': 1.0,
         'command': round(0.1 * (k + 1), 3)} for k, c in enumerate(cots)]}


def test_the_tables_cover_keeps_the_fewest_gaits_near_the_cheapest():
    """Two gaits whose costs zigzag about each other within 5 % and a third 20 % dearer
    throughout but the cheapest above 0.75 m/s: with cover 0.1 the chooser uses the one
    of the two pair gaits that stays within 10 % everywhere, and the third only where it
    alone is: one change up the ramp; without the cover it changes at every zigzag."""
    a = [1.00, 1.04, 1.00, 1.04, 1.00, 1.04, 1.00, 1.50, 1.50, 1.50]
    b = [1.04, 1.00, 1.04, 1.00, 1.04, 1.00, 1.04, 1.50, 1.50, 1.50]
    c = [1.20, 1.20, 1.20, 1.20, 1.20, 1.20, 1.20, 1.00, 1.00, 1.00]
    doc = {'robot': 'r', 'cover': 0.1,
           'gaits': {'walk': _flat('walk', a), 'trot': _flat('trot', b),
                     'bound': _flat('bound', c)}}
    table = parse_cost_table(doc)
    assert table.cover == 0.1
    kept = GaitChooser(table, margin=0.0, hold_strides=0.0).gaits
    assert len(kept) == 2 and 'bound' in kept and kept != ['walk', 'trot']

    def changes(chooser):
        seen = [chooser.update(v, 1.0) for v in np.arange(0.1, 1.0, 0.01)]
        return sum(x != y for x, y in zip(seen, seen[1:]))
    assert changes(GaitChooser(table, margin=0.0, hold_strides=0.0)) == 1
    assert changes(GaitChooser(parse_cost_table(dict(doc, cover=None)), margin=0.0,
                               hold_strides=0.0)) >= 6
    with pytest.raises(CostTableError, match='cover must be in'):
        parse_cost_table(dict(doc, cover=-0.1))


def _points(gait, top, rows):
    """A curve of (speed, cot, stride_frequency) rows."""
    return {'top_speed': top, 'points': [
        {'speed': v, 'cot': c, 'stride_frequency': f, 'command': v} for v, c, f in rows]}


def test_the_tables_reach_leaves_a_gait_before_its_top_speed():
    """The gallop is 30 % cheaper than the trot up to its top speed of 1.0 m/s, more than the
    margin of 0.2: without a reach the chooser keeps it to 1.0. With reach 0.8 the trot takes
    over once the command passes 0.8 m/s, after the hold, without the margin; below 0.8
    the gallop is preferred again."""
    gallop = _points('gallop', 1.0, [(0.2, 1.0, 1.0), (0.6, 1.0, 2.0), (1.0, 1.0, 2.5)])
    trot = _points('trot', 1.2, [(0.2, 1.3, 1.0), (0.6, 1.3, 2.0), (1.2, 1.3, 2.0)])
    doc = {'robot': 'r', 'margin': 0.2, 'gaits': {'gallop': gallop, 'trot': trot}}
    plain = GaitChooser(parse_cost_table(doc), start='gallop')
    assert plain.update(0.95, 2.0) == 'gallop'
    ch = GaitChooser(parse_cost_table(dict(doc, reach=0.8)), start='gallop')
    assert ch.update(0.79, 2.0) == 'gallop'
    assert ch.update(0.85, 0.5) == 'gallop'          # the hold: one whole stride
    assert ch.update(0.85, 0.6) == 'trot'
    assert ch.preferred(0.7) == 'gallop'
    # both past their reach (trot's 0.96): the cheapest that goes that fast
    assert GaitChooser(parse_cost_table(dict(doc, reach=0.8))).preferred(0.99) == 'gallop'
    # past the gallop's top speed, the trot past its reach too: the trot, by the margin
    # (the gallop's cost is infinite there)
    assert GaitChooser(parse_cost_table(dict(doc, reach=0.8)), start='gallop').update(
        1.1, 2.0) == 'trot'
    for bad in (0.0, 1.5, 'x'):
        with pytest.raises(CostTableError, match='reach'):
            parse_cost_table(dict(doc, reach=bad))


def test_a_gaits_usable_range_is_its_points_within_reach():
    """Points (0.2 m/s, 1 Hz), (0.45, 1.5), (0.8, 2) and top 0.9: within reach 0.8 (0.72
    m/s) the first two, so stride frequencies 1-1.5 Hz and steps 0.2-0.3 m."""
    doc = {'robot': 'r', 'gaits': {'trot': _points('trot', 0.9, [
        (0.2, 1.0, 1.0), (0.45, 1.0, 1.5), (0.8, 1.0, 2.0)])}}
    u = parse_cost_table(doc).curves['trot'].usable(0.8)
    assert u['speed'] == pytest.approx((0.2, 0.72))
    assert u['stride_frequency'] == (1.0, 1.5)
    assert u['step'] == pytest.approx((0.2, 0.3))
    assert parse_cost_table(doc).curves['trot'].usable()['stride_frequency'] == (1.0, 2.0)


def test_the_step_gain_is_the_tables_command_over_its_speed():
    # points commanded 0.2, 0.416, 0.612 that made 0.2, 0.4, 0.6 m/s: gains 1, 1.04, 1.02
    made = [(0.2, 0.2), (0.416, 0.4), (0.612, 0.6)]
    pts = tuple(CostPoint(v, 1.0, 2.0, c, '') for c, v in made)
    curve = CostCurve('trot', pts, 0.6)
    assert curve.step_gain(0.1) == pytest.approx(1.0)       # below: the first point's
    assert curve.step_gain(0.3) == pytest.approx(1.02)      # halfway between 1 and 1.04
    assert curve.step_gain(0.5) == pytest.approx(1.03)
    assert curve.step_gain(0.9) == pytest.approx(1.02)      # beyond: the last point's
    # bounded by STEP_GAIN: a point that made half its command, one that made twice it
    slow = CostCurve('trot', (CostPoint(0.2, 1.0, 2.0, 0.4, ''),), 0.2)
    fast = CostCurve('trot', (CostPoint(0.4, 1.0, 2.0, 0.2, ''),), 0.4)
    assert slow.step_gain(0.2) == STEP_GAIN[1] and fast.step_gain(0.4) == STEP_GAIN[0]
    assert STEP_GAIN[0] < 1.0 < STEP_GAIN[1]


def test_the_stride_frequency_is_interpolated_between_the_points():
    pts = tuple(CostPoint(v, 1.0, f, v, '') for v, f in [(0.2, 1.0), (0.4, 2.0), (0.6, 2.5)])
    curve = CostCurve('trot', pts, 0.6)
    assert curve.stride_frequency(0.1) == 1.0            # below the first point: its own
    assert curve.stride_frequency(0.25) == pytest.approx(1.25)
    assert curve.stride_frequency(0.5) == pytest.approx(2.25)
    assert curve.stride_frequency(0.8) == 2.5
    assert CostCurve('trot', (), 0.0).stride_frequency(0.3) is None


def test_the_tables_switch_phase_names_its_gaits_and_phases_in_a_cycle():
    gallop = _points('gallop', 1.0, [(0.2, 1.0, 1.0)])
    trot = _points('trot', 1.2, [(0.2, 1.3, 1.0)])
    doc = {'robot': 'r', 'gaits': {'gallop': gallop, 'trot': trot}}
    assert parse_cost_table(doc).switch_phase == {}
    assert parse_cost_table(dict(doc, switch_phase={'gallop': 0.55})).switch_phase == {
        'gallop': 0.55}
    for bad, why in (({'walk': 0.5}, "'walk' is not a gait of the table"),
                     ({'gallop': 1.0}, r'must be in \[0, 1\), got 1.0'),
                     ({'gallop': 'x'}, 'finite number'), ([0.5], 'must map gaits')):
        with pytest.raises(CostTableError, match=why):
            parse_cost_table(dict(doc, switch_phase=bad), 'f.yaml')

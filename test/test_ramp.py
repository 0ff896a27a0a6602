"""The ramp every blend of the engine is made of: ends, shapes, retargeting, rewinding."""

import numpy as np
import pytest

from cpg_ros.rhythm.ramp import Ramp, smoothstep, smoothstep_slope


def test_smoothstep_and_its_slope_by_hand():
    s = np.array([-1.0, 0.0, 0.25, 0.5, 1.0, 2.0])
    assert np.allclose(smoothstep(s), [0.0, 0.0, 0.15625, 0.5, 1.0, 1.0], rtol=0, atol=1e-15)
    assert smoothstep(0.25) == pytest.approx(0.15625) and smoothstep(3.0) == 1.0
    assert np.allclose(smoothstep_slope(s), [0.0, 0.0, 1.125, 1.5, 0.0, 0.0], rtol=0,
                       atol=1e-15)


def test_a_linear_ramp_over_its_length_and_beyond():
    r = Ramp(1.0, 3.0, 4.0)                   # 2 up over 4 units
    p = np.array([-1.0, 0.0, 1.0, 2.0, 4.0, 9.0])
    assert np.allclose(r.value_at(p), [1.0, 1.0, 1.5, 2.0, 3.0, 3.0], rtol=0, atol=1e-15)
    assert np.allclose(r.rate_at(p), [0.0, 0.5, 0.5, 0.5, 0.0, 0.0], rtol=0, atol=1e-15)
    assert r.value == 1.0 and not r.done and r.remaining == 4.0
    r.advance(1.0)
    assert r.value == pytest.approx(1.5) and r.rate_at(r.progress) == pytest.approx(0.5)
    r.advance(10.0)                           # stops at the end
    assert r.progress == 4.0 and r.done and r.remaining == 0.0 and r.value == 3.0


def test_a_smooth_ramp_of_a_vector_for_a_batch():
    start, end = np.array([0.0, 10.0]), np.array([4.0, 6.0])
    r = Ramp(start, end, 2.0, smooth=True)
    v = r.value_at(np.array([0.0, 0.5, 1.0, 2.0]))
    assert v.shape == (4, 2)
    assert np.allclose(v, [[0.0, 10.0], [0.625, 9.375], [2.0, 8.0], [4.0, 6.0]], rtol=0,
                       atol=1e-14)
    # d value / d progress at mid-ramp: 1.5 x (end - start) / length; none at the ends
    assert np.allclose(r.rate_at(np.array([0.0, 1.0, 2.0])),
                       [[0.0, 0.0], [3.0, -3.0], [0.0, 0.0]], rtol=0, atol=1e-14)


def test_retarget_moves_on_from_the_present_value():
    r = Ramp(0.0, 1.0, 2.0)
    r.advance(0.5)                            # at 0.25
    r.retarget(2.0, 1.0)
    assert r.value == pytest.approx(0.25) and r.progress == 0.0 and r.length == 1.0
    assert r.rate_at(0.0) == pytest.approx(1.75)
    r.advance(1.0)
    assert r.done and r.value == 2.0
    r.retarget(5.0)                           # the length as it was
    r.advance(0.5)
    assert r.value == pytest.approx(3.5)
    r.retarget(-1.0, start=0.0)               # a start of the caller's
    assert r.value == 0.0


def test_held_ramp_and_a_weight_for_the_callers_own_ends():
    r = Ramp.held(None, 3.0)
    assert r.done and r.start is None and r.end is None and r.weight == 1.0
    r = Ramp(None, (1.0, 0.0, 0.0), 3.0)
    assert r.weight == 0.0
    r.advance(1.5)
    assert r.weight == pytest.approx(0.5)
    assert np.allclose(r.weight_at(np.array([-1.0, 3.0, 6.0])), [0.0, 1.0, 1.0])


def test_save_and_restore_give_the_ramp_back_as_it_was():
    r = Ramp(np.zeros(3), np.ones(3), 1.0)
    r.advance(0.25)
    saved = r.save()
    assert isinstance(saved, tuple)
    r.retarget(np.full(3, 7.0), 5.0)
    r.advance(2.0)
    r.restore(saved)
    assert r.progress == 0.25 and r.length == 1.0
    assert np.allclose(r.value, 0.25)
    r.start[:] = 9.0                          # the saved tuple holds its own arrays
    r.restore(saved)
    assert np.allclose(r.value, 0.25)


def test_steps_that_add_up_to_the_length_end_the_ramp():
    """Ten steps of 0.1 add up to 0.9999999999999999 in floating point: the ramp is over
    after the tenth all the same (its value the end, its rate 0), one step at a time or as a
    batch of progresses."""
    one = Ramp(0.0, 2.0, 1.0)
    for _ in range(9):
        one.advance(0.1)
    assert not one.done and one.rate_at(one.progress) == 2.0
    one.advance(0.1)
    assert one.done and one.value == 2.0 and one.rate_at(one.progress) == 0.0
    progress = np.add.accumulate(np.full(10, 0.1))
    assert progress[-1] < 1.0
    assert np.array_equal(Ramp(0.0, 2.0, 1.0).rate_at(progress), [2.0] * 9 + [0.0])

"""The duty governor (cpg_ros.body.duty_governor) and the output stage's blended duty limit
(LegOutput.set_duty_limit)."""

import numpy as np
import pytest

from cpg_ros.body import duty_governor
from cpg_ros.body.joint_follow import smooth_sign
from cpg_ros.body.leg_dynamics import StanceLoad, inertial_torque, leg_inertia
from cpg_ros.body.leg_output import LegOutput
from cpg_ros.body.locomotion import Locomotion
from cpg_ros.body.robot_profile import load_profile

GO2 = load_profile('unitree_go2')
TORQUE = GO2.controller.torque


def run_lag(f, v, damping, duty):
    """The lag of a trot drawn with ``duty`` from a run of the whole chain in time (the
    network, the leg phases, the path without the rolling foot), as the governor defines it:
    the torque beyond 0.9 of the limit over a stride, over damping + kd."""
    loco = Locomotion(GO2, 'trot', f, start='gait', compensation=False)
    loco.output.switch('stand', window=1e-9)
    loco.output.set_duty_limit(duty)
    loco.output.switch('trot', window=1e-9)
    loco.set_command(v, 0.0, 0.0, ramp=False)
    dt = 0.002
    loco.run(dt, 100)
    t = loco.run(dt, int(round(1.0 / f / dt))).targets
    acc = np.gradient(t.qd, dt, axis=0)
    tau = (inertial_torque(leg_inertia(GO2.body, t.q, 0.01), acc) + damping * t.qd
           + 0.2 * smooth_sign(t.qd, 0.5) + StanceLoad(GO2.body)(t.q, t.stance))
    over = np.maximum(np.abs(tau) - 0.9 * TORQUE, 0.0)
    return float(np.max(np.sum(over, axis=0) * dt / (damping + 2.0)))


def governed(f, v, damping):
    loco = Locomotion(GO2, 'trot', f, start='gait', joint_dynamics={'damping': damping})
    loco.set_command(v, 0.0, 0.0, ramp=False)
    return loco


@pytest.mark.parametrize('f, v', [(2.0, 0.5), (2.0, 0.75), (3.0, 1.0)])
def test_the_tables_lag_is_the_lag_of_the_path_in_time(f, v):
    """The table keeps a stride's path in its phase and scales it by the stride frequency:
    the lag it gives equals the lag of the path run in time."""
    loco = governed(f, v, 2.0)
    _, table = loco.governor._table('trot')
    comp = loco.follow.comp
    lags = table.lags(v / f, f, comp.damping, comp.kd, 0.9 * TORQUE, comp.friction,
                      comp.friction_width)
    for duty, lag in zip(table.duties, lags):
        want = run_lag(f, v, 2.0, duty)
        assert lag == pytest.approx(want, rel=0.1, abs=0.004), duty


def test_the_stance_shortens_only_when_the_joints_cannot_swing():
    trot = GO2.shaping.gait_shape('trot').duty
    assert governed(2.0, 0.5, 0.1).governor.duty('trot') == trot     # damping 0.1: easy
    assert governed(2.0, 0.25, 2.0).governor.duty('trot') == trot
    d = governed(2.0, 0.75, 2.0).governor.duty('trot')
    assert duty_governor.LOWEST <= d < trot
    assert run_lag(2.0, 0.75, 2.0, d) <= 1.1 * duty_governor.MAX_LAG    # what it chose
    assert run_lag(2.0, 0.75, 2.0, d + duty_governor.STEP) > duty_governor.MAX_LAG
    # the faster the stride or the more damping, the shorter the stance; never below the floor
    assert governed(3.0, 1.0, 2.0).governor.duty('trot') <= d
    assert governed(3.0, 1.0, 10.0).governor.duty('trot') == duty_governor.LOWEST


def test_the_governor_sets_the_output_stages_limit_and_lifts_it():
    loco = governed(2.0, 0.75, 2.0)
    loco.run(0.002, 12)
    limit = loco.output.duty_limit
    assert limit is not None and limit < 0.7
    loco.set_command(0.2, 0.0, 0.0)
    loco.run(0.002, 12)
    assert loco.output.duty_limit is None                  # the gait's own duty again


def test_choices_never_draw_a_table_once_prepared():
    """The node prepares the tables at configure; a command, stride frequency or damping
    change is then a lookup. A shaping override draws the tables again, when it is set."""
    loco = governed(2.0, 0.5, 2.0)
    loco.prepare()
    drawn = len(loco.governor.tables)
    assert drawn == len([g for g in loco.cycles])
    for v, f, b in ((0.75, 2.0, 2.0), (1.0, 3.0, 1.0), (-0.3, 1.5, 0.4)):
        loco.set_command(v, 0.0, 0.0)
        loco.set_stride_frequency(f)
        loco.set_joint_damping(b)
        loco.run(0.002, 12)
        loco.switch('walk')
        loco.run(0.002, 12)
    assert len(loco.governor.tables) == drawn
    loco.set_overrides(swing_height=0.06)
    assert len(loco.governor.tables) == 2 * drawn
    loco.run(0.002, 12)
    assert len(loco.governor.tables) == 2 * drawn


def test_duty_limit_blends_over_a_stride_without_a_jump():
    f, dt = 2.0, 0.002
    out = LegOutput(GO2, 'trot', f)
    out.set_command(0.6, 0.0, 0.0, ramp=False)
    phase = lambda k: (np.arange(k, k + 50)[:, None] * dt * f  # noqa: E731
                       + np.array([0.0, 0.5, 0.5, 0.0]))
    rate = np.full((50, 4), f)
    a = out.run(phase(0), rate, dt)
    assert out.set_duty_limit(0.55) and not out.set_duty_limit(0.55)
    b = [out.run(phase(50 * (i + 1)), rate, dt) for i in range(12)]
    q = np.concatenate([a.q] + [t.q for t in b])
    assert np.max(np.abs(np.diff(q, axis=0))) < 0.05            # no jump at the change
    last_stride = np.concatenate([t.stance for t in b[-5:]])       # after the blend
    assert np.mean(last_stride) == pytest.approx(0.55, abs=0.01)
    assert out.current_shape()[0] == pytest.approx(0.55)
    # the limit caps every gait; the walk (0.8) is drawn at 0.55 too, the stand keeps it
    out.switch('walk', window=1e-9)
    assert out.current_shape()[0] == pytest.approx(0.55)
    saved = out.save()
    out.set_duty_limit(None)
    out.restore(saved)
    assert out.duty_limit == 0.55
    out.set_duty_limit(None)
    out.run(phase(0), rate, dt)
    out.run(phase(0), rate, 1.0)                                  # past the blend
    assert out.current_shape()[0] == pytest.approx(0.8)
    with pytest.raises(ValueError, match='duty limit must be in 0.05..0.95'):
        out.set_duty_limit(1.2)

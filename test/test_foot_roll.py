"""The rolling foot (cpg_ros.body.foot_roll, LegOutput(foot_roll=True)): the stance foot's
sphere centre moves by the arc it rolls, checked by forward kinematics; positions and
velocities stay continuous; the correction is stateless."""

import numpy as np
import pytest

from cpg_ros.body.leg_output import LegOutput
from cpg_ros.body.robot_profile import load_profile

GO2 = load_profile('unitree_go2')
F, DT = 2.0, 0.001
OFFSETS = np.array([0.0, 0.5, 0.5, 0.0])         # a trot's legs


def draw(roll, n=1000, vx=0.6, gait='trot'):
    out = LegOutput(GO2, gait, F, foot_roll=roll)
    out.set_command(vx, 0.0, 0.0, ramp=False)
    phase = np.arange(1, n + 1)[:, None] * DT * F + OFFSETS
    return out.run(phase, np.full_like(phase, F), DT), phase


def test_the_stance_foot_moves_by_the_rolled_arc():
    plain, phase = draw(False)
    rolled, _ = draw(True)
    body = GO2.body
    kin = body.kinematics()
    qk = body.to_kinematic(plain.q)
    pitch = qk[..., 1] + qk[..., 2]                 # the calf's, about the body's y axis
    moved = kin.fk(body.to_kinematic(rolled.q)) - kin.fk(qk)
    duty = GO2.shaping.gait_shape('trot').duty
    checked = 0
    for leg in range(4):
        psi = np.mod(phase[:, leg], 1.0)
        starts = np.flatnonzero((psi[1:] < duty) & (psi[:-1] >= duty)) + 1   # touch-downs
        for a in starts:
            b = a
            while b + 1 < len(psi) and psi[b + 1] < duty and psi[b + 1] > psi[b]:
                b += 1
            # the touch-down sample is DT after the touch-down: its pitch is phi_td's to
            # within phi' DT
            want = GO2.body.foot_radius * (pitch[a:b + 1, leg] - pitch[a, leg])
            np.testing.assert_allclose(moved[a:b + 1, leg, 0], want, atol=2e-4)
            np.testing.assert_allclose(moved[a:b + 1, leg, 1:], 0.0, atol=1e-9)
            checked += b - a + 1
    assert checked > 1000
    assert np.max(np.abs(moved[..., 0])) > 5e-3          # millimetres: the Go2's 22 mm feet


def test_positions_and_velocities_stay_continuous():
    rolled, _ = draw(True, n=2000)
    q, qd = rolled.q, rolled.qd
    num = (q[2:] - q[:-2]) / (2 * DT)
    np.testing.assert_allclose(num, qd[1:-1], atol=0.02 * np.abs(qd).max())
    dv = np.abs(np.diff(qd, axis=0))
    plain, _ = draw(False, n=2000)
    # no velocity step at lift-off or touch-down beyond the path's own
    assert dv.max() < 1.1 * np.abs(np.diff(plain.qd, axis=0)).max()


def test_standing_rolls_nothing_and_a_batch_is_drawn_as_samples():
    out = LegOutput(GO2, 'stand', F, foot_roll=True)
    phase = np.random.default_rng(0).uniform(0, 3, (50, 4))
    t = out.run(phase, np.full_like(phase, F), DT)
    np.testing.assert_allclose(t.q, np.broadcast_to(GO2.body.stance_pose(), t.q.shape),
                               atol=1e-9)
    whole, phase = draw(True, n=40)
    out = LegOutput(GO2, 'trot', F, foot_roll=True)
    out.set_command(0.6, 0.0, 0.0, ramp=False)
    one = np.concatenate([out.run(phase[k:k + 1], np.full((1, 4), F), DT).q
                          for k in range(40)])
    np.testing.assert_allclose(one, whole.q, atol=1e-12)


@pytest.mark.parametrize('roll', [False, True])
def test_an_insect_leg_is_drawn_without_it(roll):
    hexapod = load_profile('hexapod')
    out = LegOutput(hexapod, 'tripod', F, foot_roll=roll)
    assert not out.foot_roll

"""Leg kinematics: closed-form IK against FK, hand-computed poses, clamping, Jacobians."""

import math

import numpy as np
import pytest

from cpg_ros.body.kinematics import InsectLeg, MammalLeg
from cpg_ros.body.robot_profile import load_profile

L = 0.213
GO2 = load_profile('unitree_go2')


def go2_leg():
    return GO2.body.kinematics()


def hexapod_leg():
    mount = np.array([[0.1, 0.05, 0.0], [0.1, -0.05, 0.0], [0.0, 0.07, 0.0]])
    return InsectLeg(mount, [0.6, -0.6, 1.5707963], 0.04, 0.08, 0.12, knee=-1,
                     knee_range=(0.05, 2.8))


def random_joints(rng, n, lo, hi):
    return rng.uniform(lo, hi, size=(n,) + np.shape(lo))


def test_mammal_fk_ik_round_trip_over_the_workspace():
    leg = go2_leg()
    rng = np.random.default_rng(1)
    lo = np.array(GO2.body.lower)
    hi = np.array(GO2.body.upper)
    lo[:, 1], hi[:, 1] = -1.2, 2.5        # the thigh's useful range (the foot below the hip)
    q = random_joints(rng, 4000, lo, hi)
    # the IK's branch: the foot below the hip pitch joint in the leg's plane
    below = -L * np.cos(q[..., 1]) - L * np.cos(q[..., 1] + q[..., 2]) < -0.02
    q = q[np.all(below, axis=1)]
    assert len(q) > 1000
    p = leg.fk(q)
    q2, clamped = leg.ik(p)
    assert not clamped.any()
    assert np.max(np.abs(leg.fk(q2) - p)) < 1e-9
    # the knee's sign is kept, so the angles themselves come back
    assert np.max(np.abs(q2 - q)) < 1e-7


def test_insect_fk_ik_round_trip_over_the_workspace():
    leg = hexapod_leg()
    rng = np.random.default_rng(2)
    lo = np.tile([-1.2, -1.2, -2.7], (3, 1))
    hi = np.tile([1.2, 1.2, -0.1], (3, 1))
    q = random_joints(rng, 2000, lo, hi)
    p = leg.fk(q)
    q2, clamped = leg.ik(p)
    assert not clamped.any()
    assert np.max(np.abs(leg.fk(q2) - p)) < 1e-9
    assert np.max(np.abs(q2 - q)) < 1e-7


def test_go2_ik_against_hand_computed_angles():
    leg = go2_leg()
    hip = leg.hip + np.stack([np.zeros(4), leg.lateral, np.zeros(4)], axis=1)
    # the standing pose: thigh 0.9, calf -1.8, the foot right under the hip pitch joint
    depth = 2 * L * math.cos(0.9)
    q, c = leg.ik(hip + [0.0, 0.0, -depth])
    assert np.allclose(q, [0.0, 0.9, -1.8], atol=1e-12) and not c.any()
    # straight below at 0.30 m: an isosceles triangle, thigh acos(d / 2l), calf twice that
    half = math.acos(0.30 / (2 * L))
    q, _ = leg.ik(hip + [0.0, 0.0, -0.30])
    assert np.allclose(q, [0.0, half, -2 * half], atol=1e-12)
    # 0.1 m forward of that point: the leg leans forward by atan(0.1 / 0.3)
    d = math.hypot(0.1, 0.3)
    half = math.acos(d / (2 * L))
    q, _ = leg.ik(hip + [0.1, 0.0, -0.30])
    assert np.allclose(q[:, 1], half - math.atan2(0.1, 0.3), atol=1e-12)
    assert np.allclose(q[:, 2], -2 * half, atol=1e-12)
    # abduction 0.3 rad: the leg plane (offset, depth) rotated about x
    c3, s3 = math.cos(0.3), math.sin(0.3)
    off = leg.lateral
    target = leg.hip + np.stack([np.zeros(4), off * c3 + depth * s3, off * s3 - depth * c3],
                                axis=1)
    q, _ = leg.ik(target)
    assert np.allclose(q, np.tile([0.3, 0.9, -1.8], (4, 1)), atol=1e-12)


def test_insect_ik_against_hand_computed_angles():
    leg = hexapod_leg()
    yaw = leg.mount_yaw
    # femur level, tibia straight down: coxa + femur out along the mount direction
    out = 0.04 + 0.08
    p = leg.mount + np.stack([out * np.cos(yaw), out * np.sin(yaw), -0.12 * np.ones(3)], 1)
    q, c = leg.ik(p)
    assert np.allclose(q, np.tile([0.0, 0.0, -math.pi / 2], (3, 1)), atol=1e-12)
    assert not c.any()
    # the same foot turned 0.4 rad about the coxa axis
    p = leg.mount + np.stack([out * np.cos(yaw + 0.4), out * np.sin(yaw + 0.4),
                              -0.12 * np.ones(3)], 1)
    q, _ = leg.ik(p)
    assert np.allclose(q, np.tile([0.4, 0.0, -math.pi / 2], (3, 1)), atol=1e-12)
    # femur raised 0.5, tibia 1.5 below it: r = coxa + f cos .5 + t cos(-1), h = ...
    r = 0.04 + 0.08 * math.cos(0.5) + 0.12 * math.cos(-1.0)
    h = 0.08 * math.sin(0.5) + 0.12 * math.sin(-1.0)
    p = leg.mount + np.stack([r * np.cos(yaw), r * np.sin(yaw), h * np.ones(3)], 1)
    q, _ = leg.ik(p)
    assert np.allclose(q, np.tile([0.0, 0.5, -1.5], (3, 1)), atol=1e-12)


@pytest.mark.parametrize('make', [go2_leg, hexapod_leg])
def test_unreachable_targets_are_clamped_to_the_workspace(make):
    leg = make()
    rng = np.random.default_rng(3)
    n = leg.legs
    far = rng.normal(size=(500, n, 3))
    far *= (2.0 / np.linalg.norm(far, axis=-1))[..., None]   # 2 m away: out of reach
    base = leg.hip if isinstance(leg, MammalLeg) else leg.mount
    targets = np.concatenate([base + far, base[None] + 1e-4 * far,
                              np.broadcast_to(base, (1, n, 3))], axis=0)
    q, clamped = leg.ik(targets)
    assert np.all(np.isfinite(q))
    assert clamped[:500].all() and clamped[500:].all()
    reached = leg.fk(q)
    q2, again = leg.ik(reached)            # the clamped point is reachable as it is
    assert not again.any()
    assert np.max(np.abs(leg.fk(q2) - reached)) < 1e-9
    # far targets: the smallest knee bend (full reach), in the target's direction from the
    # joint the reach is measured from; targets at the base: the largest bend
    lo, hi = leg.knee_range
    assert np.allclose(np.abs(q[:500, :, 2]), lo, atol=1e-9)
    assert np.allclose(np.abs(q[500:, :, 2]), hi, atol=1e-9)
    if isinstance(leg, MammalLeg):
        q0 = q[:500, :, 0]
        joint = leg.hip + np.stack([np.zeros_like(q0), leg.lateral * np.cos(q0),
                                    leg.lateral * np.sin(q0)], axis=-1)
        # (a target within the abduction offset of the x axis has no leg plane of its own)
        rel = targets[:500] - leg.hip
        ok = np.hypot(rel[..., 1], rel[..., 2]) > 1.5 * np.abs(leg.lateral)
    else:
        a = leg.mount_yaw + q[:500, :, 0]
        joint = leg.mount + np.stack([leg.coxa * np.cos(a), leg.coxa * np.sin(a),
                                      np.zeros_like(a)], axis=-1)
        ok = np.ones(q.shape[:2], dtype=bool)[:500]
    u = reached[:500] - joint
    w = targets[:500] - joint
    cos = np.sum(u * w, -1) / np.linalg.norm(u, axis=-1) / np.linalg.norm(w, axis=-1)
    assert ok.mean() > 0.9
    assert np.all(cos[ok] > 1 - 1e-9)


@pytest.mark.parametrize('make', [go2_leg, hexapod_leg])
def test_jacobian_against_a_numerical_derivative(make):
    leg = make()
    rng = np.random.default_rng(4)
    q = rng.uniform([-0.8, -0.5, -2.5], [0.8, 1.5, -0.9], size=(200, leg.legs, 3))
    jac = leg.jacobian(q)
    h = 1e-6
    for k in range(3):
        dq = np.zeros(3)
        dq[k] = h
        num = (leg.fk(q + dq) - leg.fk(q - dq)) / (2 * h)
        assert np.max(np.abs(num - jac[..., k])) < 1e-8


@pytest.mark.parametrize('make', [go2_leg, hexapod_leg])
def test_joint_velocity_inverts_the_jacobian(make):
    leg = make()
    rng = np.random.default_rng(5)
    q = rng.uniform([-0.5, 0.3, -2.4], [0.5, 1.2, -1.0], size=(100, leg.legs, 3))
    qd = rng.normal(size=q.shape)
    v = (leg.jacobian(q) @ qd[..., None])[..., 0]
    assert np.max(np.abs(leg.joint_velocity(q, v) - qd)) < 1e-4 * np.max(np.abs(qd))


def ant_leg():
    from cpg_ros.body.kinematics import YawPitchLeg
    mount = np.array([[-0.2, 0.2, 0.0], [-0.2, -0.2, 0.0], [0.2, 0.2, 0.0], [0.2, -0.2, 0.0]])
    return YawPitchLeg(mount, [2.356, -2.356, 0.785, -0.785], 0.283, 0.566)


def test_yaw_pitch_leg_fk_ik_round_trip_and_hand_computed_angles():
    leg = ant_leg()
    rng = np.random.default_rng(6)
    q = rng.uniform([-0.5, -1.3], [0.5, 0.3], size=(500, 4, 2))
    p = leg.fk(q)
    assert p.shape == (500, 4, 3)
    q2, clamped = leg.ik(p)
    assert q2.shape == q.shape and not clamped.any()
    assert np.max(np.abs(q2 - q)) < 1e-9
    # ankle 0.8 rad down, hip 0.2: the foot 0.566 sin(0.8) below the mount, in the leg's
    # direction turned by 0.2, 0.283 + 0.566 cos(0.8) out
    r = 0.283 + 0.566 * math.cos(-0.8)
    a = leg.mount_yaw + 0.2
    target = leg.mount + np.stack([r * np.cos(a), r * np.sin(a),
                                   np.full(4, 0.566 * math.sin(-0.8))], axis=1)
    q, _ = leg.ik(target)
    assert np.allclose(q, np.tile([0.2, -0.8], (4, 1)), atol=1e-12)
    # two joints: a target at the wrong reach keeps its direction and height
    q, clamped = leg.ik(target + 0.1 * np.stack([np.cos(a), np.sin(a), np.zeros(4)], 1))
    assert np.allclose(q, np.tile([0.2, -0.8], (4, 1)), atol=1e-12) and not clamped.any()
    # a height beyond the lower leg: clamped (straight down), flagged, finite
    q, clamped = leg.ik(leg.mount + [0.3, 0.0, -2.0])
    assert clamped.all() and np.allclose(q[:, 1], -math.pi / 2)


def test_yaw_pitch_leg_velocities_follow_its_ik():
    leg = ant_leg()
    rng = np.random.default_rng(7)
    q = rng.uniform([-0.4, -1.2], [0.4, -0.5], size=(50, 4, 2))
    jac = leg.jacobian(q)
    h = 1e-6
    for k in range(2):
        dq = np.zeros(2)
        dq[k] = h
        num = (leg.fk(q + dq) - leg.fk(q - dq)) / (2 * h)
        assert np.max(np.abs(num - jac[..., k])) < 1e-8
    # along any foot path: the chain rule on the IK map equals the IK's own derivative
    p = leg.fk(q)
    v = rng.normal(size=p.shape)
    qd = leg.joint_velocity(q, v)
    num = (leg.ik(p + h * v)[0] - leg.ik(p - h * v)[0]) / (2 * h)
    assert np.max(np.abs(qd - num)) < 1e-5
    # a velocity the joints can follow is followed exactly
    qd_true = rng.normal(size=q.shape)
    v = (jac @ qd_true[..., None])[..., 0]
    assert np.max(np.abs(leg.joint_velocity(q, v) - qd_true)) < 1e-6

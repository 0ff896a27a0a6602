"""The online estimate of the joints' damping and of the legs' tracking error
(cpg_ros.body.tracking_estimator), against a 1-DOF joint simulated under a PD
(fakes.Joint)."""

import numpy as np

from cpg_ros.body.tracking_estimator import TrackingEstimator
from fakes import DT, KD, KP, TAU_MAX, Joint, compensation, reference, track


def estimator(prior, shape=(1, 1), **options):
    return TrackingEstimator(np.full(shape, KP), KD, TAU_MAX, 0.02, prior, 0.2, **options)


def test_estimator_finds_the_true_damping_from_a_wrong_prior():
    for true_b, prior in ((2.0, 0.5), (0.5, 2.0), (1.0, 0.25)):
        est = estimator(prior)
        track(compensation(damping=prior), Joint(damping=true_b, load=1.5), seconds=5.0,
              estimator=est)
        assert abs(est.damping[0, 0] - true_b) < 0.05 * true_b, (true_b, est.damping)


def test_adapted_compensation_tracks_like_the_right_one():
    right = track(compensation(damping=2.0), Joint(damping=2.0), seconds=5.0)
    wrong = track(compensation(damping=0.5), Joint(damping=2.0), seconds=5.0)
    adapted = track(compensation(damping=0.5), Joint(damping=2.0), seconds=5.0,
                    estimator=estimator(0.5))
    assert wrong > 3 * right
    assert adapted < 1.5 * right + 1e-3


def test_estimator_with_noisy_measurements():
    rng = np.random.default_rng(1)
    est = estimator(0.5)
    joint = Joint(damping=2.0)
    for k in range(int(5.0 / DT)):
        r, rd = reference((k + 1) * DT, 0.4, 2.5)
        joint.step(r, rd)
        est.update(np.array([[r]]), np.array([[rd]]),
                   np.array([[joint.q + rng.normal(0, 1e-4)]]),
                   np.array([[joint.v + rng.normal(0, 0.02)]]), DT)
    assert abs(est.damping[0, 0] - 2.0) < 0.1 * 2.0


def test_estimator_from_the_measured_effort():
    """With the torque measured (a robot's joint_states effort) the targets do not enter:
    targets sent at random still give the damping."""
    rng = np.random.default_rng(5)
    est = estimator(0.5)
    joint = Joint(damping=2.0)
    for k in range(int(5.0 / DT)):
        r, rd = reference((k + 1) * DT)
        tau = joint.step(r, rd)
        est.update(rng.normal(0, 1, (1, 1)), rng.normal(0, 1, (1, 1)),
                   np.array([[joint.q]]), np.array([[joint.v]]), DT,
                   effort=np.array([[tau]]))
    assert abs(est.damping[0, 0] - 2.0) < 0.1 * 2.0


def test_estimator_is_bounded_and_survives_bad_samples():
    est = estimator(0.5, (2, 3), damping_range=(0.1, 4.0))
    rng = np.random.default_rng(2)
    for k in range(3000):
        q = rng.normal(0, 1, (2, 3))
        qd = rng.normal(0, 30, (2, 3))
        if k % 97 == 0:
            q[0, 1] = np.nan
        if k % 89 == 0:
            qd[1, 2] = np.inf
        est.update(rng.normal(0, 1, (2, 3)), rng.normal(0, 30, (2, 3)), q, qd, DT)
    d = est.damping
    assert np.all(np.isfinite(d)) and np.all((d >= 0.1) & (d <= 4.0))
    assert np.all(np.isfinite(est.leg_rms()))
    assert np.all(np.isfinite(est.S))


def test_estimator_keeps_its_prior_without_motion_or_out_of_swing():
    est = estimator(0.7, (2, 3))
    zero = np.zeros((2, 3))
    for _ in range(500):                      # standing still
        est.update(zero + 0.01, zero, zero, zero, DT)
    np.testing.assert_allclose(est.damping, 0.7)
    joint = Joint(damping=2.0)
    for k in range(2000):                     # moving, but the legs are in stance
        r, rd = reference((k + 1) * DT)
        joint.step(r, rd)
        full = np.full((2, 3), 1.0)
        est.update(r * full, rd * full, joint.q * full, joint.v * full, DT,
                   swing=np.array([False, False]))
    np.testing.assert_allclose(est.damping, 0.7)


def test_estimator_batch_equals_sample_by_sample():
    rng = np.random.default_rng(4)
    n = 240
    q_s, qd_s = rng.normal(0, 0.3, (n, 2, 3)), rng.normal(0, 5, (n, 2, 3))
    q, qd = rng.normal(0, 0.3, (n, 2, 3)), rng.normal(0, 5, (n, 2, 3))
    swing = (np.arange(n)[:, None] // 30 + np.arange(2)[None]) % 2 == 0
    one, many = estimator(0.5, (2, 3)), estimator(0.5, (2, 3))
    for k in range(n):
        one.update(q_s[k], qd_s[k], q[k], qd[k], DT, swing=swing[k])
    for k in range(0, n, 12):
        many.update(q_s[k:k + 12], qd_s[k:k + 12], q[k:k + 12], qd[k:k + 12], DT,
                    swing=swing[k:k + 12])
    np.testing.assert_allclose(many.damping, one.damping, rtol=1e-9)
    np.testing.assert_allclose(many.tracking_rms(), one.tracking_rms(), rtol=1e-9)
    assert np.all(many.updates == one.updates) and np.any(one.updates > 0)


def test_tracking_error_is_the_rms_of_the_reference_less_the_measurement():
    est = estimator(0.5, (2, 3), memory=2.0)
    ref = np.zeros((2, 3))
    err = np.array([[0.01, 0.02, 0.03], [0.0, 0.0, 0.04]])
    for _ in range(3000):
        est.update(ref, ref, ref - err, ref, DT, q_ref=ref)
    np.testing.assert_allclose(est.tracking_rms(), np.abs(err), rtol=1e-6)
    np.testing.assert_allclose(est.leg_rms(), np.sqrt(np.mean(err * err, axis=1)), rtol=1e-6)

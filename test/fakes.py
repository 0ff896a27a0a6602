"""Stand-ins the tests share (no ROS)."""

import numpy as np

from cpg_ros.body.joint_follow import Differentiator, JointCompensation


class HeldWorker:
    """A stand-in for ``Worker`` that runs a job (in this process) only when released."""

    def __init__(self):
        self.jobs, self.done, self.busy, self.order = {}, [], None, []

    def submit(self, key, target, *args):
        self.jobs[key] = args
        self.order.append(key)

    def prioritize(self, key):
        self.order.remove(key)
        self.order.insert(0, key)

    def release(self, key):
        from cpg_ros.cycles.cycle_supply import run_job
        job, cache_dir = self.jobs.pop(key)
        self.order.remove(key)
        try:
            self.done.append((key, True, run_job(job, cache_dir)))
        except Exception as exc:  # noqa: BLE001
            self.done.append((key, False, str(exc)))

    def results(self):
        out, self.done = self.done, []
        return out

    def close(self):
        pass


class Log:
    """A logger that keeps its lines: (severity, text)."""

    def __init__(self):
        self.lines = []

    def info(self, text):
        self.lines.append(('info', text))

    def warning(self, text):
        self.lines.append(('warning', text))

    def error(self, text):
        self.lines.append(('error', text))


# -- a joint under a PD (test_joint_follow, test_tracking_estimator) -----------------------

KP, KD, TAU_MAX = 100.0, 2.0, 23.7
DT = 0.002


class Joint:
    """A 1-DOF joint: I q'' + b q' + f tanh(q'/0.05) + load = clip(kp e + kd e')."""

    def __init__(self, inertia=0.02, damping=2.0, friction=0.2, load=0.0, q=0.0, v=0.0):
        self.I, self.b, self.f, self.load = inertia, damping, friction, load
        self.q, self.v = q, v

    def step(self, q_t, qd_t, dt=DT):
        tau = np.clip(KP * (q_t - self.q) + KD * (qd_t - self.v), -TAU_MAX, TAU_MAX)
        rhs = self.I * self.v + dt * (tau - self.f * np.tanh(self.v / 0.05) - self.load)
        self.v = rhs / (self.I + dt * self.b)
        self.q += dt * self.v
        return tau


def reference(t, amp=0.5, hz=2.0):
    w = 2 * np.pi * hz
    return amp * np.sin(w * t), amp * w * np.cos(w * t)


def track(comp, joint, seconds=3.0, batch=12, amp=0.5, hz=2.0, estimator=None):
    """Follow the reference a batch at a time (the sample sent at t is the path at t, held
    for a step, as a node sends it); the RMS error after the first second, the path less
    the joint at the end of each step. With an estimator the compensation uses its
    damping."""
    diff = Differentiator()
    n_steps = int(round(seconds / DT))
    errors = []
    k = 0
    while k < n_steps:
        t = np.arange(k, k + batch) * DT
        r, rd = reference(t, amp, hz)
        shape = (batch, 1, 1)
        r, rd = r.reshape(shape), rd.reshape(shape)
        if comp is None:
            q_c, qd_c = r, rd
        else:
            if estimator is not None:
                comp.damping = estimator.damping
            q_c, qd_c = comp.apply(r, rd, diff(rd, DT))
        for i in range(batch):
            joint.step(float(q_c[i, 0, 0]), float(qd_c[i, 0, 0]))
            if estimator is not None:
                estimator.update(q_c[i], qd_c[i], np.array([[joint.q]]),
                                 np.array([[joint.v]]), DT)
            if (k + i) * DT > 1.0:
                errors.append(reference((k + i + 1) * DT, amp, hz)[0] - joint.q)
        k += batch
    return float(np.sqrt(np.mean(np.square(errors))))


def compensation(damping=2.0, inertia=0.02, friction=0.2, margin=0.9):
    one = np.ones((1, 1))
    return JointCompensation(KP * one, KD, TAU_MAX, inertia, damping, friction, margin)

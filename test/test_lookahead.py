"""The node's lookahead: samples computed ahead equal the step-by-step engine, and nothing
that changes the engine is delayed by them (no ROS)."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from cpg_ros.model.crossings import upward_crossings
from cpg_ros.rhythm import batching
from cpg_ros.rhythm.limit_cycle import compute
from cpg_ros.scheduling.lookahead import Lookahead
from cpg_ros.rhythm.pattern_generator import PatternGenerator
from cpg_ros.rhythm.setpoints import SetpointMap
from cpg_ros.scheduling.sources import SignalSource
from cpg_ros.model.gaits import load_library

LIB = load_library()
GAITS = LIB.gaits(4)
CYCLES = {name: compute(g.network(), g.pattern) for name, g in GAITS.items()
          if name in ('walk', 'trot')}
PERIOD_NS = 1_000_000          # 1 kHz
DT = PERIOD_NS * 1e-9
TOL, VTOL = 3e-6, 1e-4   # rad and rad/s: the batched engine's integration error (0.3 rad
#                          amplitude, velocities up to about 8 rad/s at 2 strides per second)


def engine():
    return PatternGenerator(GAITS, CYCLES, 'walk', stride_frequency=2.0)


class StepByStep:
    """The reference: one advance of the engine per tick, as the node did before."""

    def __init__(self):
        self.gen, self.sp = engine(), SetpointMap(4)

    def tick(self, dt=DT):
        self.gen.advance(dt)
        self.sp.advance(dt)
        pos, vel = self.sp.apply(*self.gen.output())
        return pos.copy(), vel.copy()


def served(la, now):
    pos, vel, t = la.sample(now)
    out = np.array(pos), np.array(vel), t
    if la.exhausted:
        la.prefetch()
    return out


def test_run_steady_stays_on_the_step_by_step_engine_and_switches_exactly():
    """batching.run: a steady gait, integrated in steps of up to h_max and sampled
    between them, within 1e-5 (of the [-1, 1] signal) of one RK4 step per tick; a switch,
    step by step, gives the same numbers as advance() then output()."""
    a, b = engine(), engine()
    for chunk in range(30):
        if chunk == 10:
            b.restore(a.save())        # from the same state
            assert a.switch('trot') and b.switch('trot')
        s = batching.run(a, DT, 40)
        assert (s.steady is None) == (a.switching or b.switching or chunk in (10, 11))
        for i in range(40):
            b.advance(DT)
            v, r = b.output()
            if s.steady is None:
                assert np.array_equal(s.value[i], v) and np.array_equal(s.rate[i], r)
            else:
                assert np.allclose(s.value[i], v, rtol=0, atol=1e-5)
                assert np.allclose(s.rate[i], r, rtol=0, atol=1e-4 * np.abs(r).max())
            assert s.theta[i] == pytest.approx(b.theta, abs=1e-12)
    assert np.allclose(a.z, b.z, atol=1e-5)


def test_resume_puts_the_engine_at_a_served_sample():
    for switching in (False, True):
        gen = engine()
        if switching:
            gen.switch('trot')
        saved = gen.save()
        s = batching.run(gen, DT, 30)
        batching.resume(gen, saved, s, 12)
        assert gen.theta == s.theta[11]
        again = batching.run(gen, DT, 18)       # and carries on as if the batch had stopped there
        assert (s.steady is None) == switching
        if switching:                 # step by step: exactly the same
            assert np.array_equal(again.value, s.value[12:])
        else:                         # from a sampled state, with other steps
            assert np.allclose(again.value, s.value[12:], rtol=0, atol=1e-6)


@pytest.mark.parametrize('name', ['walk', 'pronk'])
def test_run_phase_accuracy_over_100_strides(name):
    """Phases of the batched engine stay within 0.002 cycle of solve_ivp (rtol 1e-9)."""
    pg = PatternGenerator(GAITS, CYCLES | {'pronk': compute(GAITS['pronk'].network(),
                                                            GAITS['pronk'].pattern)}, name)
    rate, batch = 1000.0, 50
    z0 = pg.z.copy()
    period = pg.shape.period
    ticks = int(100 * rate)
    tail = int(3 * rate)
    xs = np.empty((8, tail))
    for start in range(0, ticks, batch):
        s = batching.run(pg, 1.0 / rate, batch)
        assert s.steady is not None
        for i in range(batch):
            k = start + i - (ticks - tail)
            if k >= 0:
                xs[:, k] = s.steady[0][i, :8]
    model_t = (np.arange(ticks - tail, ticks) + 1) / rate * period
    ref = solve_ivp(GAITS[name].network(), (0.0, model_t[-1]), z0, method='DOP853',
                    rtol=1e-9, atol=1e-12, t_eval=model_t).y[:8]
    for cell in range(8):
        level = 0.5 * (ref[cell].max() + ref[cell].min())
        inner = (model_t[0] + 0.1 * period, model_t[-1] - 0.1 * period)  # not the edges

        def crossings(x):
            c = upward_crossings(model_t, x, level)
            return c[(c > inner[0]) & (c < inner[1])]
        ours, theirs = crossings(xs[cell]), crossings(ref[cell])
        assert ours.size == theirs.size >= 2
        assert np.max(np.abs(ours - theirs)) / period < 0.002


def test_setpoint_run_is_the_ramp_written_out():
    """SetpointMap.run over a batch in which a ramp of the hip amplitude ends: position =
    offset + amplitude(t) x signal, velocity = amplitude(t) x rate + amplitude'(t) x signal,
    with the amplitude moving linearly from 0.3 to 0.5 rad over one stride (0.1 s at 10
    strides/s) and then holding; hips are the even columns, knees the odd ones."""
    sp = SetpointMap(4, hip_offset=0.1)
    rng = np.random.default_rng(3)
    n, dt = 60, 0.005
    sig, rate = rng.uniform(-1, 1, (n, 2, 4)), rng.normal(size=(n, 2, 4))
    sp.set('hip_amplitude', 0.5, 10.0)
    pos, vel = sp.run(sig[:30], rate[:30], dt)          # the ramp ends at sample 20
    pos2, vel2 = sp.run(sig[30:], rate[30:], dt)        # steady: all at once
    pos, vel = np.vstack([pos, pos2]), np.vstack([vel, vel2])
    t = dt * np.arange(1, n + 1)
    amp = np.minimum(0.3 + 2.0 * t, 0.5)                # 0.2 rad in 0.1 s
    slope = np.where(0.3 + 2.0 * t < 0.5 - 1e-12, 2.0, 0.0)
    assert np.allclose(pos[:, 0::2], 0.1 + amp[:, None] * sig[:, 0], rtol=0, atol=1e-12)
    assert np.allclose(vel[:, 0::2], amp[:, None] * rate[:, 0] + slope[:, None] * sig[:, 0],
                       rtol=0, atol=1e-12)
    assert np.allclose(pos[:, 1::2], 0.3 * sig[:, 1], rtol=0, atol=1e-12)   # knee untouched
    assert np.allclose(vel[:, 1::2], 0.3 * rate[:, 1], rtol=0, atol=1e-12)


def test_samples_on_the_grid_equal_the_step_by_step_engine():
    ref = StepByStep()
    la = Lookahead(SignalSource(engine(), SetpointMap(4)), PERIOD_NS)
    t0 = 5_000_000_000
    for k in range(300):
        jitter = 0 if k == 0 else (137_000 if k % 3 else -211_000)  # the first anchors
        now = t0 + k * PERIOD_NS + jitter
        pos, vel, t = served(la, now)
        assert t == t0 + k * PERIOD_NS       # the sample's time, the stamp
        rp, rv = ref.tick()
        assert np.allclose(pos, rp, rtol=0, atol=TOL)
        assert np.allclose(vel, rv, rtol=0, atol=VTOL)
    assert 1 < la.depth_limit <= 25          # computed ahead, 25 ms at most


def test_late_tick_takes_the_sample_of_its_time():
    ref = StepByStep()
    la = Lookahead(SignalSource(engine(), SetpointMap(4)), PERIOD_NS)
    t0 = 10 ** 9
    served(la, t0)
    ref.tick()
    for late in (3, 45):                      # inside and beyond the batch
        pos, vel, t = served(la, t0 + late * PERIOD_NS + 100)
        assert t == t0 + late * PERIOD_NS
        rp, rv = ref.tick(late * DT)          # the reference jumps the same time
        assert np.allclose(pos, rp, atol=TOL) and np.allclose(vel, rv, atol=VTOL)
        t0 += late * PERIOD_NS
    # an early tick never serves the same sample twice
    _, _, t1 = served(la, t0 + PERIOD_NS - 400_000)
    _, _, t2 = served(la, t0 + PERIOD_NS + 10)
    assert t2 == t1 + PERIOD_NS


def test_switch_and_parameter_take_effect_at_the_last_sample_served():
    """A switch between ticks acts from the sample just published, not from the end of the
    samples computed ahead: the same numbers as switching the step-by-step engine then."""
    ref = StepByStep()
    gen, sp = engine(), SetpointMap(4)
    la = Lookahead(SignalSource(gen, sp), PERIOD_NS)
    t0 = 0
    for k in range(1, 200):
        if k == 57:
            la.rewind()
            assert gen.switch('trot') and ref.gen.switch('trot')
        if k == 131:
            la.rewind()
            sp.set('knee_offset', 0.2, 2.0)
            ref.sp.set('knee_offset', 0.2, 2.0)
        pos, vel, t = served(la, t0 + k * PERIOD_NS)
        assert t == k * PERIOD_NS
        if gen.switching:   # step by step: each tick computes its own sample
            assert la.count == 1 and la.exhausted
        rp, rv = ref.tick()
        assert np.allclose(pos, rp, rtol=0, atol=TOL), k
        assert np.allclose(vel, rv, rtol=0, atol=VTOL), k
    la.rewind()
    assert np.allclose(gen.z, ref.gen.z, atol=1e-5)
    assert la.theta == pytest.approx(ref.gen.theta, abs=1e-12)


def test_reanchor_and_new_period_restart_the_grid_from_the_last_sample():
    ref = StepByStep()
    la = Lookahead(SignalSource(engine(), SetpointMap(4)), PERIOD_NS)
    for k in range(1, 8):
        served(la, k * PERIOD_NS)
        ref.tick()
    la.reanchor()                    # e.g. sim time restarted: no time passes
    pos, _, t = served(la, 123)
    assert t == 123
    assert np.allclose(pos, ref.tick()[0], atol=TOL)
    la.set_period(5_000_000)         # 200 Hz
    assert la.depth_limit == 5
    pos, _, t = served(la, 10_000_000)
    assert t == 10_000_000
    assert np.allclose(pos, ref.tick(0.005)[0], atol=TOL)


def test_on_the_timer_schedule_a_late_tick_loses_no_sample_and_none_is_ahead():
    """Anchored on the timer's schedule, a tick late by up to 0.95 period still sends the
    sample of its own slot; no stamp is ever later than the tick that sends it."""
    la = Lookahead(SignalSource(engine(), SetpointMap(4)), PERIOD_NS)
    origin = 5 * 10 ** 9
    la.anchor(origin)
    rng = np.random.default_rng(0)
    stamps = []
    for k in range(1, 400):
        late = int(rng.choice([0, 10_000, 600_000, 950_000]))   # up to 0.95 period
        now = origin + k * PERIOD_NS + late
        _, _, t = served(la, now)
        assert t <= now
        stamps.append(t)
    assert stamps == [origin + k * PERIOD_NS for k in range(1, 400)]


def test_rehearsing_a_switch_changes_nothing():
    """``rehearse`` (at configure: the first switch's first-use work) leaves the engine
    where it was: the same samples as a lookahead that did not rehearse."""
    a = Lookahead(SignalSource(engine(), SetpointMap(4)), PERIOD_NS)
    b = Lookahead(SignalSource(engine(), SetpointMap(4)), PERIOD_NS)
    a.rehearse()
    gen = a.source.generator
    assert gen.gait == 'walk' and not gen.switching
    for k in range(1, 120):
        pa, va, ta = served(a, k * PERIOD_NS)
        pb, vb, tb = served(b, k * PERIOD_NS)
        # equal but for the integration: the batch sizes (so the batched RK4's steps)
        # adapt to the time a batch took; a switch left in effect would be 0.1 rad off
        assert ta == tb and np.allclose(pa, pb, rtol=0, atol=1e-6)
        assert np.allclose(va, vb, rtol=0, atol=1e-5)


def test_rehearsing_on_the_robot_source_changes_nothing():
    """The same for a robot's joint targets (``RobotSource``: the whole chain to the Go2's
    joints)."""
    from cpg_ros.body.locomotion import Locomotion
    from cpg_ros.body.robot_profile import load_profile
    from cpg_ros.scheduling.sources import RobotSource
    go2 = load_profile('unitree_go2')

    def source():
        return RobotSource(Locomotion(go2, 'walk', 2.0, cycles=CYCLES))
    a, b = Lookahead(source(), PERIOD_NS), Lookahead(source(), PERIOD_NS)
    a.rehearse()
    assert a.source.locomotion.gait == 'walk'
    for k in range(1, 120):
        pa, va, ta = served(a, k * PERIOD_NS)
        pb, vb, tb = served(b, k * PERIOD_NS)
        # equal but for the integration: the batch sizes (so the batched RK4's steps)
        # adapt to the time a batch took; a switch left in effect would be 0.1 rad off
        assert ta == tb and np.allclose(pa, pb, rtol=0, atol=1e-6)
        assert np.allclose(va, vb, rtol=0, atol=1e-5)


@pytest.mark.parametrize('switch', [False, True])
def test_a_preview_is_what_the_ticks_then_serve_and_changes_nothing(switch):
    """``preview(every, n)``: the samples of the ticks ``every``, ..., ``n every`` after the
    last one served equal what those ticks serve afterwards (a steady gait and a switch),
    stamped with their times, and the ticks in between are served as without it."""
    a = Lookahead(SignalSource(engine(), SetpointMap(4)), PERIOD_NS)
    b = Lookahead(SignalSource(engine(), SetpointMap(4)), PERIOD_NS)
    for k in range(1, 38):
        served(a, k * PERIOD_NS)
        served(b, k * PERIOD_NS)
    if switch:
        for la in (a, b):
            la.rewind()
            la.source.switch('trot')
    pos, vel, times = a.preview(10, 6)
    assert times == [(37 + 10 * j) * PERIOD_NS for j in range(1, 7)]
    for k in range(38, 98):
        pa, va, _ = served(a, k * PERIOD_NS)
        pb, vb, _ = served(b, k * PERIOD_NS)
        assert np.allclose(pa, pb, atol=TOL) and np.allclose(va, vb, atol=VTOL)
        if (k - 37) % 10 == 0:
            j = (k - 37) // 10 - 1
            assert np.allclose(pos[j], pa, atol=TOL) and np.allclose(vel[j], va, atol=VTOL)


class CostlySource:
    """A source whose batches cost ``fixed`` + ``per_sample`` n seconds on a fake clock."""

    switching = False

    def __init__(self, clock, fixed, per_sample):
        self.clock, self.fixed, self.per_sample = clock, fixed, per_sample
        self.calls = 0

    def save(self):
        return None

    def compute(self, dt, n):
        from cpg_ros.scheduling.sources import Block
        self.clock[0] += self.fixed + self.per_sample * n
        self.calls += 1
        return Block(np.zeros((n, 2)), np.zeros((n, 2)), np.zeros(n), None, None)

    def resume(self, saved, block, k):
        pass

    def skip(self, seconds):
        pass


@pytest.mark.parametrize('fixed, per_sample, halved', [
    (2.6e-3, 0.0, False),        # the Go2's output stage: 2.6 ms a call, whatever its size
    (0.0, 0.1e-3, True),         # a cost per sample: 25 of them make the next tick wait
])
def test_a_batch_is_halved_only_where_halving_helps(monkeypatch, fixed, per_sample, halved):
    """A batch that makes the next tick wait halves the next one, unless its cost is per
    call: then batches of one tick each would each cost as much, and the ticks would fall
    behind for good (cpg_node with the Go2 profile ran at 100 % of a core)."""
    from cpg_ros.scheduling import lookahead
    clock = [0.0]
    monkeypatch.setattr(lookahead.time, 'perf_counter', lambda: clock[0])
    src = CostlySource(clock, fixed, per_sample)
    la = Lookahead(src, PERIOD_NS)
    limit = la.depth_limit
    assert limit == 25
    for k in range(400):
        served(la, 10 ** 9 + k * PERIOD_NS)
    if halved:
        assert la.depth < limit // 2
    else:       # halved once at most: a quarter of a 1 ms tick is 2.6 ms / 12 ticks
        assert la.depth >= limit // 2
        assert src.calls <= 400 // (limit // 2) + 2   # a batch every 12 ticks or more

"""Worst phase error of cpg_ros.analysis.phase_tracking.PhaseTracker on noisy, jittered sinusoids.

Issue 4's conditions: Gaussian noise with sigma = 5 % of the amplitude, sample times jittered
uniformly by ±20 % of the nominal sample period; 100 samples per stride, a 3-stride window,
every primary pattern (eq. 12) of 4, 6 and 8 legs, random frequency, offset and start time.

    python bench/monitor_accuracy.py [seeds]
"""

import sys

import numpy as np

from cpg_ros.analysis.phase_tracking import PhaseTracker
from cpg_ros.model.symmetry import circular_distance, primary_patterns


def worst_error(legs, seeds):
    worst = 0.0
    for seed in range(seeds):
        rng = np.random.default_rng(1000 * legs + seed)
        for pat in primary_patterns(legs // 2):
            freq = rng.uniform(0.3, 3.0)
            rate = 100.0 * freq
            t0, offset = rng.uniform(1e3, 2e9), rng.uniform(-1, 1)
            n = int(5 * rate / freq)
            ts = t0 + (np.arange(n) + rng.uniform(-0.2, 0.2, n)) / rate
            tr = PhaseTracker(legs, 3.0)
            for t in ts:
                x = offset + 0.3 * np.sin(2 * np.pi * (freq * (t - t0) + pat.leg_phases))
                tr.add(t, x + 0.05 * 0.3 * rng.standard_normal(legs))
            est = tr.estimate()
            worst = max(worst, float(np.max(circular_distance(est.phases, pat.leg_phases))))
    return worst


if __name__ == '__main__':
    seeds = int(sys.argv[1]) if len(sys.argv) > 1 else 20
    for legs in (4, 6, 8):
        print(f'{legs} legs, {seeds} seeds x {len(primary_patterns(legs // 2))} patterns: '
              f'largest phase error {worst_error(legs, seeds):.4f} cycle')

"""``cpg plot`` and ``cpg analyze-bag --png``: pictures of a gait and of a gait switch (from
the pattern generator), and of the gait over time in a recorded stream.

* ``gait_figure``: the classic gait diagram (per leg, stance and swing bars over the strides,
  legs laid out as in Tables 1-2 of the paper: front pair on top, left | right) above the
  hip and knee signal of every leg; the title has the gait, the leg count and the phases
  measured from the plotted signals (Table 4 convention, relative to leg 1 = left hind).
* ``switch_figure``: the hip signals around a switch and every leg's phase relative to leg 1
  at each of leg 1's upward crossings (``switch_metrics.run_switch``), against the two
  gaits' patterns.
* ``timeline_figure``: the phases, frequency and gait names over time found in a stream
  (``gait_segments``), for ``cpg analyze-bag --png``.

Stance is the part of the cycle where the hip signal is *decreasing* (the leg sweeps back;
the sign of the published hip velocity), swing where it rises. The signals are the ones
``cpg_node`` publishes, normalised to [-1, 1] (setpoint = offset + amplitude x signal).

matplotlib is imported here only, lazily, with the Agg canvas (no display needed).
"""

import numpy as np

from cpg_ros.analysis.phases import estimate
from cpg_ros.analysis.switch_metrics import run_switch
from cpg_ros.rhythm.limit_cycle import for_gait
from cpg_ros.rhythm.pattern_generator import PatternGenerator
from cpg_ros.model.gaits import STAND
from cpg_ros.model.legs import leg_names, short_name
from cpg_ros.model.symmetry import circular_distance


def _figure(width, height):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    fig = Figure(figsize=(width, height), dpi=100)
    FigureCanvasAgg(fig)
    return fig


def _colours(legs):
    from matplotlib import colormaps
    cmap = colormaps['tab10' if legs <= 10 else 'tab20']
    return [cmap(i % cmap.N) for i in range(legs)]


def leg_labels(legs, names=None):
    """Short labels of the legs (``model.legs``), or ``names`` as given."""
    if names:
        return list(names)
    return [short_name(nm) for nm in leg_names(legs)]


def run_gait(gait, strides=2.0, rate_hz=200.0, settle=0.0):
    """Ticks of the pattern generator in ``gait`` (started on its limit cycle):
    t (s, one stride per second), value and rate (dim, legs, samples)."""
    cycle = for_gait(gait)
    pg = PatternGenerator({gait.name: gait}, {gait.name: cycle}, gait.name)
    dt = 1.0 / rate_hz
    for _ in range(int(round(settle * rate_hz))):
        pg.advance(dt)
    n = int(round(strides * rate_hz)) + 1
    value = np.empty((pg.dim, pg.legs, n))
    rate = np.empty_like(value)
    for i in range(n):
        if i:
            pg.advance(dt)
        v, r = pg.output()
        value[:, :, i], rate[:, :, i] = v, r
    return np.arange(n) * dt, value, rate


def stance_intervals(t, hip_rate):
    """(start, end) times where the hip signal decreases (rate < 0)."""
    down = hip_rate < 0.0
    edges = np.flatnonzero(np.diff(down.astype(np.int8)))
    starts = [t[0]] if down[0] else []
    ends = []
    for e in edges:
        mid = 0.5 * (t[e] + t[e + 1])
        (ends if down[e] else starts).append(mid)
    if down[-1]:
        ends.append(t[-1])
    return list(zip(starts, ends))


def _grid_order(legs):
    """Leg indices row by row as in Tables 1-2: front pair on top, left | right."""
    return [(2 * p, 2 * p + 1) for p in reversed(range(legs // 2))]


def phase_text(phases, labels):
    rows = [f'{labels[lft]} {phases[lft]:.2f} | {labels[rgt]} {phases[rgt]:.2f}'
            for lft, rgt in _grid_order(len(labels))]
    return ';  '.join(rows)


def gait_figure(gait, out, strides=2.0, rate_hz=200.0, labels=None):
    """Write the gait diagram of ``gait`` (a library ``Gait``) to ``out``; returns the
    measured leg phases."""
    legs = gait.legs
    labels = leg_labels(legs, labels)
    t, value, rate = run_gait(gait, strides + 2.0, rate_hz)  # phases from 2 more strides
    est = estimate(t, value[0])
    keep = t <= strides + 1e-9
    t, value, rate = t[keep], value[:, :, keep], rate[:, :, keep]
    phases = est.phases if est is not None else np.full(legs, np.nan)
    err = float(np.max(circular_distance(phases, gait.pattern.leg_phases)))
    colours = _colours(legs)
    pairs = legs // 2
    bar_h = 0.32 * pairs + 0.4
    fig = _figure(10.0, bar_h + 5.2)
    outer = fig.add_gridspec(3, 1, height_ratios=[bar_h, 2.3, 2.3], hspace=0.45,
                             left=0.08, right=0.88, top=1.0 - 0.95 / (bar_h + 5.2),
                             bottom=0.07)
    grid = outer[0].subgridspec(pairs, 2, hspace=0.15, wspace=0.08)
    for row, (lft, rgt) in enumerate(_grid_order(legs)):
        for col, leg in enumerate((lft, rgt)):
            ax = fig.add_subplot(grid[row, col])
            ax.set_facecolor('white')
            for a, b in stance_intervals(t, rate[0, leg]):
                ax.axvspan(a, b, color=colours[leg], alpha=0.9, lw=0)
            ax.set_xlim(t[0], t[-1])
            ax.set_ylim(0, 1)
            ax.set_yticks([])
            for s in range(1, int(np.floor(t[-1])) + 1):
                ax.axvline(s, color='0.3', lw=0.8, ls=':')
            ax.set_ylabel(labels[leg], rotation=0, ha='right', va='center', fontsize=9)
            if row < pairs - 1:
                ax.set_xticks([])
            else:
                ax.set_xlabel('strides', fontsize=9)
                ax.tick_params(labelsize=8)
            if row == 0:
                ax.set_title(('left' if col == 0 else 'right') + ' (stance = coloured)',
                             fontsize=9)
    for k, (name, ax) in enumerate(((' hip (cell x)', fig.add_subplot(outer[1])),
                                    (' knee (cell y)', fig.add_subplot(outer[2])))):
        for leg in range(legs):
            ax.plot(t, value[k, leg], color=colours[leg], lw=1.4, label=labels[leg])
        ax.set_xlim(t[0], t[-1])
        ax.set_ylim(-1.1, 1.1)
        ax.set_ylabel('normalised' + name, fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.tick_params(labelsize=8)
        if k == 0 and legs <= 20:
            ax.legend(loc='upper left', bbox_to_anchor=(1.0, 1.0), fontsize=8,
                      ncol=1 if legs <= 10 else 2, frameon=False)
    ax.set_xlabel('time (strides)', fontsize=9)
    fig.suptitle(f'{gait.name} ({gait.pattern.name}), {legs} legs; measured phases '
                 f'(front on top, left | right), max error {err:.3f} cycle:\n'
                 + _wrap(phase_text(phases, labels)), fontsize=10)
    fig.savefig(out)
    return phases


def _wrap(text, width=110):
    parts, line, lines = text.split(';  '), '', []
    for p in parts:
        if line and len(line) + len(p) + 3 > width:
            lines.append(line)
            line = p
        else:
            line = f'{line};  {p}' if line else p
    lines.append(line)
    return '\n'.join(lines)


def _wrap_phase(ph):
    """Phases in [-0.05, 0.95): a leg in phase with leg 1 shows at 0, not at 1."""
    return np.mod(np.asarray(ph) + 0.05, 1.0) - 0.05


def switch_figure(library, legs, src, dst, out, rate_hz=200.0, before=2.0, after=6.0,
                  labels=None):
    """Write the picture of a switch ``src`` -> ``dst`` to ``out``; returns the trial."""
    gaits = library.gaits(legs)
    need = [g for g in (src, dst) if g != STAND]
    cycles = {n: for_gait(gaits[n]) for n in need}
    if not cycles:
        raise ValueError('a switch needs at least one oscillating gait')
    labels = leg_labels(legs, labels)
    pg = PatternGenerator({n: gaits[n] for n in need}, cycles, src)
    expected = gaits[dst].pattern.leg_phases if dst != STAND else None
    tr = run_switch(pg, dst, expected, rate_hz=rate_hz, before=before, after=after)
    colours = _colours(legs)
    fig = _figure(10.0, 7.0)
    axes = fig.subplots(3, 1, sharex=True, gridspec_kw={'height_ratios': [2, 2, 2.4]})
    fig.subplots_adjust(left=0.08, right=0.88, top=0.9, bottom=0.08, hspace=0.15)
    end = after
    keep = tr.t <= end
    for k, (ax, sig, name) in enumerate(((axes[0], tr.hip, 'hip'),
                                         (axes[1], tr.knee, 'knee'))):
        for leg in range(legs):
            ax.plot(tr.t[keep], sig[leg, keep], color=colours[leg], lw=1.2,
                    label=labels[leg])
        ax.set_ylabel(f'normalised {name}', fontsize=9)
        ax.set_ylim(-1.15, 1.15)
    axes[0].legend(loc='upper left', bbox_to_anchor=(1.0, 1.0), fontsize=8, frameon=False,
                   ncol=1 if legs <= 10 else 2)
    ax = axes[2]
    sel = tr.phase_times <= end
    for leg in range(1, legs):
        ax.plot(tr.phase_times[sel], _wrap_phase(tr.phases[sel, leg]), 'o-',
                color=colours[leg], ms=4, lw=1.2, label=labels[leg])
        for name, pat, ls in ((src, gaits.get(src), '--'), (dst, gaits.get(dst), ':')):
            if pat is not None:
                ax.axhline(_wrap_phase(pat.pattern.leg_phases[leg]), color=colours[leg],
                           ls=ls, lw=0.9, alpha=0.8)
    ax.set_ylim(-0.1, 1.0)
    ax.set_ylabel('phase rel. to ' + labels[0], fontsize=9)
    ax.set_xlabel(f'time (strides; switch at 0; dashed: {src} pattern, dotted: {dst})',
                  fontsize=9)
    for a in axes:
        a.axvline(0.0, color='k', lw=1.0)
        a.axvspan(0.0, pg.transition_strides + pg.hold_strides, color='0.85', lw=0,
                  zorder=0)
        a.grid(True, alpha=0.3)
        a.tick_params(labelsize=8)
        a.set_xlim(-before, end)
    landed = (f'lands in {tr.strides_to_land:.2f} strides' if np.isfinite(tr.strides_to_land)
              else f'does not land within {after:g} strides')
    ratio = tr.max_step / tr.steady_step if tr.steady_step > 0 else float('inf')
    fig.suptitle(f'switch {src} -> {dst}, {legs} legs: {landed}; largest step {ratio:.2f} x '
                 f'the steady {dst}\'s (grey: steering, then release)', fontsize=10)
    fig.savefig(out)
    return tr


def timeline_figure(timeline, out, title=''):
    """Write the gait over time of a stream (``gait_segments.analyze``) to ``out``: every
    leg's phase relative to the first leg at each tick, the stride frequency below, and the
    named segments shaded across both with their names; time in s from the first stamp."""
    legs = timeline.legs
    labels = [short_name(leg) for leg in legs]
    colours = _colours(max(len(legs), 1))
    t0 = timeline.first_stamp or 0.0
    fig = _figure(11.0, 6.0)
    ax_ph, ax_f = fig.subplots(2, 1, sharex=True, gridspec_kw={'height_ratios': [3, 1.4]})
    fig.subplots_adjust(left=0.08, right=0.88, top=0.84, bottom=0.1, hspace=0.12)
    shades = ('0.93', '0.84')
    for i, seg in enumerate(timeline.segments):
        a, b = seg.start - t0, seg.end - t0
        for ax in (ax_ph, ax_f):
            ax.axvspan(a, b, color=shades[i % 2], lw=0, zorder=0)
        ax_ph.text(0.5 * (a + b), 1.02, seg.name, ha='center', va='bottom', fontsize=7,
                   rotation=90 if b - a < 0.06 * max(timeline.last_stamp - t0, 1e-9) else 0,
                   transform=ax_ph.get_xaxis_transform(), clip_on=False)
    rows = [(r.t - t0, r.phases, r.frequency) for r in timeline.ticks if r.phases]
    if rows:
        t = np.array([r[0] for r in rows])
        width = min(len(r[1]) for r in rows)
        ph = np.array([r[1][:width] for r in rows])
        for leg in range(1, width):
            ax_ph.plot(t, _wrap_phase(ph[:, leg]), '.', ms=3, color=colours[leg],
                       label=labels[leg] if leg < len(labels) else str(leg + 1))
        ax_f.plot(t, [r[2] for r in rows], '.', ms=3, color='k')
    ax_ph.set_ylim(-0.1, 1.0)
    ax_ph.set_ylabel(f'phase rel. to {labels[0] if labels else "leg 1"} (cycles)',
                     fontsize=9)
    ax_ph.legend(loc='upper left', bbox_to_anchor=(1.0, 1.0), fontsize=8, frameon=False)
    ax_f.set_ylabel('stride frequency (Hz)', fontsize=9)
    ax_f.set_xlabel(f'time (s) from the first stamp, {t0:.3f}', fontsize=9)
    for ax in (ax_ph, ax_f):
        ax.grid(True, alpha=0.3)
        ax.tick_params(labelsize=8)
        ax.set_xlim(0.0, max((timeline.last_stamp or t0) - t0, 1e-9))
    fig.suptitle(_wrap(f'{title};  the gait as cpg_monitor names it (shaded: segments)'
                       if title else 'the gait as cpg_monitor names it (shaded: segments)'),
                 fontsize=10, y=0.99)
    fig.savefig(out)

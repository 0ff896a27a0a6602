"""What ``cpg design`` prints, and the ``note`` it stores with a written gait."""

from cpg_ros.analysis.design.naming import gait_name
from cpg_ros.analysis.design.verification import RANDOM_AMPLITUDE, TOL


def describe_start(r):
    if not r.oscillating:
        return f'{r.label}: no oscillation (x amplitude {r.amplitude:.3g})'
    return (f'{r.label}: {"reached" if r.reached else "missed"}, nearest {r.pattern}, '
            f'error legs {r.leg_error:.4f} / all cells {r.cell_error:.4f} cycle, '
            f'period {r.period:.3f}, amplitude {r.amplitude:.3f}')


def note(result):
    """The ``note`` of a library entry: how the set was found and what it did."""
    st = result.settings
    ver = result.verification
    s = ver.seeded
    extra = ''
    if st['extra_terms']:
        extra = ', extra orbits ' + ' '.join(f'{m}{"x" if cr else ""}'
                                             for m, cr in st['extra_terms'])
    lo, hi = st['c_range']
    return (f'cpg design: {st["samples"]} random sets (seed {st["seed"]}) in c {lo}..{hi}, '
            f'|strengths| <= {st["bound"]}{extra}, Nelder-Mead from the {st["refine"]} best, '
            f'threshold {st["threshold"]}; at the stand {result.pattern.name} grows at '
            f'{result.target_growth:+.5f}, every other mode at most {result.other_growth:+.5f}'
            f'; simulated {ver.duration:.0f} time units: seeded start reached it (error '
            f'{s.cell_error:.4f} cycle on all cells), {ver.random_reached}/{len(ver.random)} '
            f'random starts; period {s.period:.3f}, x amplitude {s.amplitude:.3f}')


def report(result):
    """Lines printed by ``cpg design``: the set, the mode table and the verification."""
    pat, ps, st = result.pattern, result.params, result.settings
    ver = result.verification
    lo, hi = st['c_range']
    out = [f'{gait_name(pat)}: pattern {pat.name} (U{pat.j},{pat.k}, waves along cells '
           f'1..{2 * pat.n_pairs}: {pat.waves}) for {2 * pat.n_pairs} legs, '
           f'{4 * pat.n_pairs} cells',
           f'search: {st["samples"]} random sets (seed {st["seed"]}), c in [{lo}, {hi}], '
           f'strengths in [-{st["bound"]}, {st["bound"]}], Nelder-Mead from the '
           f'{st["refine"]} best, threshold {st["threshold"]}; {result.tried} candidate(s) '
           f'simulated, {result.elapsed:.1f} s',
           f'set: c {ps.c}, alpha {ps.alpha}, beta {ps.beta}, gamma {ps.gamma}, '
           f'delta {ps.delta} (a {ps.a}, b {ps.b})']
    for t in ps.extra_couplings:
        out.append(f'  extra coupling: offset {t.offset}, {"across" if t.cross else "same side"}'
                   f', x {t.strength[0]}, y {t.strength[1]}')
    out.append(f'score {result.score:+.5f}: target grows at {result.target_growth:+.5f}, '
               f'every other eigenvalue at most {result.other_growth:+.5f}')
    out.append('modes at the stand (leading eigenvalue of each U_jk, by growth rate):')
    out.append('  mode     pattern           growth rate  frequency  period')
    for m in result.modes:
        per = f'{1.0 / m.frequency:.3f}' if m.frequency > 0 else '-'
        mark = '  <- target' if m.pattern == pat else ''
        out.append(f'  U{m.pattern.j},{m.pattern.k:<5} {m.pattern.name:<16} '
                   f'{m.growth_rate:+.6f}    {m.frequency:.6f}   {per}{mark}')
    out.append(f'verification: {ver.duration:.0f} time units from each start, phases over the '
               f'last two windows of 70, target within {TOL} cycle on every cell')
    for r in [ver.seeded] + ver.random:
        out.append('  ' + describe_start(r))
    out.append(f'seeded start reached {pat.name}; {ver.random_reached}/{len(ver.random)} random '
               f'starts (stand + uniform(-{RANDOM_AMPLITUDE}, {RANDOM_AMPLITUDE})) reached it')
    return out


def _extra_text(terms):
    return ' '.join(f'{m}{"x" if cr else ""}' for m, cr in terms) or 'none'


def secondary_note(result):
    """The ``note`` of a secondary gait's library entry."""
    st, ver = result.settings, result.verification
    return (f'cpg design (Table 4 secondary gait, parents '
            f'{" and ".join(p.name for p in result.pattern.parents)}): {st["samples"]} random '
            f'balanced sets (seed {st["seed"]}), |strengths| <= {st["bound"]}, extra orbits '
            f'{_extra_text(st["extra_terms"])}, {result.kept} kept its relations; '
            f'Nelder-Mead ({st["evaluations"]} evaluations) from {result.tried}; cycle: '
            f'period {ver.cycle.period:.3f}, phi {result.pattern.phi:.4f}, largest Floquet '
            f'multiplier {ver.multiplier:.4f}, Table 4 relations within {ver.fit:.1e} cycle '
            f'on all cells, A_2 {ver.amplitude_ratio:.4f}, waveform difference '
            f'{ver.waveform_difference:.4f}; simulated {ver.duration:.0f} time units: seeded '
            f'start reached it (error {ver.seeded.cell_error:.4f} cycle), '
            f'{ver.random_reached}/{len(ver.random)} perturbed starts')


def secondary_report(result):
    """Lines printed by ``cpg design`` for a secondary gait."""
    pat, ps, st = result.pattern, result.params, result.settings
    ver = result.verification
    lo, hi = st['phi_range']
    out = [f'{gait_name(pat)}: Table 4 secondary gait {pat.name} (H {pat.h}, K {pat.k}, '
           f'twist {pat.twist}) for 4 legs, 8 cells; parents '
           f'{" (phi 0) and ".join(p.name for p in pat.parents)} (phi 1/2)',
           f'search: {st["samples"]} random balanced sets (seed {st["seed"]}), strengths in '
           f'[-{st["bound"]}, {st["bound"]}], extra orbits {_extra_text(st["extra_terms"])}; '
           f'{result.kept} kept Table 4\'s relations; Nelder-Mead ({st["evaluations"]} '
           f'evaluations, phi {lo}..{hi} from 0) from {result.tried}; {result.elapsed:.1f} s',
           f'set: c {ps.c}, a {ps.a}, alpha {ps.alpha}, beta {ps.beta}, gamma {ps.gamma}, '
           f'delta {ps.delta} (b {ps.b})']
    for t in ps.extra_couplings:
        out.append(f'  extra coupling: offset {t.offset}, {"across" if t.cross else "same side"}'
                   f', x {t.strength[0]}, y {t.strength[1]}')
    cyc = ver.cycle
    out += [f'cycle (as the node computes it): period {cyc.period:.4f}, phi {pat.phi:.4f}, '
            f'largest non-trivial Floquet multiplier {ver.multiplier:.4f}',
            '  cell phases: ' + ' '.join(f'{p:.4f}' for p in cyc.phases),
            '  Table 4:     ' + ' '.join(f'{p:.4f}' for p in pat.phases)
            + f'  (largest distance {ver.fit:.1e})',
            f'  second waveform: A_2 {ver.amplitude_ratio:.4f}, waveform difference '
            f'(relative RMS) {ver.waveform_difference:.4f}',
            f'verification: {ver.duration:.0f} time units from each start, phases over the '
            f'last two windows of 70, within {TOL} cycle of Table 4 at phi on every cell']
    for r in [ver.seeded] + ver.random:
        out.append('  ' + describe_start(r))
    return out

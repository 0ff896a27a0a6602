"""``cpg gaits``, ``cpg simulate``, ``cpg analyze`` and ``cpg design``: the network offline
(the paper's patterns and modes, a simulation from its start, the search for a parameter
set)."""

import argparse
import json
from fractions import Fraction

import numpy as np

from cpg_ros.cli.args import CliError, add_common, gait_library, number, positive
from cpg_ros.model import gaits as gait_mod
from cpg_ros.model.stability import modes
from cpg_ros.model.symmetry import (SecondaryPattern, circular_distance, format_fraction,
                                    primary_patterns, secondary_patterns)


_count = number(int, 0)


def _phi_range(value):
    parts = value.split(',')
    try:
        lo, hi = (float(v) for v in parts)
    except ValueError:
        raise argparse.ArgumentTypeError(f'expected LO,HI (cycles), got {value!r}') from None
    if not 0.0 <= lo < hi <= 0.5:
        raise argparse.ArgumentTypeError(f'expected 0 <= LO < HI <= 0.5, got {value!r}')
    return lo, hi


def _threshold(value):
    number(float, 0.0, also=('auto',))(value)
    return value


def _gait(args):
    lib = gait_library(args)
    if args.gait == gait_mod.STAND:
        raise CliError('stand has no oscillation to simulate or analyse')
    return lib.get(args.legs, args.gait)


def _pattern_grid(pattern):
    """Rows of leg-cell phases laid out as Tables 1-2 (front pair on top, left | right)."""
    fr = pattern.fractions
    rows = []
    for p in reversed(range(pattern.n_pairs * 2)):
        rows.append((format_fraction(fr[2 * p]), format_fraction(fr[2 * p + 1])))
    return rows


def cmd_gaits(args):
    lib = gait_library(args)
    n = args.legs // 2
    pats = primary_patterns(n)
    stored = lib.gaits(args.legs)
    by_pattern = {}
    for name, g in stored.items():
        by_pattern.setdefault(g.pattern.name, []).append(name)
    print(f'Primary Hopf patterns for {args.legs} legs ({4 * n} cells), eq. (12); '
          f'phases of cells 1..{4 * n}, front pair on top, left | right:')
    for pat in pats:
        grid = '  '.join(f'{lft}|{rgt}' for lft, rgt in _pattern_grid(pat))
        have = ', '.join(by_pattern.get(pat.name, [])) or '-'
        print(f'  U{pat.j},{pat.k} {pat.name:<16} waves {format_fraction(pat.waves):>4}  '
              f'gaits: {have:<12} cells top->bottom: {grid}')
    sec = secondary_patterns(n)
    if sec:
        print('Secondary gaits of Table 4 (two waveforms, x_2 at free phase phi; phases of '
              'legs LH RH LF RF):')
        for pat in sec:
            legs = '  '.join(_relation(o, u) for o, u in zip(pat.offsets[:4], pat.uses[:4]))
            have = ', '.join(f'{name} (phi {g.pattern.phi:g})' for name, g in stored.items()
                             if g.pattern.name == pat.name) or '-'
            print(f'  {pat.name:<18} H {pat.h:<18} K {pat.k:<18} twist {pat.twist:<3} '
                  f'{legs:<40} gaits: {have}')
    print(f'Gaits with parameters for {args.legs} legs in {lib.path}: '
          + ', '.join(lib.names(args.legs)))
    return 0


def _relation(offset, uses):
    """A leg's phase in a secondary gait, as text: 0, phi, 1/2, phi+1/4, ..."""
    off = format_fraction(Fraction(float(offset)).limit_denominator(4))
    if not uses:
        return off
    return 'phi' if off == '0' else f'phi+{off}'


def cmd_simulate(args):
    # scipy.integrate (and with it scipy.optimize) only when simulating
    from cpg_ros.analysis.simulation import paper_initial_condition, settle
    gait = _gait(args)
    net = gait.network()
    res = settle(net, paper_initial_condition(net), duration=args.duration)
    legs = args.legs
    if not res.oscillating:
        out = {'gait': gait.name, 'legs': legs, 'oscillating': False,
               'amplitude': float(np.max(res.amplitudes))}
        if args.json:
            print(json.dumps(out))
        else:
            print(f'{gait.name}: no oscillation after {args.duration} time units '
                  f'(amplitude {out["amplitude"]:.3g})')
        return 1
    ref = gait.pattern.phases
    dist = circular_distance(res.phases, ref)
    out = {'gait': gait.name, 'legs': legs, 'pattern': gait.pattern.name,
           'oscillating': True, 'period': res.period,
           'amplitude': float(res.amplitudes[0]),
           'leg_phases': [float(v) for v in res.phases[:legs]],
           'expected_leg_phases': [float(v) for v in ref[:legs]],
           'max_leg_error': float(np.max(dist[:legs])),
           'max_cell_error': float(np.max(dist))}
    if args.json:
        print(json.dumps(out))
        return 0
    print(f'{gait.name} ({legs} legs, pattern {gait.pattern.name}): period '
          f'{res.period:.4f} model time units, x amplitude {res.amplitudes[0]:.4f}')
    print('  leg  cell  phase    expected  error')
    for i in range(legs):
        side = 'L' if i % 2 == 0 else 'R'
        print(f'  {side}{i // 2 + 1:<3} {i + 1:>4}  {res.phases[i]:.4f}   {ref[i]:.4f}    '
              f'{dist[i]:.4f}')
    print(f'  largest error: legs {out["max_leg_error"]:.4f}, all {net.cells} cells '
          f'{out["max_cell_error"]:.4f} cycle')
    return 0


def cmd_analyze(args):
    gait = _gait(args)
    net = gait.network()
    print(f'Modes at the stand for {gait.name} ({args.legs} legs): leading eigenvalue of '
          'each U_jk, sorted by growth rate')
    print('  mode     pattern           growth rate   frequency (cycles/unit)  period')
    for m in modes(net):
        per = f'{1.0 / m.frequency:.3f}' if m.frequency > 0 else '-'
        mark = '  <- intended' if m.pattern == gait.pattern else ''
        print(f'  U{m.pattern.j},{m.pattern.k:<5} {m.pattern.name:<16} {m.growth_rate:+.6f}'
              f'     {m.frequency:.6f}                {per}{mark}')
    return 0


def _design_command(args, secondary=False):
    """The command line that reproduces a design (the ``source`` of a written entry)."""
    cmd = f'cpg design --legs {args.legs} --gait {args.gait} --seed {args.seed}'
    if secondary:
        flags = (('--extra', args.extra, None), ('--samples', args.samples, None),
                 ('--refine', args.refine, 3), ('--evaluations', args.evaluations, 300),
                 ('--bound', args.bound, None), ('--phi', args.phi, None))
    else:
        flags = (('--extra', args.extra, None), ('--threshold', args.threshold, 'auto'),
                 ('--samples', args.samples, None), ('--candidates', args.candidates, 6),
                 ('--bound', args.bound, None))
    for flag, value, default in flags:
        if value != default:
            text = ','.join(f'{v:g}' for v in value) if isinstance(value, tuple) else value
            cmd += f' {flag} {text}'
    return cmd


def _design_check(args, design_mod):
    """``--check``: the verification of a stored gait, without searching."""
    gait = _gait(args)
    net = gait.network()
    if isinstance(gait.pattern, SecondaryPattern):
        ver = design_mod.verify_secondary(net, gait.pattern, n_random=args.random,
                                          seed=args.seed)
        if ver is None:
            print(f'{gait.name}: no stable {gait.pattern.name} cycle from its seed')
            return 1
        print(f'{gait.name} ({args.legs} legs, Table 4 {gait.pattern.name}, stored phi '
              f'{gait.pattern.phi}) from {gait_library(args).path}; source: {gait.source}')
        print(f'cycle: period {ver.cycle.period:.4f}, phi {ver.pattern.phi:.4f}, largest '
              f'Floquet multiplier {ver.multiplier:.4f}, Table 4 relations within '
              f'{ver.fit:.1e} cycle, A_2 {ver.amplitude_ratio:.4f}, waveform difference '
              f'{ver.waveform_difference:.4f}')
        for r in [ver.seeded] + ver.random:
            print('  ' + design_mod.describe_start(r))
        same = float(circular_distance(ver.pattern.phi, gait.pattern.phi)) < design_mod.TOL
        print(f'seeded start {"reached" if ver.seeded.reached else "missed"} it; '
              f'{ver.random_reached}/{len(ver.random)} perturbed starts; phi '
              f'{"as" if same else "NOT as"} stored')
        return 0 if ver.reached and same else 1
    ver = design_mod.verify(net, gait.pattern, n_random=args.random, seed=args.seed)
    print(f'{gait.name} ({args.legs} legs, pattern {gait.pattern.name}) from '
          f'{gait_library(args).path}; source: {gait.source}')
    print(f'verification: {ver.duration:.0f} time units from each start (seed {args.seed})')
    for r in [ver.seeded] + ver.random:
        print('  ' + design_mod.describe_start(r))
    print(f'seeded start {"reached" if ver.seeded.reached else "missed"} {gait.pattern.name}; '
          f'{ver.random_reached}/{len(ver.random)} random starts reached it')
    return 0 if ver.seeded.reached else 1


def _design_secondary(args, design_mod, family, extra):
    """``cpg design`` for a Table 4 secondary gait."""
    if args.write:
        name = args.name or design_mod.gait_name(family)
        path = args.gaits_file or gait_mod.default_path()
        design_mod.check_writable(path, args.legs, name)
    try:
        res = design_mod.design_secondary(
            family, seed=args.seed, extra_terms=extra if args.extra else None,
            samples=args.samples or 100, refine=args.refine, evaluations=args.evaluations,
            bound=args.bound or design_mod.SECONDARY_BOUND, phi_range=args.phi,
            n_random=args.random, log=lambda msg: print(msg, flush=True))
    except design_mod.DesignError as exc:
        print(f'cpg design: {exc}')
        return 1
    print('\n'.join(design_mod.secondary_report(res)))
    if args.write:
        fields = {'pattern': family.name, 'phi': round(res.pattern.phi, 4),
                  **res.params.fields(), 'source': _design_command(args, secondary=True),
                  'note': design_mod.secondary_note(res)}
        how = design_mod.write_gait(path, args.legs, name, fields)
        print(f'{how} gait {name!r} for {args.legs} legs in {path}')
    return 0


def cmd_design(args):
    from cpg_ros.analysis import design as design_mod  # scipy.optimize only when designing
    if args.check:
        return _design_check(args, design_mod)
    n = args.legs // 2
    pattern = design_mod.resolve_target(n, args.gait)
    extra = design_mod.parse_extra(args.extra, pattern) if args.extra else ()
    if isinstance(pattern, SecondaryPattern):
        return _design_secondary(args, design_mod, pattern, extra)
    threshold = None if args.threshold == 'auto' else float(args.threshold)
    if args.write:
        name = args.name or design_mod.gait_name(pattern)
        path = args.gaits_file or gait_mod.default_path()
        design_mod.check_writable(path, args.legs, name)
    try:
        res = design_mod.design(n, pattern, seed=args.seed, extra_terms=extra,
                                samples=args.samples or 20000, candidates=args.candidates,
                                bound=args.bound or design_mod.COUPLING_BOUND,
                                threshold=threshold, n_random=args.random,
                                log=lambda msg: print(msg, flush=True))
    except design_mod.DesignError as exc:
        print(f'cpg design: {exc}')
        return 1
    print('\n'.join(design_mod.report(res)))
    if args.write:
        fields = {'pattern': pattern.name, **res.params.fields(),
                  'source': _design_command(args), 'note': design_mod.note(res)}
        how = design_mod.write_gait(path, args.legs, name, fields)
        print(f'{how} gait {name!r} for {args.legs} legs in {path}')
    return 0


def setup_gaits(p):
    add_common(p)


def setup_simulate(p):
    add_common(p, gait=True)
    p.add_argument('--duration', type=positive, default=3000.0,
                   help='model time units to simulate (default 3000)')
    p.add_argument('--json', action='store_true', help='print one JSON object')


def setup_analyze(p):
    add_common(p, gait=True)


def setup_design(p):
    add_common(p)
    p.add_argument('--gait', required=True,
                   help='target pattern, as `cpg gaits` names it (tripod, metachronal+, '
                   'u3_1-) or as a gait name (metachronal, wave_3, wave_3_minus)')
    p.add_argument('--seed', type=int, default=0, help='random seed (default 0)')
    p.add_argument('--write', action='store_true',
                   help='add the verified set to the gaits file under --legs')
    p.add_argument('--check', action='store_true',
                   help='no search: verify the stored gait --gait (period, amplitude, starts)')
    p.add_argument('--name', default=None, help='gait name to write (default from the pattern)')
    p.add_argument('--extra', default=None,
                   help='extra coupling orbits, comma-separated: M (one way i -> i+2M), '
                   'Mx (across, offset M), resonant (orbits the target does not feel)')
    p.add_argument('--threshold', type=_threshold, default='auto',
                   help='growth rate the target must exceed and the others stay below '
                   '(default auto: 0, or 0.004 if the target would grow slower than 0.002)')
    p.add_argument('--samples', type=_count, default=None,
                   help='random sets (default 20000; 100 for a Table 4 secondary gait, each '
                   'with its cycle)')
    p.add_argument('--candidates', type=_count, default=6,
                   help='candidates to simulate at most (default 6)')
    p.add_argument('--bound', type=positive, default=None,
                   help='largest |coupling strength| searched (default 0.03; 0.05 for a '
                   'secondary gait)')
    p.add_argument('--refine', type=_count, default=3,
                   help='secondary gait: sets refined by Nelder-Mead at most (default 3)')
    p.add_argument('--evaluations', type=_count, default=300,
                   help='secondary gait: cycles evaluated per refined set (default 300)')
    p.add_argument('--phi', type=_phi_range, default=None, metavar='LO,HI',
                   help="secondary gait: the second waveform's phase, its distance from 0 "
                   '(default 0.1,0.2 for the gallops, 0.15,0.35 for the canters)')
    p.add_argument('--random', type=_count, default=5,
                   help='random small starts simulated (default 5)')

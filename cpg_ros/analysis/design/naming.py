"""Names of designed gaits: the library (and ROS service) name of a target pattern."""

from cpg_ros.model.symmetry import (PATTERN_NAMES, SecondaryPattern, UnknownPattern,
                                    primary_patterns, secondary_patterns)


def gait_name(pattern):
    """The library (and ROS service) name of the gait that produces ``pattern``.

    Table names where the paper has them (Tables 1, 2; hop / walk for 2 legs) without the
    sign, ``_minus`` appended for the - variant; otherwise ``pronk`` (U00), ``pace`` (U01),
    ``wave_<j>`` (U_j1, left-right antiphase waves, §4.4) and ``inphase_wave_<j>`` (U_j0);
    a Table 4 secondary gait by its name, ``+`` dropped and ``-`` as ``_minus`` (``canter``,
    ``canter_minus``).
    """
    if isinstance(pattern, SecondaryPattern):
        name = pattern.name
        if name.endswith('-'):
            return name[:-1] + '_minus'
        return name.rstrip('+')
    named = PATTERN_NAMES.get(pattern.n_pairs, {})
    if (pattern.j, pattern.k) in named:
        base = named[(pattern.j, pattern.k)]
    elif pattern.j == 0:
        base = 'pronk' if pattern.k == 0 else 'pace'
    else:
        base = ('wave_' if pattern.k else 'inphase_wave_') + str(pattern.j)
    return base + ('_minus' if pattern.has_variants and pattern.sign < 0 else '')


def resolve_target(n_pairs, name):
    """A pattern from its name in ``cpg gaits`` (``tripod``, ``metachronal+``, ``u3_1-``) or
    its gait name (``metachronal``, ``wave_3``, ``wave_3_minus``), or for 4 legs a Table 4
    secondary gait (``transverse_gallop``, ``canter``, ``canter-``: the family, phi free);
    ``KeyError`` if none."""
    pats = primary_patterns(n_pairs) + secondary_patterns(n_pairs)
    for pat in pats:
        if name in (pat.name, gait_name(pat)):
            return pat
    known = ', '.join(f'{gait_name(p)} ({p.name})' for p in pats)
    raise UnknownPattern(f'no pattern {name!r} for {2 * n_pairs} legs (known: {known})')

"""Names of designed gaits: the library (and ROS service) name of a target pattern."""

from cpg_ros.model.symmetry import PATTERN_NAMES, UnknownPattern, primary_patterns


def gait_name(pattern):
    """The library (and ROS service) name of the gait that produces ``pattern``.

    Table names where the paper has them (Tables 1, 2; hop / walk for 2 legs) without the
    sign, ``_minus`` appended for the - variant; otherwise ``pronk`` (U00), ``pace`` (U01),
    ``wave_<j>`` (U_j1, left-right antiphase waves, §4.4) and ``inphase_wave_<j>`` (U_j0).
    """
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
    its gait name (``metachronal``, ``wave_3``, ``wave_3_minus``); ``KeyError`` if neither."""
    for pat in primary_patterns(n_pairs):
        if name in (pat.name, gait_name(pat)):
            return pat
    known = ', '.join(f'{gait_name(p)} ({p.name})' for p in primary_patterns(n_pairs))
    raise UnknownPattern(f'no primary pattern {name!r} for {2 * n_pairs} legs (known: {known})')

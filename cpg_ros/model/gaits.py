"""The gait library: parameter sets as data (``config/gaits.yaml``), validated on load.

For 4 legs the library holds the six sets of Table 5 of the paper and the secondary gaits of
Table 4 that ``cpg design`` found (their ``pattern`` a Table 4 name, with ``phi``: the phase
of the second waveform in the set's cycle); other leg counts hold sets found by
``cpg design``. ``stand`` (no oscillation, paper §6.1) is always available and is
not stored in the file.
"""

import math
import re
from dataclasses import dataclass, field


from cpg_ros.errors import CpgError
from cpg_ros.share import config_path, read_yaml
from cpg_ros.model.cells import PAPER_CELL, FitzHughNagumo
from cpg_ros.model.network import Coupling, Network, paper_couplings
from cpg_ros.model.symmetry import Pattern, SecondaryPattern, pattern_by_name

STAND = 'stand'   # §6.1: the trivial steady state, every cell at rest; always available
REQUIRED = ('pattern', 'c', 'alpha', 'beta', 'gamma', 'delta')
OPTIONAL = ('a', 'b', 'phi', 'source', 'note', 'extra_couplings')
COUPLING_FIELDS = ('offset', 'cross', 'x', 'y')
NAME_RE = re.compile(r'^[a-z][a-z0-9_]*$')


class GaitFileError(CpgError, ValueError):
    """A gaits file that cannot be used; the message names the file and the field."""


class UnknownGait(CpgError, KeyError):
    """No such gait in the library for that leg count; the message lists the known ones."""

    def __str__(self):
        return self.args[0] if self.args else ''


@dataclass(frozen=True)
class ParameterSet:
    """The numbers of eq. (14)-(15): the cell's a, b, c, the strengths (α, β) of the one-way
    coupling i -> i+2 and (γ, δ) of 2i-1 <-> 2i, and extra Γ-orbits (``Coupling``, §3)."""

    c: float
    alpha: float
    beta: float
    gamma: float
    delta: float
    extra_couplings: tuple = ()
    a: float = PAPER_CELL['a']
    b: float = PAPER_CELL['b']

    def cell(self):
        return FitzHughNagumo(self.a, self.b, self.c)

    def couplings(self):
        return paper_couplings(self.alpha, self.beta, self.gamma, self.delta) + list(
            self.extra_couplings)

    def network_for(self, n_pairs):
        return Network(n_pairs, self.cell(), self.couplings())

    def fields(self):
        """The numbers as fields of a gaits-file entry (a and b only where they differ from
        the paper's)."""
        out = {'c': self.c, 'alpha': self.alpha, 'beta': self.beta, 'gamma': self.gamma,
               'delta': self.delta}
        if (self.a, self.b) != (PAPER_CELL['a'], PAPER_CELL['b']):
            out.update(a=self.a, b=self.b)
        if self.extra_couplings:
            out['extra_couplings'] = [
                {'offset': t.offset, 'cross': t.cross, 'x': t.strength[0], 'y': t.strength[1]}
                for t in self.extra_couplings]
        return out


@dataclass(frozen=True, kw_only=True)
class Gait(ParameterSet):
    """A library entry: a parameter set with its name, leg count, pattern and origin."""

    name: str
    legs: int
    pattern: Pattern
    source: str = ''
    note: str = ''

    @property
    def n_pairs(self):
        return self.legs // 2

    def network(self):
        return self.network_for(self.n_pairs)

    def as_dict(self):
        """The entry as the gaits file holds it."""
        out = {'pattern': self.pattern.name, **self.fields()}
        if isinstance(self.pattern, SecondaryPattern):
            out['phi'] = self.pattern.phi
        if self.source:
            out['source'] = self.source
        if self.note:
            out['note'] = self.note
        return out


@dataclass
class GaitLibrary:
    path: str
    by_legs: dict = field(default_factory=dict)

    def leg_counts(self):
        return sorted(self.by_legs)

    def gaits(self, legs):
        """The gaits stored for ``legs`` legs, in file order (without ``stand``)."""
        return dict(self.by_legs.get(int(legs), {}))

    def names(self, legs):
        """Gait names for ``legs`` legs, file order, with ``stand`` last."""
        return list(self.gaits(legs)) + [STAND]

    def get(self, legs, name):
        gaits = self.by_legs.get(int(legs), {})
        if name not in gaits:
            known = ', '.join(self.names(legs))
            raise UnknownGait(f'no gait {name!r} for {legs} legs in {self.path} '
                              f'(available: {known})')
        return gaits[name]


def default_path():
    """``config/gaits.yaml`` of this package: the source tree's, else the installed share."""
    try:
        return str(config_path('gaits.yaml'))
    except CpgError as exc:
        raise GaitFileError(str(exc)) from None


def _number(path, where, key, value):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise GaitFileError(f'{path}: {where}: field {key!r} must be a number, got {value!r}')
    if not math.isfinite(value):
        raise GaitFileError(f'{path}: {where}: field {key!r} is not finite ({value!r})')
    return float(value)


def _legs_key(path, key):
    if isinstance(key, bool):
        raise GaitFileError(f'{path}: leg count {key!r} is not a whole number')
    try:
        legs = int(key)
    except (TypeError, ValueError):
        raise GaitFileError(f'{path}: leg count {key!r} is not a whole number') from None
    if str(legs) != str(key).strip() or legs < 2 or legs % 2:
        raise GaitFileError(f'{path}: leg count {key!r} must be an even whole number >= 2')
    return legs


def _coupling(path, where, i, entry, n_pairs):
    here = f'{where}: extra_couplings[{i}]'
    if not isinstance(entry, dict):
        raise GaitFileError(f'{path}: {here} must be a mapping, got {entry!r}')
    for key in entry:
        if key not in COUPLING_FIELDS:
            raise GaitFileError(f'{path}: {here}: unknown field {key!r} '
                                f'(known: {", ".join(COUPLING_FIELDS)})')
    for key in COUPLING_FIELDS:
        if key not in entry:
            raise GaitFileError(f'{path}: {here}: missing field {key!r}')
    offset, cross = entry['offset'], entry['cross']
    if isinstance(offset, bool) or not isinstance(offset, int):
        raise GaitFileError(f'{path}: {here}: field \'offset\' must be a whole number, '
                            f'got {offset!r}')
    if not isinstance(cross, bool):
        raise GaitFileError(f'{path}: {here}: field \'cross\' must be true or false, '
                            f'got {cross!r}')
    if not cross and offset % (2 * n_pairs) == 0:
        raise GaitFileError(f'{path}: {here}: offset {offset} on the same side connects '
                            'each cell to itself')
    return Coupling(offset, cross, (_number(path, here, 'x', entry['x']),
                                    _number(path, here, 'y', entry['y'])))


def _gait(path, legs, name, entry):
    where = f'legs {legs}: gait {name!r}'
    if not isinstance(name, str) or not NAME_RE.match(name):
        raise GaitFileError(f'{path}: legs {legs}: gait name {name!r} must match '
                            '[a-z][a-z0-9_]* (it becomes a ROS service name)')
    if name == STAND:
        raise GaitFileError(f'{path}: {where}: {STAND!r} is built in and cannot be redefined')
    if not isinstance(entry, dict):
        raise GaitFileError(f'{path}: {where} must be a mapping of fields, got {entry!r}')
    for key in entry:
        if key not in REQUIRED + OPTIONAL:
            raise GaitFileError(f'{path}: {where}: unknown field {key!r} '
                                f'(known: {", ".join(REQUIRED + OPTIONAL)})')
    for key in REQUIRED:
        if key not in entry:
            raise GaitFileError(f'{path}: {where}: missing field {key!r}')
    n_pairs = legs // 2
    try:
        pattern = pattern_by_name(n_pairs, str(entry['pattern']))
    except KeyError as exc:
        raise GaitFileError(f'{path}: {where}: field \'pattern\': {exc.args[0]}') from None
    if isinstance(pattern, SecondaryPattern):
        if 'phi' not in entry:
            raise GaitFileError(f'{path}: {where}: secondary gait {pattern.name!r} needs '
                                'field \'phi\' (the phase of its second waveform)')
        phi = _number(path, where, 'phi', entry['phi'])
        if not 0.0 <= phi < 1.0:
            raise GaitFileError(f'{path}: {where}: field \'phi\' must be in [0, 1), '
                                f'got {phi!r}')
        pattern = pattern.at(phi)
    elif 'phi' in entry:
        raise GaitFileError(f'{path}: {where}: field \'phi\' is for the secondary gaits '
                            f'of Table 4, not the primary pattern {pattern.name!r}')
    values = {k: _number(path, where, k, entry[k]) for k in REQUIRED[1:]}
    for k in ('a', 'b'):
        values[k] = _number(path, where, k, entry.get(k, PAPER_CELL[k]))
    if values['c'] == 0.0:
        raise GaitFileError(f'{path}: {where}: field \'c\' must not be 0 (eq. 14 divides by c)')
    extra = entry.get('extra_couplings', [])
    if not isinstance(extra, list):
        raise GaitFileError(f'{path}: {where}: field \'extra_couplings\' must be a list')
    couplings = tuple(_coupling(path, where, i, e, n_pairs) for i, e in enumerate(extra))
    for key in ('source', 'note'):
        if key in entry and not isinstance(entry[key], str):
            raise GaitFileError(f'{path}: {where}: field {key!r} must be text')
    return Gait(name=name, legs=legs, pattern=pattern, extra_couplings=couplings,
                source=entry.get('source', ''), note=entry.get('note', ''), **values)


def parse_library(data, path='<data>'):
    """Validate the parsed YAML document ``data`` and build a ``GaitLibrary``."""
    if not isinstance(data, dict) or 'legs' not in data:
        raise GaitFileError(f'{path}: expected a mapping with a top-level \'legs\' key')
    for key in data:
        if key != 'legs':
            raise GaitFileError(f'{path}: unknown top-level field {key!r} (known: legs)')
    if not isinstance(data['legs'], dict):
        raise GaitFileError(f'{path}: \'legs\' must map leg counts to gaits')
    lib = GaitLibrary(path=str(path))
    for key, gaits in data['legs'].items():
        legs = _legs_key(path, key)
        if not isinstance(gaits, dict) or not gaits:
            raise GaitFileError(f'{path}: legs {legs}: expected a mapping of gait names')
        lib.by_legs[legs] = {name: _gait(path, legs, name, entry)
                             for name, entry in gaits.items()}
    return lib


def load_library(path=None):
    """Load and validate a gaits file (default: the package's ``config/gaits.yaml``)."""
    path = str(path) if path else default_path()
    data = read_yaml(path, GaitFileError)
    return parse_library(data, path)

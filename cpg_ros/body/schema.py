"""The robot profile's error type and its declarative schema: tables of fields and one
validator.

A table is a tuple of ``Field`` (name, kind, range or choices, required, default,
description); ``validate`` checks one mapping of the YAML document against a table and
returns its values, converted, with the defaults filled in. Every message names the file,
the place in the document and the offending value::

    robots/x.yaml: gaits: walk: field 'duty': must be <= 0.95, got 1.5

Kinds (``Field.kind``):

- ``number``: a finite number, within ``lo`` .. ``hi``; ``positive``: > 0;
- ``integer``: a whole number within ``lo`` .. ``hi``;
- ``vector``: a list of ``size`` numbers (each ``positive`` if asked), a tuple;
- ``range``: a list of 2 numbers, the lower below the upper, a tuple;
- ``choice``: one of ``choices`` (a YAML true or false is never the number 1 or 0);
- ``name``: an identifier (joint, leg, gait and robot names);
- ``text``: a non-empty text;
- ``templates``: a list (of ``size`` entries, if given) of texts containing
  ``{placeholder}``;
- ``section``: a mapping checked against its own table ``fields`` (empty if absent);
- ``raw``: passed as it is, checked by the code that reads it (lists of legs, the gaits).
"""

import math
import re
from dataclasses import dataclass
from typing import Any, Optional, Tuple

from cpg_ros.errors import CpgError

NAME_RE = re.compile(r'^[A-Za-z_][A-Za-z0-9_]*$')


class ProfileError(CpgError, ValueError):
    """A robot profile that cannot be used; the message names the file, field and value."""


@dataclass(frozen=True)
class Field:
    name: str
    kind: str
    doc: str = ''
    required: bool = False
    default: Any = None
    lo: Optional[float] = None
    hi: Optional[float] = None
    positive: bool = False
    size: Optional[int] = None
    choices: Tuple = ()
    placeholder: str = ''
    fields: Tuple = ()          # a section's table


def fail(path, where, msg):
    raise ProfileError(f'{path}: {where}: {msg}')


def _number(path, where, f, value):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        fail(path, where, f'must be a number, got {value!r}')
    v = float(value)
    if not math.isfinite(v):
        fail(path, where, f'must be finite, got {value!r}')
    if f.positive and v <= 0.0:
        fail(path, where, f'must be > 0, got {value!r}')
    if f.lo is not None and v < f.lo:
        fail(path, where, f'must be >= {f.lo}, got {value!r}')
    if f.hi is not None and v > f.hi:
        fail(path, where, f'must be <= {f.hi}, got {value!r}')
    return v


def _integer(path, where, f, value):
    if (isinstance(value, bool) or not isinstance(value, int)
            or (f.lo is not None and value < f.lo) or (f.hi is not None and value > f.hi)):
        fail(path, where, f'must be a whole number in {f.lo}..{f.hi}, got {value!r}')
    return value


def _vector(path, where, f, value):
    if not isinstance(value, (list, tuple)) or len(value) != f.size:
        fail(path, where, f'must be a list of {f.size} numbers, got {value!r}')
    element = Field(f.name, 'number', positive=f.positive)
    return tuple(_number(path, f'{where}[{i}]', element, v) for i, v in enumerate(value))


def _range(path, where, f, value):
    lo, hi = _vector(path, where, Field(f.name, 'vector', size=2), value)
    if not lo < hi:
        fail(path, where, f'lower limit must be below the upper, got {value!r}')
    return lo, hi


def _choice(path, where, f, value):
    if isinstance(value, bool) or value not in f.choices:
        names = [str(c) for c in f.choices]
        which = ' or '.join(names) if len(names) == 2 else 'one of ' + ', '.join(names)
        fail(path, where, f'must be {which}, got {value!r}')
    return value


def _name(path, where, f, value):
    if not isinstance(value, str) or not NAME_RE.match(value):
        fail(path, where, f'must be an identifier, got {value!r}')
    return value


def _text(path, where, f, value):
    if not isinstance(value, str) or not value:
        fail(path, where, f'must be a non-empty text, got {value!r}')
    return value


def _templates(path, where, f, value):
    key = '{' + f.placeholder + '}'
    if not isinstance(value, list) or not value or (
            f.size is not None and len(value) != f.size) or not all(
            isinstance(v, str) and key in v for v in value):
        count = f'{f.size} names' if f.size is not None else 'names'
        fail(path, where, f'must list {count} each containing {key}, got {value!r}')
    return list(value)


def _raw(path, where, f, value):
    return value


CHECKS = {'number': _number, 'integer': _integer, 'vector': _vector, 'range': _range,
          'choice': _choice, 'name': _name, 'text': _text, 'templates': _templates,
          'raw': _raw}


def check(path, where, f, value):
    """``value`` of the field ``f`` at ``where``, checked and converted."""
    return CHECKS[f.kind](path, where, f, value)


def mapping(path, where, entry, table):
    """``entry`` must be a mapping of the table's fields only."""
    if not isinstance(entry, dict):
        fail(path, where, f'must be a mapping, got {entry!r}')
    known = [f.name for f in table]
    for key in entry:
        if key not in known:
            fail(path, where, f'unknown field {key!r} (known: {", ".join(known)})')
    return entry


def require(path, where, entry, table):
    """``entry`` must be a mapping of the table's fields, with every required one."""
    mapping(path, where, entry, table)
    for f in table:
        if f.required and f.name not in entry:
            fail(path, where, f'missing field {f.name!r}')
    return entry


def validate(path, where, entry, table, prefix=None, base=None):
    """The values of the mapping ``entry`` (at ``where`` in the document) against
    ``table``: each given field checked, else ``base``'s value (a dict of defaults, e.g. a
    gait's from the shaping defaults), else the field's default; a missing required field
    is an error. Values are found at ``<prefix>: field <name>`` (``field <name>`` without
    a prefix). A section left empty (``None``) is an empty mapping."""
    entry = {} if entry is None else entry
    mapping(path, where, entry, table)
    base = base or {}
    out = {}
    for f in table:
        here = f'{prefix}: field {f.name!r}' if prefix else f'field {f.name!r}'
        if f.kind == 'section':
            inner = f'{prefix}: {f.name}' if prefix else f.name
            if f.required and f.name not in entry:
                fail(path, where, f'missing field {f.name!r}')
            out[f.name] = validate(path, here, entry.get(f.name), f.fields, inner)
        elif f.name in entry:
            out[f.name] = check(path, here, f, entry[f.name])
        elif f.name in base:
            out[f.name] = base[f.name]
        elif f.required:
            fail(path, where, f'missing field {f.name!r}')
        else:
            out[f.name] = f.default
    return out


def given(values):
    """The entries of validated ``values`` that are not None (fields without a default
    that the document does not give)."""
    return {k: v for k, v in values.items() if v is not None}

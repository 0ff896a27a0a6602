"""Declared parameters of the nodes, after ``joint_state_publisher``: every parameter with a
``ParameterDescriptor`` (description, type, range, read-only), which rclpy enforces itself at
start and for every change at run time, and an extra ``check`` for what a descriptor cannot
say (a gait the library has, distinct leg names)."""

import math
from dataclasses import dataclass
from typing import Callable, Optional

from rcl_interfaces.msg import (FloatingPointRange, IntegerRange, ParameterDescriptor,
                                ParameterType)
from rclpy.exceptions import InvalidParameterTypeException, InvalidParameterValueException

from cpg_ros.errors import CpgError

_TYPES = {bool: ParameterType.PARAMETER_BOOL, int: ParameterType.PARAMETER_INTEGER,
          float: ParameterType.PARAMETER_DOUBLE, str: ParameterType.PARAMETER_STRING,
          list: ParameterType.PARAMETER_STRING_ARRAY}
_KIND = {bool: 'true or false', int: 'a whole number', float: 'a number (e.g. 3.0)',
         str: 'a string', list: 'a list of strings'}


class ConfigError(CpgError, ValueError):
    """A parameter value a node cannot run with; the message names it."""


@dataclass(frozen=True)
class Spec:
    """One parameter: its default (whose Python type is the parameter's), what it is, the
    closed range [lo, hi] of a number, whether it is read-only, and an extra ``check``
    (value -> reason or '')."""

    name: str
    default: object
    description: str
    lo: Optional[float] = None
    hi: Optional[float] = None
    read_only: bool = False
    constraints: str = ''
    check: Optional[Callable] = None
    step: int = 0

    @property
    def kind(self):
        return type(self.default)

    def descriptor(self):
        d = ParameterDescriptor(description=self.description, type=_TYPES[self.kind],
                                read_only=self.read_only)
        text = self.constraints
        if self.lo is not None:
            if self.kind is int:
                d.integer_range = [IntegerRange(from_value=int(self.lo), to_value=int(self.hi),
                                                step=self.step)]
            else:
                d.floating_point_range = [FloatingPointRange(
                    from_value=float(self.lo), to_value=float(self.hi), step=0.0)]
            text = text or f'{self.lo:g} to {self.hi:g}'
        d.additional_constraints = text
        return d

    def __post_init__(self):
        # a number's range is what makes rclpy refuse NaN and the infinities
        if self.kind in (int, float) and (self.lo is None or self.hi is None):
            raise ValueError(f'parameter {self.name}: a number needs its range [lo, hi]')

    def reason(self, value):
        """Why ``value`` is refused, naming it, or '': the descriptor's rules said in words
        (rclpy's own refusal does not name an override), then the ``check``."""
        kind = self.kind
        if kind in (int, float):
            if isinstance(value, bool) or not isinstance(value, (int, float)) or (
                    kind is int and not isinstance(value, int)):
                return f'parameter {self.name}={value!r} must be {_KIND[kind]}'
            if not math.isfinite(value):
                return f'parameter {self.name}={value!r} must be finite'
            if not self.lo <= value <= self.hi:
                return f'parameter {self.name}={value!r} is outside {self.lo:g}..{self.hi:g}'
        elif kind is list:
            if not isinstance(value, (list, tuple)) or not all(isinstance(v, str)
                                                               for v in value):
                return f'parameter {self.name}={value!r} must be {_KIND[kind]}'
        elif not isinstance(value, kind):
            return f'parameter {self.name}={value!r} must be {_KIND[kind]}'
        return self.checked(value)

    def checked(self, value):
        """The ``check`` of a value that passed the descriptor: the reason, or ''."""
        return self.check(value) if self.check is not None else ''


def _override(node, name):
    """The start value given for ``name``, whose declaration rclpy refused (leaving it
    undeclared): declared again, dynamically typed and without a range, it is taken as it
    is."""
    return node.declare_parameter(name, None, ParameterDescriptor(dynamic_typing=True)).value


def declare(node, specs):
    """Declare every spec on ``node`` and check the values it starts with; returns name ->
    value. ``ConfigError`` (naming the value) for an override of the wrong type, outside its
    range, or refused by its check."""
    values = {}
    for spec in specs:
        try:
            values[spec.name] = node.declare_parameter(spec.name, spec.default,
                                                       spec.descriptor()).value
        except (InvalidParameterTypeException, InvalidParameterValueException) as exc:
            value = _override(node, spec.name)
            raise ConfigError(spec.reason(value) or f'parameter {spec.name}={value!r}: '
                              f'{exc}') from None
        reason = spec.checked(values[spec.name])
        if reason:
            raise ConfigError(reason)
    return values


def refusal(specs, params):
    """For a parameter change: the reason to refuse it, or '' to accept. rclpy has already
    refused a change of a read-only parameter, of the wrong type or outside its range (the
    callback is not called for those): what is left are the checks."""
    by_name = {s.name: s for s in specs}
    for p in params:
        spec = by_name.get(p.name)
        reason = spec.checked(p.value) if spec is not None else ''
        if reason:
            return reason
    return ''

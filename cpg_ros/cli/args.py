"""What the subcommands of ``cpg`` share: the command's own error, the argparse types of
their numbers and files, the common arguments (``--legs``, ``--gaits-file``) and the gait
library those name."""

import argparse

import numpy as np

from cpg_ros.errors import CpgError
from cpg_ros.model import gaits as gait_mod
from cpg_ros.model.legs import MAX_LEGS, MIN_LEGS


class CliError(CpgError):
    pass


def number(kind, lo=None, strict=False, also=()):
    """An argparse type: a ``kind`` (int or float) number, finite, ``> lo`` (``strict``) or
    ``>= lo``; the words in ``also`` pass as they are."""
    what = 'a whole number' if kind is int else 'a number'
    bound = '' if lo is None else f' {">" if strict else ">="} {lo:g}'
    if strict and lo == 0:
        what, bound = ('a positive whole number' if kind is int else 'a positive number'), ''
    words = ''.join(f'{w} or ' for w in also)

    def parse(value):
        if value in also:
            return value
        try:
            v = kind(value)
        except ValueError:
            raise argparse.ArgumentTypeError(f'expected {words}{what}, got {value!r}') from None
        if not np.isfinite(v) or (lo is not None and (v <= lo if strict else v < lo)):
            raise argparse.ArgumentTypeError(f'expected {words}{what}{bound}, got {value!r}')
        return v
    return parse


positive = number(float, 0.0, strict=True)


def leg_count(value):
    legs = number(int, MIN_LEGS)(value)
    if legs % 2 or legs > MAX_LEGS:
        raise argparse.ArgumentTypeError(f'legs must be even and in {MIN_LEGS}..{MAX_LEGS}, '
                                         f'got {legs}')
    return legs


def gait_library(args):
    return gait_mod.load_library(getattr(args, 'gaits_file', None))


def out_png(value):
    import os
    folder = os.path.dirname(os.path.abspath(value))
    if not os.path.isdir(folder):
        raise argparse.ArgumentTypeError(f'no directory {folder} for {value!r}')
    if not value.lower().endswith(('.png', '.pdf', '.svg')):
        raise argparse.ArgumentTypeError(f'{value!r}: the file name must end in .png, .pdf '
                                         'or .svg')
    return value


def add_common(p, gait=False):
    p.add_argument('--legs', type=leg_count, default=4, help='number of legs (even, default 4)')
    p.add_argument('--gaits-file', default=None, help='gait library (default: the package\'s)')
    if gait:
        p.add_argument('--gait', required=True, help='gait name from the library')

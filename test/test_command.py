"""The body velocity command's bounds (``body/command.py``), which ``cpg_node``'s
``cmd_vel`` and ``cpg sim --cmd-vel`` both apply."""

import math

import pytest

from cpg_ros.body.command import refusal


@pytest.mark.parametrize('vx, vy, wz', [
    (0.0, 0.0, 0.0), (-0.2, 0.1, 0.5), (10.0, 0.0, 0.0), (6.0, -8.0, 0.0), (0.0, 0.0, -20.0),
])
def test_commands_within_the_bounds_are_taken(vx, vy, wz):
    assert refusal(vx, vy, wz) == ''


@pytest.mark.parametrize('vx, vy, wz, words', [
    (math.nan, 0.0, 0.0, 'not finite'),
    (0.0, -math.inf, 0.0, 'not finite'),
    (0.0, 0.0, math.inf, 'not finite'),
    (8.0, 8.0, 0.0, 'speed 11.3137 m/s, faster than 10 m/s'),    # each part within 10
    (0.0, -10.5, 0.0, 'speed 10.5 m/s'),
    (0.1, 0.0, -25.0, 'turn rate 25 rad/s, faster than 20 rad/s'),
])
def test_commands_beyond_the_bounds_are_refused_with_the_reason(vx, vy, wz, words):
    assert words in refusal(vx, vy, wz)

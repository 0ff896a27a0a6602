"""The body velocity command (vx forward, vy sideways, m/s; wz the turn rate, rad/s), as
``cpg_node``'s ``cmd_vel`` and ``cpg sim --cmd-vel`` take it: a command that is not finite,
or absurd, is refused. The bounds are on the speed (vx, vy as a vector, whatever the
direction) and the turn rate; the output stage clamps the step to the legs' reach far below
them."""

import math

MAX_SPEED = 10.0   # m/s
MAX_TURN = 20.0    # rad/s


def refusal(vx, vy, wz):
    """Why the command (vx, vy, wz) is refused, or '' to take it."""
    if not all(math.isfinite(v) for v in (vx, vy, wz)):
        return 'not finite'
    speed = math.hypot(vx, vy)
    if speed > MAX_SPEED:
        return f'speed {speed:g} m/s, faster than {MAX_SPEED:g} m/s'
    if abs(wz) > MAX_TURN:
        return f'turn rate {abs(wz):g} rad/s, faster than {MAX_TURN:g} rad/s'
    return ''

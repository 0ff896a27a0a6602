"""The ground and what else the simulated world does to the robot besides the floor.

``Terrain``: what the ground is, as data (the generated model is built with it):

- ``slope`` (deg, + uphill along the start heading +x) and ``cross_slope`` (deg, + the
  left side higher) tilt gravity rather than the floor: the floor frame stays MuJoCo's
  world frame, so positions, speeds and headings are measured along the ground, and blocks
  and steps sit on the slope like on a flat floor. (An infinite rigid plane under tilted
  gravity is the same mechanics as a tilted plane under vertical gravity.) ``World.imu``
  reports the orientation against gravity, as a real IMU does.
- ``blocks``: (lowest, highest) m: boxes scattered on the floor ahead of the start
  (``blocks_from`` .. ``blocks_to`` m along x, ``blocks_width`` m across), each 0.12 to
  0.3 m square, turned at random, ``blocks_cover`` of that area covered on average, the
  heights uniform in the range; seeded (``blocks_seed``), so a run repeats.
- ``step_down`` (m): the robot starts on a platform that ends ``step_at`` m ahead, the
  floor beyond it that much lower.
- ``friction``: the ground's sliding friction coefficient (the model's 0.8 by default).

``Pushes``: body velocity changes (m/s, in the trunk's heading frame: forward, left) added
at given times, what ``simulate`` applies; ``payload``: kg added on the trunk (a body
welded on its top, no collision).

The text helpers give the MJCF pieces ``model.mjcf`` puts in: ``gravity``, ``geoms``
(the terrain's boxes, named ``terrain_*``: ``World`` counts them as ground), ``payload``.
"""

import math
from dataclasses import dataclass, field
from typing import Optional, Tuple

import numpy as np

GRAVITY = 9.81
GROUND_PREFIX = 'terrain_'


@dataclass(frozen=True)
class Terrain:
    """The ground (see the module docstring); the defaults: flat, the model's friction."""

    slope: float = 0.0
    cross_slope: float = 0.0
    blocks: Optional[Tuple[float, float]] = None
    blocks_seed: int = 0
    blocks_from: float = 0.45
    blocks_to: float = 6.0
    blocks_width: float = 1.0
    blocks_cover: float = 0.35
    step_down: float = 0.0
    step_at: float = 0.6
    friction: Optional[float] = None

    def __post_init__(self):
        for name in ('slope', 'cross_slope'):
            v = getattr(self, name)
            if not (math.isfinite(v) and abs(v) < 60.0):
                raise ValueError(f'terrain: {name} must be within +-60 deg, got {v!r}')
        if self.blocks is not None:
            lo, hi = self.blocks
            if not (0.0 < lo <= hi < 0.5):
                raise ValueError(f'terrain: blocks (lowest, highest) in (0, 0.5) m, got '
                                 f'{self.blocks!r}')
        if not (math.isfinite(self.step_down) and 0.0 <= self.step_down < 0.5):
            raise ValueError(f'terrain: step_down in [0, 0.5) m, got {self.step_down!r}')
        if self.friction is not None and not (self.friction > 0.0):
            raise ValueError(f'terrain: friction must be > 0, got {self.friction!r}')

    @property
    def flat(self):
        return (self.slope == 0.0 and self.cross_slope == 0.0 and self.blocks is None
                and self.step_down == 0.0)

    def gravity(self):
        """Gravity in the floor frame (m/s^2)."""
        s, c = math.radians(self.slope), math.radians(self.cross_slope)
        return -GRAVITY * np.array([math.sin(s), math.cos(s) * math.sin(c),
                                    math.cos(s) * math.cos(c)])

    def start_height(self):
        """The ground's height under the robot at the start (m)."""
        return self.step_down

    def boxes(self):
        """The terrain's boxes: a list of (name, centre (3,), half sizes (3,), yaw rad)."""
        out = []
        if self.step_down > 0.0:
            h = 0.5 * self.step_down
            out.append((f'{GROUND_PREFIX}platform', (self.step_at - 5.0, 0.0, h),
                        (5.0, 5.0, h), 0.0))
        if self.blocks is not None:
            rng = np.random.default_rng(self.blocks_seed)
            lo, hi = self.blocks
            length = self.blocks_to - self.blocks_from
            mean_area = 0.21 ** 2          # of a side uniform in [0.12, 0.3]
            count = int(round(self.blocks_cover * length * self.blocks_width / mean_area))
            for k in range(count):
                x = self.blocks_from + length * rng.random()
                y = self.blocks_width * (rng.random() - 0.5)
                a, b = rng.uniform(0.12, 0.3, size=2)
                height = rng.uniform(lo, hi)
                yaw = rng.uniform(0.0, math.pi)
                out.append((f'{GROUND_PREFIX}block_{k}', (x, y, 0.5 * height),
                            (0.5 * a, 0.5 * b, 0.5 * height), yaw))
        return out


def gravity_text(terrain):
    return ' '.join(f'{v:.9g}' for v in terrain.gravity())


def geoms(terrain, friction):
    """The terrain's boxes as MJCF geoms (ground: they collide with the robot only)."""
    rows = []
    for name, c, half, yaw in terrain.boxes():
        q = (math.cos(0.5 * yaw), 0.0, 0.0, math.sin(0.5 * yaw))
        rows.append(f'    <geom name="{name}" type="box" pos="{c[0]:.6g} {c[1]:.6g} '
                    f'{c[2]:.6g}" size="{half[0]:.6g} {half[1]:.6g} {half[2]:.6g}" '
                    f'quat="{q[0]:.6g} 0 0 {q[3]:.6g}" contype="0" conaffinity="1" '
                    f'friction="{friction:g} 0.02 0.01" rgba="0.55 0.45 0.35 1"/>')
    return '\n'.join(rows)


def payload_body(kg, trunk_size):
    """A body of ``kg`` on the trunk's top (a 0.2 x 0.1 x 0.04 m box's inertia)."""
    size = (0.2, 0.1, 0.04)
    i = (kg / 12.0 * (size[1] ** 2 + size[2] ** 2), kg / 12.0 * (size[0] ** 2 + size[2] ** 2),
         kg / 12.0 * (size[0] ** 2 + size[1] ** 2))
    z = 0.5 * trunk_size[2] + 0.5 * size[2]
    return (f'      <body name="payload" pos="0 0 {z:.6g}">\n'
            f'        <inertial pos="0 0 0" mass="{kg:.6g}" diaginertia="{i[0]:.6g} '
            f'{i[1]:.6g} {i[2]:.6g}"/>\n'
            f'        <geom type="box" size="0.1 0.05 0.02" contype="0" conaffinity="0" '
            f'density="0" rgba="0.8 0.3 0.2 1"/>\n'
            f'      </body>')


@dataclass(frozen=True)
class Pushes:
    """Body velocity changes: ((t s, forward m/s, left m/s), ...), in time order."""

    events: Tuple[Tuple[float, float, float], ...] = field(default_factory=tuple)

    def __post_init__(self):
        ev = tuple(sorted((float(t), float(vx), float(vy)) for t, vx, vy in self.events))
        if not all(math.isfinite(v) for e in ev for v in e):
            raise ValueError(f'pushes: not finite: {self.events!r}')
        object.__setattr__(self, 'events', ev)

    @classmethod
    def repeated(cls, vx, vy, times):
        return cls(tuple((t, vx, vy) for t in times))

"""The picture of a simulated run (``cpg sim --png``): the robot rendered at a few instants
along its path, above a footfall diagram measured from the foot contacts.

* The frames: MuJoCo's own renderer, offscreen through EGL (``mujoco.egl``, whatever
  ``MUJOCO_GL`` says; OSMesa is not used), one camera looking at the whole path from the
  side and above; the robot at every snapshot in one scene (``mjv_addGeoms``), the earlier
  ones paler, the last one solid.
* The footfall diagram: per leg a bar where its foot touches the floor (measured contacts,
  not the commanded stance), over the last strides of the run, legs laid out as in Tables
  1-2 of the paper (front pair on top, left | right), as ``cpg plot`` draws the commanded
  stance.

mujoco's EGL context and matplotlib (Agg) are imported here only, when a picture is made.
``RenderError`` (a ``CpgError``) says in one line why offscreen rendering failed.
"""

import numpy as np

from cpg_ros.errors import CpgError
from cpg_ros.model.legs import short_name


class RenderError(CpgError):
    """Offscreen rendering is not available (no EGL)."""


def egl_context(width, height):
    """An EGL OpenGL context made current, or ``RenderError``."""
    try:
        from mujoco.egl import GLContext
        ctx = GLContext(width, height)
        ctx.make_current()
    except Exception as exc:  # noqa: BLE001 - any failure of the platform: one line
        raise RenderError(f'cannot render offscreen with EGL: {type(exc).__name__}: '
                          f'{exc}'.strip()) from None
    return ctx


def egl_available():
    """(True, '') if an EGL context can be made here, else (False, the reason)."""
    try:
        ctx = egl_context(64, 64)
    except RenderError as exc:
        return False, str(exc)
    ctx.free()
    return True, ''


def _camera(mujoco, pos, length, width, aspect):
    """A free camera seeing the base positions ``pos`` (k, 3) with a robot ``length`` long
    and ``width`` wide about each, from the side (-y) and above."""
    cam = mujoco.MjvCamera()
    lo, hi = pos.min(axis=0), pos.max(axis=0)
    centre = 0.5 * (lo + hi)
    span = max(hi[0] - lo[0] + length, 1.5 * (hi[1] - lo[1] + width))
    extent = max(length, width)
    cam.lookat[:] = (centre[0], centre[1], 0.3 * centre[2])
    cam.azimuth = 90.0
    cam.elevation = -30.0
    half = np.radians(22.5)                     # MuJoCo's default vertical field of view
    horizontal = np.arctan(np.tan(half) * aspect)
    cam.distance = 0.6 * span / np.tan(horizontal) + 0.25 * extent
    return cam


def robot_size(profile):
    """The robot's length and width on the ground (m): its trunk's or its stance feet's,
    the larger."""
    body = profile.body
    feet = body.stance_feet(profile.shaping.default)
    pad = 2.0 * body.foot_radius
    return (max(body.trunk.size[0], float(np.ptp(feet[:, 0])) + pad),
            max(body.trunk.size[1], float(np.ptp(feet[:, 1])) + pad))


def choose(snapshots, root, spacing, most=6):
    """Of the snapshots (t, qpos), the last and, going back, each one at least
    ``spacing`` metres (base position) from the one chosen after it, ``most`` at most; if
    the robot hardly moved, ``most // 2`` spread evenly in time."""
    pos = [np.asarray(q[root:root + 2]) for _, q in snapshots]
    chosen = [len(snapshots) - 1]
    for i in range(len(snapshots) - 2, -1, -1):
        if len(chosen) == most:
            break
        if np.hypot(*(pos[i] - pos[chosen[-1]])) >= spacing:
            chosen.append(i)
    if len(chosen) < 3:
        k = max(2, most // 2)
        chosen = sorted({int(round(x)) for x in np.linspace(0, len(snapshots) - 1, k)})
    return [snapshots[i] for i in sorted(chosen)]


def frames(profile, snapshots, width=1200, height=360):
    """An RGB image (height, width, 3) of the robot at each snapshot (t, qpos), earlier
    ones paler, and the snapshots drawn (those ``choose`` keeps, spaced by about the
    robot's length)."""
    import mujoco
    from cpg_ros.sim.world import World
    if not snapshots:
        raise ValueError('no snapshots to render')
    ctx = egl_context(width, height)
    try:
        world = World(profile)
        m = world.model
        m.vis.global_.offwidth = max(m.vis.global_.offwidth, width)
        m.vis.global_.offheight = max(m.vis.global_.offheight, height)
        d = mujoco.MjData(m)
        con = mujoco.MjrContext(m, mujoco.mjtFontScale.mjFONTSCALE_100)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, con)
        scn = mujoco.MjvScene(m, maxgeom=max(2000, (len(snapshots) + 1) * (m.ngeom + 10)))
        opt = mujoco.MjvOption()
        pert = mujoco.MjvPerturb()
        r = world.root_q
        length, wide = robot_size(profile)
        snapshots = choose(snapshots, r, 1.15 * length)
        pos = np.array([q[r:r + 3] for _, q in snapshots])
        cam = _camera(mujoco, pos, length, wide, width / height)
        d.qpos[:] = snapshots[-1][1]
        mujoco.mj_forward(m, d)
        mujoco.mjv_updateScene(m, d, opt, pert, cam, mujoco.mjtCatBit.mjCAT_ALL, scn)
        k = len(snapshots)
        for i, (_, q) in enumerate(snapshots[:-1]):
            first = scn.ngeom
            d.qpos[:] = q
            mujoco.mj_forward(m, d)
            mujoco.mjv_addGeoms(m, d, opt, pert, mujoco.mjtCatBit.mjCAT_DYNAMIC, scn)
            alpha = 0.25 + 0.5 * (i + 1) / k
            for g in range(first, scn.ngeom):
                scn.geoms[g].rgba[3] = alpha
        rect = mujoco.MjrRect(0, 0, width, height)
        mujoco.mjr_render(rect, scn, con)
        img = np.zeros((height, width, 3), dtype=np.uint8)
        mujoco.mjr_readPixels(img, None, rect, con)
        con.free()
    finally:
        ctx.free()
    return np.flipud(img), snapshots


def _intervals(t, on):
    """(start, end) times where ``on`` is true."""
    on = np.asarray(on, dtype=bool)
    edges = np.flatnonzero(np.diff(on.astype(np.int8)))
    starts = [t[0]] if on[0] else []
    ends = []
    for e in edges:
        mid = 0.5 * (t[e] + t[e + 1])
        (ends if on[e] else starts).append(mid)
    if on[-1]:
        ends.append(t[-1])
    return list(zip(starts, ends))


def footfall(fig, spec, profile, t, contact, t0, t1, stride):
    """The footfall diagram in the gridspec cell ``spec``: contact bars per leg between
    t0 and t1 (s), legs as in Tables 1-2, dotted lines every stride."""
    from matplotlib import colormaps
    legs = profile.body.n_legs
    pairs = legs // 2
    cmap = colormaps['tab10' if legs <= 10 else 'tab20']
    keep = (t >= t0) & (t <= t1)
    tk = t[keep]
    grid = spec.subgridspec(pairs, 2, hspace=0.12 if pairs <= 6 else 0.0, wspace=0.08)
    names = [short_name(n) for n in profile.body.leg_names()]
    for row, p in enumerate(reversed(range(pairs))):
        for col in (0, 1):
            leg = 2 * p + col
            ax = fig.add_subplot(grid[row, col])
            for a, b in _intervals(tk, contact[keep, leg]):
                ax.axvspan(a, b, color=cmap(leg % cmap.N), alpha=0.9, lw=0)
            ax.set_xlim(t0, t1)
            ax.set_ylim(0, 1)
            ax.set_yticks([])
            s = t0 + stride
            while s < t1:
                ax.axvline(s, color='k', lw=0.8, ls=':', zorder=3)
                s += stride
            ax.set_ylabel(names[leg], rotation=0, ha='right', va='center',
                          fontsize=9 if pairs <= 6 else 6)
            if row < pairs - 1:
                ax.set_xticks([])
            else:
                ax.set_xlabel('time (s); dotted: strides', fontsize=9)
                ax.tick_params(labelsize=8)
            if row == 0:
                ax.set_title(('left' if col == 0 else 'right')
                             + ' legs (foot on the ground = coloured)', fontsize=9)


def picture(profile, result, out, strides=3.0, width=1200, height=360):
    """Write the picture of ``result`` (the ``RunMetrics`` of ``simulate(...,
    record=True, snapshots=...)``) to ``out``: the rendered frames above the footfall
    diagram of the last ``strides``."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    img, shown = frames(profile, result.snapshots, width, height)
    t, contact = result.trace.t, result.trace.contact
    f = result.stride_frequency
    t1 = float(t[-1])
    t0 = max(0.0, t1 - strides / f)
    pairs = profile.body.n_legs // 2
    bars = max(1.6, min(0.3 * pairs, 0.13 * pairs + 1.2))
    w_in = 11.0
    img_h = w_in * 0.88 * height / width
    fig = Figure(figsize=(w_in, img_h + bars + 1.6), dpi=100)
    FigureCanvasAgg(fig)
    total = img_h + bars + 1.6
    outer = fig.add_gridspec(2, 1, height_ratios=[img_h, bars], hspace=0.25, left=0.1,
                             right=0.98, top=1.0 - 0.75 / total, bottom=0.5 / total)
    ax = fig.add_subplot(outer[0])
    ax.imshow(img)
    ax.set_axis_off()
    times = ', '.join(f'{s:.1f}' for s, _ in shown)
    ax.set_title(f'rendered at t = {times} s (earlier paler)', fontsize=9)
    footfall(fig, outer[1], profile, t, contact, t0, t1, 1.0 / f)
    fell = f'fell at {result.fell_at:.2f} s' if result.fell else 'no fall'
    fig.suptitle(f'{profile.name}, {result.gait} at {f:g} strides/s: '
                 f'{result.speed:.3f} m/s = {result.bl_per_stride:.2f} body lengths a '
                 f'stride, heading {result.heading_drift:+.1f} deg, {fell}', fontsize=10)
    fig.savefig(out)
    return out


def snapshot_times(seconds, every=0.25):
    """Times (s) at which to keep the state for the frames: every ``every`` seconds and
    the end (``frames`` picks among them)."""
    n = max(2, int(np.floor(seconds / every)) + 1)
    times = [float(x) for x in np.arange(n) * every if x < seconds - 1e-9]
    return times + [float(seconds)]

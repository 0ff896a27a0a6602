"""Touch-down and lift-off from load, in the legs' phases.

Each leg's phase is the network's plus an offset delta (cycles, 0 <= delta <= ``max_offset``)
that the ground's events set and that returns to 0 in stance, so the network keeps the
legs' coordination and an event is a local, transient correction:

- a foot that lands early (``stance_height.landed``: loaded in the last
  ``touchdown_window`` of its swing, at least ``landing_min`` above the ground the other
  feet stand on) skips ``touchdown`` of the rest of the swing: its phase runs at
  ``advance_rate`` times the network's until it reaches the touch-down (phase resetting at
  touch-down, Aoi et al. 2013, made continuous so the foot target does not jump);
- a foot unloaded (below ``contact_off``) in the last ``liftoff_window`` cycles of its
  stance skips ``liftoff`` of the rest of it the same way (the unloading that triggers the
  swing in Ekeberg's and Righetti & Ijspeert's rules);
- in swing, a leg ahead of the network gives up ``phase_relax`` of the network's rate
  until its offset is gone: the offset returns through the air, where the swing's
  timing moves no foot on the ground (in stance, a phase running off the network's rate
  would drag the foot against the ground: the stance path is drawn at the stride's
  speed).

The decisions are taken once a batch, from the measured contacts and the legs' phases at
the end of the previous batch (when they were measured); the batch's phases follow in
closed form (vectorised, no loop over samples). The phases never run backward
(``phase_relax`` < 1).
"""

import numpy as np


class PhaseEvents:
    """The legs' phase offsets (see the module docstring)."""

    def __init__(self, legs):
        self.legs = int(legs)
        self.reset()

    def reset(self):
        self.delta = np.zeros(self.legs)       # cycles ahead of the network
        self.pending = np.zeros(self.legs)     # cycles still to skip
        self.phi_last = None                   # the network's phases at the last sample
        self.psi_last = None                   # the legs' phases there
        self.events = np.zeros(self.legs, dtype=np.int8)  # +1 landed, -1 lifted: last begin

    def begin(self, contact, landed, duty, gains):
        """Decide this batch's events from ``contact`` (legs,) (1, 0, -1 unknown), the
        feet that ``landed`` early (legs,) bool, and the duty factor."""
        self.events[:] = 0
        if self.psi_last is None:
            return
        psi = np.mod(self.psi_last, 1.0)
        swing = psi >= duty
        idle = self.pending <= 1e-9
        room = np.maximum(gains.max_offset - self.delta, 0.0)
        land = idle & swing & landed
        lift = (idle & ~swing & (contact == 0) & (psi >= duty - gains.liftoff_window))
        want = np.where(land, gains.touchdown * (1.0 - psi),
                        np.where(lift, gains.liftoff * (duty - psi), 0.0))
        self.pending = np.where(idle, np.minimum(want, room), self.pending)
        self.events = np.where(land & (want > 0), 1, np.where(lift & (want > 0), -1, 0)
                               ).astype(np.int8)

    def apply(self, phi, rate, duty, gains):
        """The legs' phases and rates (n, legs) from the network's ``phi``, ``rate``."""
        n = phi.shape[0]
        if n == 0:
            return phi, rate
        last = phi[0] if self.phi_last is None else self.phi_last
        progress = phi - last[None, :]                     # (n, legs) the network's strides
        psi0 = np.mod(phi[0] + self.delta, 1.0)
        relaxing = (self.pending <= 1e-9) & (psi0 >= duty) & (self.delta > 0.0)
        k_adv = max(gains.advance_rate - 1.0, 0.0)
        skip = np.minimum(self.pending[None, :], k_adv * progress)
        advancing = (skip < self.pending[None, :]) & (self.pending > 1e-9)[None, :]
        give = np.where(relaxing[None, :], np.minimum(self.delta[None, :],
                                                      gains.phase_relax * progress), 0.0)
        giving = relaxing[None, :] & (give < self.delta[None, :])
        delta = self.delta[None, :] - give + skip
        psi = phi + delta
        out_rate = rate * (1.0 + np.where(advancing, k_adv, 0.0)
                           - np.where(giving, gains.phase_relax, 0.0))
        self.pending = np.maximum(self.pending - skip[-1], 0.0)
        self.delta = np.clip(delta[-1], 0.0, gains.max_offset)
        self.phi_last = phi[-1].copy()
        self.psi_last = psi[-1].copy()
        return psi, np.maximum(out_rate, 0.0)

    def save(self):
        return (self.delta.copy(), self.pending.copy(),
                None if self.phi_last is None else self.phi_last.copy(),
                None if self.psi_last is None else self.psi_last.copy())

    def restore(self, saved):
        delta, pending, phi, psi = saved
        self.delta, self.pending = delta.copy(), pending.copy()
        self.phi_last = None if phi is None else phi.copy()
        self.psi_last = None if psi is None else psi.copy()

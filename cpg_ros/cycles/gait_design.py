"""Gaits for a leg count the library has no sets for, designed when a node starts.

For 2n legs the candidates are pronk (U0,0), pace (U0,1) and the k = 1 waves U_j,1 (+),
j = 1 .. min(n - 1, ``MAX_WAVES``), named as ``cpg design`` names them (``wave_<j>``),
waves first as in the library. Each is found by the ``cpg design`` search
(``cpg_ros.analysis.design.design``) with its defaults, seed ``SEED``, and verified as it
verifies: the seeded start must reach the pattern (every cell within 0.01 cycle of eq. (12)
in two windows), the random starts are left to ``cpg design --check``
(``RANDOM_STARTS`` = 0: the search's budget is its counts, and this bounds the simulation
to one start a candidate). A candidate that does not verify is a gait that cannot run,
with the command to search further. Results are cached (``CycleCache``) under a key of the
leg count, pattern, settings and the design code's version.

``MAX_WAVES`` bounds the work and the memory: a gait's limit cycle is 1024 states of 8n
numbers (6.5 MB at 200 legs), and a design with its cycle takes about 10 s there.
"""

from dataclasses import dataclass

from cpg_ros.cycles.cycle_cache import code_version, cycle_key, digest
from cpg_ros.model.gaits import Gait, ParameterSet
from cpg_ros.model.symmetry import Pattern

MAX_WAVES = 9        # wave_1 .. wave_9 at most (the 20-leg library's range)
SEED = 0
RANDOM_STARTS = 0
DESIGN_CODE = ('analysis/design/__init__.py', 'analysis/design/search.py',
               'analysis/design/verification.py', 'analysis/simulation.py',
               'analysis/phases.py', 'model/stability.py', 'model/network.py',
               'model/cells.py', 'model/symmetry.py', 'model/gaits.py')


def candidates(legs):
    """(name, Pattern) of the gaits a node designs for ``legs`` legs, in library order."""
    n = int(legs) // 2
    out = []
    for j in range(1, min(n - 1, MAX_WAVES) + 1):
        out.append((f'wave_{j}', Pattern(n, j, 1, 1)))
    out += [('pronk', Pattern(n, 0, 0, 0)), ('pace', Pattern(n, 0, 1, 0))]
    return out


def command(legs, name, write=True, seed=SEED):
    """The ``cpg design`` command that searches ``name`` for ``legs`` legs (and stores it)."""
    text = f'cpg design --legs {legs} --gait {name} --seed {seed}'
    return text + ' --write' if write else text


@dataclass(frozen=True)
class DesignJob:
    """Design gait ``name`` (pattern ``pattern``) for ``legs`` legs, then its limit cycle."""

    legs: int
    name: str
    pattern: Pattern

    quick = False    # never computed in the node's own process

    def key(self):
        pat = self.pattern
        return digest({'what': 'design', 'legs': self.legs, 'pattern': [pat.j, pat.k, pat.sign],
                       'seed': SEED, 'random_starts': RANDOM_STARTS,
                       'code': code_version(DESIGN_CODE)})

    def gait(self, doc):
        f = doc['fields']
        params = ParameterSet(f['c'], f['alpha'], f['beta'], f['gamma'], f['delta'],
                              a=f.get('a', 0.02), b=f.get('b', 0.2))
        return Gait(name=self.name, legs=self.legs, pattern=self.pattern,
                    source=doc['source'] + ' (designed at start)', note=doc['note'],
                    **{k: getattr(params, k) for k in ('c', 'alpha', 'beta', 'gamma',
                                                       'delta', 'a', 'b')})

    def cached(self, cache):
        """(gait, cycle) from the cache, or None."""
        doc = cache.load_json(self.key())
        if doc is None:
            return None
        try:
            gait = self.gait(doc)
        except (KeyError, TypeError, ValueError):
            return None
        cycle = cache.load(cycle_key(gait))
        return None if cycle is None else (gait, cycle)

    def run(self, cache):
        """Design (``DesignError`` if no candidate verifies), compute the cycle, cache both."""
        from cpg_ros.analysis import design as design_mod   # scipy.optimize: here only
        from cpg_ros.rhythm.limit_cycle import compute
        doc = cache.load_json(self.key())
        if doc is None:
            res = design_mod.design(self.pattern.n_pairs, self.pattern, seed=SEED,
                                    n_random=RANDOM_STARTS)
            doc = {'fields': res.params.fields(), 'source': command(self.legs, self.name,
                                                                    write=False),
                   'note': design_mod.note(res)}
            cache.store_json(self.key(), doc)
        gait = self.gait(doc)
        cycle = cache.load(cycle_key(gait))
        if cycle is None:
            cycle = compute(gait.network(), gait.pattern)
            cache.store(cycle_key(gait), cycle)
        return gait, cycle

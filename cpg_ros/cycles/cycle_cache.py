"""Limit cycles (and designed parameter sets) kept across runs, in the user's cache directory.

The directory is ``$CPG_ROS_CACHE_DIR`` if set (the tests point it into a temporary
directory), else ``$XDG_CACHE_HOME/cpg_ros``, else ``~/.cache/cpg_ros``. An entry is one
file named by its key: a SHA-256 over everything its content depends on (``cycle_key``: the
gait's numbers, its pattern and leg count, the cell model, the computation's settings and
the code version). Files are written to a temporary name in the directory and renamed
(``os.replace``, atomic on POSIX), so a reader sees a whole file or none, and two nodes
computing the same cycle at once both end with a good file. A file that cannot be read, is
not what its name says, or holds values that cannot be a cycle counts as absent (and is
overwritten by the next store). A directory that cannot be written makes the cache
read-only: nothing fails for it.
"""

import hashlib
import json
import os
import zipfile
from pathlib import Path

import numpy as np

import cpg_ros
from cpg_ros.model.symmetry import SecondaryPattern
from cpg_ros.rhythm.limit_cycle import LimitCycle

ENV = 'CPG_ROS_CACHE_DIR'
FORMAT = 2   # of the files; part of every key (2: two_waveforms)
# the modules whose code decides a cycle's numbers (their source is part of the key)
CODE = ('model/cells.py', 'model/network.py', 'model/rk4.py', 'model/floquet.py',
        'model/stability.py', 'model/symmetry.py', 'rhythm/limit_cycle.py',
        'model/crossings.py')


def default_dir():
    """Where the cache lives (see the module's docstring)."""
    own = os.environ.get(ENV)
    if own:
        return Path(own)
    xdg = os.environ.get('XDG_CACHE_HOME')
    base = Path(xdg) if xdg and os.path.isabs(xdg) else Path.home() / '.cache'
    return base / 'cpg_ros'


_CODE_VERSION = None


def code_version(files=CODE):
    """The package version and a hash of the source of ``files`` (relative to the
    package): a change to how a cycle is computed makes new keys."""
    global _CODE_VERSION
    if _CODE_VERSION is None or files is not CODE:
        root = Path(cpg_ros.__file__).resolve().parent
        h = hashlib.sha256(str(getattr(cpg_ros, '__version__', '')).encode())
        for rel in files:
            try:
                h.update((root / rel).read_bytes())
            except OSError:
                h.update(rel.encode())
        if files is not CODE:
            return h.hexdigest()[:16]
        _CODE_VERSION = h.hexdigest()[:16]
    return _CODE_VERSION


def cell_identity(cell):
    """The cell model: its class and its parameters."""
    params = {k: float(v) for k, v in sorted(vars(cell).items())
              if isinstance(v, (int, float)) and not isinstance(v, bool)}
    return {'model': f'{type(cell).__module__}.{type(cell).__qualname__}', 'params': params}


def digest(document):
    """SHA-256 of a JSON-able document (sorted keys: the same content, the same key)."""
    text = json.dumps(document, sort_keys=True, separators=(',', ':'), default=repr)
    return hashlib.sha256(text.encode()).hexdigest()


def cycle_key(gait, samples=1024):
    """The key of ``gait``'s limit cycle (a library ``Gait`` or any object with ``legs``,
    ``pattern``, ``fields()`` and ``cell()``)."""
    pat = gait.pattern
    if isinstance(pat, SecondaryPattern):
        ident = [pat.name, pat.phi]
    else:
        ident = [pat.j, pat.k, pat.sign]
    return digest({'what': 'limit cycle', 'format': FORMAT, 'legs': int(gait.legs),
                   'pattern': ident, 'params': gait.fields(),
                   'cell': cell_identity(gait.cell()), 'samples': int(samples),
                   'code': code_version()})


class CycleCache:
    """The cache directory: ``load``/``store`` limit cycles, ``load_json``/``store_json``
    small documents (designed sets), each under a key."""

    def __init__(self, directory=None):
        self.directory = Path(directory) if directory is not None else default_dir()
        self.errors = []          # why entries were ignored or not written (for the log)

    def path(self, key, suffix):
        return self.directory / f'{key}{suffix}'

    # -- limit cycles ----------------------------------------------------------------

    def load(self, key):
        """The cycle stored under ``key``, or None (absent, unreadable or corrupt)."""
        path = self.path(key, '.npz')
        if not path.is_file():
            return None
        try:
            with np.load(path, allow_pickle=False) as f:
                if str(f['key']) != key:
                    raise ValueError('key mismatch')
                cycle = LimitCycle(float(f['period']), f['states'].copy(), f['phases'].copy(),
                                   f['lo'].copy(), f['hi'].copy(), int(f['cells']),
                                   bool(f['two_waveforms']))
            _check(cycle)
        except (OSError, KeyError, ValueError, TypeError, EOFError,
                zipfile.BadZipFile) as exc:
            self.errors.append(f'ignored {path}: {exc or type(exc).__name__}')
            return None
        return cycle

    def store(self, key, cycle):
        """Write ``cycle`` under ``key`` atomically; False if the directory is not
        writable."""
        arrays = {'key': np.array(key), 'period': np.array(cycle.period),
                  'states': cycle.states, 'phases': cycle.phases, 'lo': cycle.lo,
                  'hi': cycle.hi, 'cells': np.array(cycle.cells),
                  'two_waveforms': np.array(cycle.two_waveforms)}
        return self._write(self.path(key, '.npz'), lambda fh: np.savez(fh, **arrays))

    # -- documents -------------------------------------------------------------------

    def load_json(self, key):
        path = self.path(key, '.json')
        if not path.is_file():
            return None
        try:
            doc = json.loads(path.read_text(encoding='utf-8'))
            if not isinstance(doc, dict) or doc.get('key') != key:
                raise ValueError('key mismatch')
        except (OSError, ValueError, UnicodeDecodeError) as exc:
            self.errors.append(f'ignored {path}: {exc}')
            return None
        return doc

    def store_json(self, key, doc):
        text = json.dumps({**doc, 'key': key}, sort_keys=True, indent=1)
        return self._write(self.path(key, '.json'),
                           lambda fh: fh.write(text.encode('utf-8')))

    def _write(self, path, fill):
        import tempfile      # here: a node that finds its cycles cached never writes
        try:
            self.directory.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(prefix=f'.{path.stem[:12]}-', suffix='.tmp',
                                       dir=self.directory)
        except OSError as exc:
            self.errors.append(f'cannot write {path}: {exc}')
            return False
        try:
            with os.fdopen(fd, 'wb') as fh:
                fill(fh)
            os.replace(tmp, path)
        except BaseException as exc:
            try:
                os.unlink(tmp)
            except OSError:
                pass
            if isinstance(exc, OSError):
                self.errors.append(f'cannot write {path}: {exc}')
                return False
            raise
        return True


def _check(cycle):
    """ValueError unless ``cycle`` has the shapes and values a limit cycle has."""
    states = cycle.states
    if states.ndim != 2 or states.shape[0] < 8 or states.shape[1] % max(cycle.cells, 1):
        raise ValueError(f'states of shape {states.shape}')
    dim = states.shape[1] // cycle.cells
    if cycle.phases.shape != (cycle.cells,) or cycle.lo.shape != (dim,) or \
            cycle.hi.shape != (dim,):
        raise ValueError('phases or ranges of the wrong shape')
    if not (np.all(np.isfinite(states)) and np.all(np.isfinite(cycle.phases))
            and np.all(np.isfinite(cycle.lo)) and np.all(np.isfinite(cycle.hi))):
        raise ValueError('values not finite')
    if not (cycle.period > 0.0 and np.all(cycle.hi >= cycle.lo)):
        raise ValueError('period or ranges out of order')

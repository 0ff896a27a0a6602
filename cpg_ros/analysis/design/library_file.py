"""Writing designed gaits into a gaits file (``cpg design --write``).

The gaits file is data that PyYAML re-emits faithfully: ``HEADER`` (comments), then the
document as ``yaml.safe_dump`` writes it (block style, file order kept). ``dump`` gives that
text for any library document, and the package's ``config/gaits.yaml`` is in that form
(``test/test_design.py`` checks it), so adding an entry changes nothing else in the file.
A file in another layout (hand-written comments, flow style) is valid input too, but is
written back in this form; ``write_gait`` says so by returning 'rewritten'.
"""

import os
import tempfile

import yaml

from cpg_ros.errors import CpgError
from cpg_ros.model.gaits import NAME_RE, STAND, load_library, parse_library

HEADER = '''\
# cpg_ros gait library: parameter sets of eq. (15), keyed by leg count, then gait name.
#
# Fields: pattern (the primary pattern the set produces, named as `cpg gaits` lists them),
# c, alpha, beta, gamma, delta (eq. 14-15); optional a, b (default 0.02 and 0.2, paper §6),
# extra_couplings (list of {offset, cross, x, y}: additional Γ-orbits of connections, §3),
# source and note (where the numbers come from: 'Table 5' for the six quadruped sets of
# Golubitsky, Stewart, Buono & Collins (1998), with a = 0.02 and b = 0.2; otherwise the
# `cpg design` command that found the set and what its verification measured).
# `stand` is built in. This file is written by `cpg design --write`, which keeps it in the
# form PyYAML emits (cpg_ros/analysis/design/library_file.py); edit it in that form.
'''


def dump(data):
    """The text of a gaits file holding the document ``data``."""
    return HEADER + yaml.safe_dump(data, sort_keys=False, width=99, allow_unicode=True)


def check_writable(path, legs, name):
    """``CpgError`` unless ``write_gait`` may add ``name`` under ``legs`` in ``path`` (a
    valid library whose entry of that name, if any, was written by ``cpg design``);
    returns the file's text and its document."""
    if not NAME_RE.match(name) or name == STAND:
        raise CpgError(f'gait name {name!r} must match [a-z][a-z0-9_]* and not be {STAND}')
    load_library(path)   # a valid library, or GaitFileError
    with open(path, encoding='utf-8') as fh:
        text = fh.read()
    data = yaml.safe_load(text)
    old = data['legs'].get(legs, {}) or {}
    if name in old and not str(old[name].get('source', '')).startswith('cpg design'):
        raise CpgError(f'{path}: legs {legs} already has {name!r} from '
                       f'{old[name].get("source") or "somewhere else"}; it is kept '
                       '(choose another name with --name)')
    return text, data


def write_gait(path, legs, name, fields):
    """Add gait ``name`` with ``fields`` under ``legs`` in the gaits file at ``path`` (an
    earlier ``cpg design`` entry of that name is replaced in place; a new leg count goes in
    order). The result is validated as a library before the file is replaced, atomically.
    Returns 'inserted', 'replaced' or 'rewritten' (the file was not in ``dump`` form)."""
    text, data = check_writable(path, legs, name)
    canonical = dump(data) == text
    gaits = data['legs'].get(legs)
    how = 'replaced' if gaits and name in gaits else 'inserted'
    if gaits is None:
        data['legs'][legs] = {}
        data['legs'] = dict(sorted(data['legs'].items()))
    data['legs'][legs][name] = fields
    new = dump(data)
    parse_library(yaml.safe_load(new), path)
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix='.gaits-', suffix='.yaml', dir=folder)
    try:
        with os.fdopen(fd, 'w', encoding='utf-8') as fh:
            fh.write(new)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return how if canonical else 'rewritten'

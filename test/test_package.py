"""The package as ROS sees it: the layers import in one direction, and every import is a
dependency in package.xml (so that rosdep installs it on a ROS 2 system)."""

import ast
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
PACKAGE = REPO / 'cpg_ros'
# a top-level module and the rosdep key that provides it, where the two names differ
ROSDEP = {'numpy': 'python3-numpy', 'scipy': 'python3-scipy', 'yaml': 'python3-yaml',
          'matplotlib': 'python3-matplotlib', 'pytest': 'python3-pytest',
          'setuptools': 'python3-setuptools'}
LOCAL_TEST_MODULES = {'rosharness', 'conftest', 'fakes'}
# modules from pip only, with no rosdep key in package.xml (README: cpg_sim, Bags): module
# -> the distribution pinned in requirements.txt; the package imports them lazily, inside
# the functions using them
PIP_ONLY = {'mujoco': 'mujoco', 'rosbags': 'rosbags'}


def imports(path):
    """Top-level names of every module ``path`` imports (absolute imports)."""
    tree = ast.parse(path.read_text(encoding='utf-8'))
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            out.add(node.module)
            out |= {f'{node.module}.{a.name}' for a in node.names}
    return out


def depends(kinds):
    root = ET.parse(REPO / 'package.xml').getroot()
    return {e.text.strip() for k in kinds for e in root.iter(k)}


def third_party(paths):
    out = {}
    for path in paths:
        for name in imports(path):
            top = name.split('.')[0]
            if (top in sys.stdlib_module_names or top == 'cpg_ros' or top in LOCAL_TEST_MODULES
                    or top in PIP_ONLY):
                continue
            out.setdefault(ROSDEP.get(top, top), set()).add(path.name)
    return out


def test_every_import_of_the_package_is_an_exec_depend():
    needed = third_party(PACKAGE.rglob('*.py'))
    missing = {k: sorted(v) for k, v in needed.items() if k not in depends(['exec_depend'])}
    assert not missing, f'add to package.xml as <exec_depend>: {missing}'


def test_every_import_of_the_tests_is_a_dependency():
    needed = third_party((REPO / 'test').glob('*.py'))
    have = depends(['exec_depend', 'test_depend'])
    missing = {k: sorted(v) for k, v in needed.items() if k not in have}
    assert not missing, f'add to package.xml as <test_depend>: {missing}'


def test_pip_only_modules_are_pinned_and_imported_lazily():
    """rosbags: pinned in requirements.txt (and the same pin in the error that names it),
    never imported at a module's top level, so that nothing else needs it."""
    from cpg_ros.analysis.bags import ROSBAGS
    pins = [ln.strip() for ln in (REPO / 'requirements.txt').read_text().splitlines()]
    for module, dist in PIP_ONLY.items():
        pin = [ln for ln in pins if ln.startswith(f'{dist}==')]
        assert len(pin) == 1, f'pin {dist} in requirements.txt'
        if module == 'rosbags':
            assert ROSBAGS == pin[0]
    eager = []
    for path in PACKAGE.rglob('*.py'):
        tree = ast.parse(path.read_text(encoding='utf-8'))
        for node in tree.body:
            names = ([a.name for a in node.names] if isinstance(node, ast.Import) else
                     [node.module or ''] if isinstance(node, ast.ImportFrom) else [])
            eager += [(path.name, n) for n in names if n.split('.')[0] in PIP_ONLY]
    assert not eager


LAYERS = ('model', 'engine', 'analysis', 'sim', 'ros')


def layer_imports(layer):
    """(module, imported name) for every import in cpg_ros/<layer>/."""
    for path in (PACKAGE / layer).rglob('*.py'):
        for name in imports(path):
            yield path.relative_to(REPO), name


@pytest.mark.parametrize('layer', ['model', 'engine', 'analysis', 'sim'])
def test_the_core_imports_no_ros(layer):
    """The maths, the engine, the offline tools and the physics are plain Python: no
    rclpy, no ROS messages, nothing of cpg_ros.ros."""
    ros = ('rclpy', 'cpg_ros.ros', 'sensor_msgs', 'std_msgs', 'std_srvs', 'diagnostic_msgs',
           'rcl_interfaces', 'lifecycle_msgs', 'builtin_interfaces', 'rosgraph_msgs')
    bad = [(str(p), n) for p, n in layer_imports(layer)
           if n.split('.')[0] in ros or n.startswith('cpg_ros.ros')]
    assert not bad


def test_the_paper_imports_nothing_from_the_engine_or_analysis():
    bad = [(str(p), n) for p, n in layer_imports('model')
           if n.startswith(('cpg_ros.engine', 'cpg_ros.analysis', 'cpg_ros.cli',
                            'cpg_ros.plot'))]
    assert not bad


def test_the_engine_imports_no_physics():
    bad = [(str(p), n) for p, n in layer_imports('engine')
           if n.startswith(('cpg_ros.sim', 'mujoco'))]
    assert not bad


def test_the_layout_has_the_layers():
    for layer in LAYERS:
        assert (PACKAGE / layer / '__init__.py').is_file(), layer
    top = sorted(p.name for p in PACKAGE.glob('*.py'))
    assert top == ['__init__.py', 'cli.py', 'errors.py', 'plot.py', 'share.py']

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
          'matplotlib': 'python3-matplotlib', 'pytest': 'python3-pytest'}
LOCAL_TEST_MODULES = {'rosharness', 'conftest', 'fakes'}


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
            if top in sys.stdlib_module_names or top == 'cpg_ros' or top in LOCAL_TEST_MODULES:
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


LAYERS = ('model', 'engine', 'analysis', 'ros')


def layer_imports(layer):
    """(module, imported name) for every import in cpg_ros/<layer>/."""
    for path in (PACKAGE / layer).rglob('*.py'):
        for name in imports(path):
            yield path.relative_to(REPO), name


@pytest.mark.parametrize('layer', ['model', 'engine', 'analysis'])
def test_the_core_imports_no_ros(layer):
    """The maths and the engine are plain Python: no rclpy, no ROS messages, nothing of
    cpg_ros.ros."""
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


def test_the_layout_has_the_four_layers():
    for layer in LAYERS:
        assert (PACKAGE / layer / '__init__.py').is_file(), layer
    top = sorted(p.name for p in PACKAGE.glob('*.py'))
    assert top == ['__init__.py', 'cli.py', 'errors.py', 'plot.py']

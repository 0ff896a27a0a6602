"""The package as ROS sees it: the layers import in one direction, and every import is a
dependency in package.xml (so that rosdep installs it on a ROS 2 system)."""

import ast
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
PACKAGE = REPO / 'cpg_ros'
# a top-level module and the rosdep key that provides it, where the two names differ
ROSDEP = {'numpy': 'python3-numpy', 'scipy': 'python3-scipy', 'yaml': 'python3-yaml',
          'matplotlib': 'python3-matplotlib', 'pytest': 'python3-pytest',
          'setuptools': 'python3-setuptools', 'urdf_parser_py': 'urdfdom_py'}
LOCAL_TEST_MODULES = {'rosharness', 'conftest', 'fakes', 'ros_ramp',
                      'test_monitor_e2e'}   # test_secondary_monitor drives cpg_node as it does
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


def test_the_command_imports_the_heavy_modules_only_for_its_subcommands():
    """``cpg`` (its parser, ``--help``) imports no plotting, physics, ROS, bag reading or
    scipy: each subcommand imports what it needs when it runs."""
    heavy = ('matplotlib', 'mujoco', 'rclpy', 'rosbags', 'scipy')
    code = (f'import sys, cpg_ros.cli; print(sorted({{m.split(".")[0] for m in sys.modules}} & '
            f'{set(heavy)!r}))')
    res = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                         timeout=120, cwd=REPO, check=True)
    assert res.stdout.strip() == '[]'


# The layers, each a folder (or a top-level module) of cpg_ros, and what each may import
# of the package: a layer never imports one above it. ``errors`` and ``share`` are the
# ground every layer stands on.
GROUND = ('errors', 'share')
ALLOWED = {
    'model': (),                                      # the paper
    'analysis': ('model',),                           # offline estimates and searches
    'rhythm': ('model',),                             # the network in real time
    'cycles': ('model', 'rhythm', 'analysis'),        # the limit-cycle supply
    'body': ('model', 'rhythm'),                      # the robot output stage
    'scheduling': ('model', 'rhythm', 'cycles', 'body'),   # the node's ticks, no ROS
    'sim': ('model', 'rhythm', 'body'),               # MuJoCo
    'plot': ('model', 'analysis', 'rhythm', 'body'),
    'ros': ('model', 'analysis', 'rhythm', 'cycles', 'body', 'scheduling', 'sim'),
    'cli': ('model', 'analysis', 'rhythm', 'cycles', 'body', 'sim', 'plot', 'ros'),
}
CORE = ('model', 'analysis', 'rhythm', 'cycles', 'body', 'scheduling', 'sim', 'plot')
ROS_MODULES = ('rclpy', 'sensor_msgs', 'std_msgs', 'std_srvs', 'diagnostic_msgs',
               'rcl_interfaces', 'lifecycle_msgs', 'builtin_interfaces', 'rosgraph_msgs',
               'nav_msgs', 'geometry_msgs', 'trajectory_msgs')


def layer_of(module):
    """``cpg_ros.body.kinematics`` -> ``body``; ``cpg_ros.cli.sim`` -> ``cli``;
    ``cpg_ros.plot`` -> ``plot``."""
    parts = module.split('.')
    return parts[1] if len(parts) > 1 else None


def package_modules():
    """Module name -> path for every module of cpg_ros."""
    out = {}
    for path in PACKAGE.rglob('*.py'):
        rel = path.relative_to(REPO).with_suffix('')
        parts = list(rel.parts)
        if parts[-1] == '__init__':
            parts.pop()
        out['.'.join(parts)] = path
    return out


def package_imports(path, modules):
    """The package modules that the module at ``path`` imports (``from a import b``: the
    module ``a.b`` where there is one, else ``a``)."""
    out = set()
    for name in imports(path):
        if not name.startswith('cpg_ros.'):
            continue
        while name not in modules and '.' in name:
            name = name.rsplit('.', 1)[0]
        if name in modules:
            out.add(name)
    return out


def test_the_layout_has_the_layers():
    """Each layer is a folder (``cli/``) or a top-level module (``plot.py``), never both: a
    module left beside its folder would be shadowed by it without a word."""
    for layer in ALLOWED:
        folder, module = PACKAGE / layer, PACKAGE / f'{layer}.py'
        assert (folder / '__init__.py').is_file() != module.is_file(), layer
    top = sorted(p.stem for p in PACKAGE.glob('*.py'))
    assert top == sorted(('__init__',) + GROUND + tuple(
        k for k in ALLOWED if (PACKAGE / f'{k}.py').is_file()))
    folders = sorted(p.name for p in PACKAGE.iterdir()
                     if p.is_dir() and (p / '__init__.py').is_file())
    assert folders == sorted(k for k in ALLOWED if (PACKAGE / k).is_dir())


def test_every_layer_imports_only_the_layers_below_it():
    modules = package_modules()
    bad = []
    for name, path in modules.items():
        here = layer_of(name)
        if here is None or here in GROUND:
            continue
        for dep in package_imports(path, modules):
            there = layer_of(dep)
            if there is not None and there != here and there not in GROUND + ALLOWED[here]:
                bad.append(f'{name} -> {dep}')
    assert not bad


def test_the_ground_imports_no_layer():
    modules = package_modules()
    bad = [f'{g} -> {d}' for g in GROUND
           for d in package_imports(modules[f'cpg_ros.{g}'], modules)
           if layer_of(d) not in GROUND]
    assert not bad


def test_no_import_circle_among_the_modules():
    """No module imports (directly or through others) one that imports it back, a lazy
    import inside a function included."""
    modules = package_modules()
    graph = {name: package_imports(path, modules) - {name} for name, path in modules.items()}
    # a package's __init__ importing its own modules is its face, not a circle
    for name in graph:
        graph[name] = {d for d in graph[name] if not name.startswith(d + '.')}
    index, low, stack, on, circles = {}, {}, [], set(), []

    def visit(v):       # Tarjan's strongly connected components
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                circles.append(sorted(comp))
    for v in sorted(graph):
        if v not in index:
            visit(v)
    assert not circles


@pytest.mark.parametrize('layer', CORE)
def test_the_core_imports_no_ros(layer):
    """The maths, the rhythm, the cycles, the body, the scheduling, the offline tools and
    the physics are plain Python: no rclpy, no ROS messages."""
    modules = package_modules()
    bad = [(name, n) for name, path in modules.items() if layer_of(name) == layer
           for n in imports(path) if n.split('.')[0] in ROS_MODULES]
    assert not bad


def test_only_sim_imports_the_physics():
    modules = package_modules()
    bad = [(name, n) for name, path in modules.items()
           if layer_of(name) not in ('sim', 'ros', 'cli')
           for n in imports(path) if n.split('.')[0] == 'mujoco']
    assert not bad


def test_the_license_package_xml_promises_is_there():
    root = ET.parse(REPO / 'package.xml').getroot()
    assert root.find('license').text.strip() == 'Apache-2.0'
    text = (REPO / 'LICENSE').read_text(encoding='utf-8')
    assert 'Apache License' in text and 'Version 2.0, January 2004' in text

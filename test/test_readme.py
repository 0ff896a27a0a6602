"""The README's interface tables are what the code does: every parameter a node declares is
in its node's table and nothing else is, with the type, default, range and read-only flag
it is declared with; the `cpg` table has every subcommand, each with options it takes; the
executables table has every console script."""

import math
import re
from pathlib import Path

import pytest
import yaml
from rclpy.node import Node
from rclpy.parameter import Parameter

from cpg_ros.cli import SUBCOMMANDS, build_parser
from cpg_ros.ros.cpg_monitor import CpgMonitor
from cpg_ros.ros.cpg_node import CpgNode
from cpg_ros.ros.cpg_sim import CpgSim

REPO = Path(__file__).resolve().parent.parent
README = (REPO / 'README.md').read_text(encoding='utf-8')
TYPES = {'bool': Parameter.Type.BOOL, 'int': Parameter.Type.INTEGER,
         'double': Parameter.Type.DOUBLE, 'string': Parameter.Type.STRING,
         'string[]': Parameter.Type.STRING_ARRAY}
NUMBER = re.compile(r'-?\d+(?:\.\d+)?(?:e-?\d+)?')

pytestmark = pytest.mark.usefixtures('ros')  # conftest: rclpy for this module


def section(heading):
    """The lines of the README under ``heading`` (a whole line, e.g. '### `cpg_node`') up to
    the next heading of its level or above (headings inside code blocks do not count)."""
    lines = README.splitlines()
    assert heading in lines, f'README has no heading {heading!r}'
    start = lines.index(heading) + 1
    level = len(heading) - len(heading.lstrip('#'))
    fenced, out = False, []
    for line in lines[start:]:
        if line.startswith('```'):
            fenced = not fenced
        elif not fenced and re.match(r'#{1,%d} ' % level, line):
            break
        out.append(line)
    return out


def cells(line):
    """The cells of a table row (a '|' escaped as '\\|' stays in its cell)."""
    return [c.strip() for c in re.split(r'(?<!\\)\|', line.strip())[1:-1]]


def table(lines, first):
    """The rows (header name -> cell) of the first table in ``lines`` whose first column is
    ``first``."""
    for i, line in enumerate(lines):
        if line.startswith('|') and cells(line)[0] == first:
            header = cells(line)
            rows = []
            for row in lines[i + 2:]:
                if not row.startswith('|'):
                    break
                assert len(cells(row)) == len(header), f'a row of the {first} table: {row}'
                rows.append(dict(zip(header, cells(row))))
            return rows
    raise AssertionError(f'no table with a {first!r} column')


def code(cell):
    return re.findall(r'`([^`]*)`', cell)


def documented(heading):
    """Parameter name -> its row, from the parameter table under ``heading``."""
    out = {}
    for row in table(section(heading), 'parameter'):
        names = code(row['parameter'])
        assert names, f'a parameter row without a name: {row}'
        for name in names:
            assert name not in out, f'{heading}: parameter {name} listed twice'
            out[name] = row
    return out


def names(node):
    return node.list_parameters([], 0).names       # depth 0: every parameter


def declared(*nodes):
    """Parameter name -> (value, descriptor) of what the nodes declare (the first node
    declaring a name gives it), less what a bare rclpy node declares, and those
    separately."""
    bare = Node('readme_bare')
    rclpy_own = set(names(bare))
    bare.destroy_node()
    out = {}
    for node in nodes:
        for name in names(node):
            if name not in out:
                out[name] = (node.get_parameter(name), node.describe_parameter(name))
    return out, rclpy_own


def same(a, b):
    if isinstance(a, float) or isinstance(b, float):
        return math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12)
    return a == b


def check_table(heading, *nodes):
    rows = documented(heading)
    params, rclpy_own = declared(*nodes)
    missing = sorted(set(params) - rclpy_own - set(rows))
    assert not missing, f'{heading}: parameters not in the README: {missing}'
    extra = sorted(set(rows) - set(params))
    assert not extra, f'{heading}: README parameters the node does not declare: {extra}'
    for name, row in rows.items():
        param, desc = params[name]
        assert TYPES.get(row['type']) == param.type_, f'{name}: type {row["type"]}'
        spans = code(row['default'])
        assert spans, f'{name}: no default in `code`'
        default = yaml.safe_load(spans[0])
        value = param.value
        if isinstance(value, tuple):
            value = list(value)
        assert type(default) is type(value) and same(default, value), \
            f'{name}: README default {spans[0]}, declared {value!r}'
        assert row['read-only'] == ('yes' if desc.read_only else 'no'), f'{name}: read-only'
        ranges = desc.floating_point_range or desc.integer_range
        if ranges:
            lo, hi = (float(x) for x in NUMBER.findall(row['range'])[:2])
            assert same(lo, float(ranges[0].from_value)) and same(
                hi, float(ranges[0].to_value)), \
                f'{name}: README range {row["range"]}, declared {ranges[0].from_value} to ' \
                f'{ranges[0].to_value}'


def test_the_cpg_node_table_is_its_parameters_with_and_without_a_robot():
    """Without a robot first (its defaults), then the parameters only a robot has (with the
    Go2's ranges): the table names both sets."""
    plain = CpgNode(node_name='readme_cpg_node')
    robot = CpgNode(node_name='readme_cpg_node_go2',
                    parameter_overrides=[Parameter('robot', value='unitree_go2')])
    try:
        check_table('### `cpg_node`', plain, robot)
    finally:
        plain.destroy_node()
        robot.destroy_node()


def test_the_cpg_sim_table_is_its_parameters():
    node = CpgSim(node_name='readme_cpg_sim')
    try:
        check_table('### `cpg_sim`', node)
    finally:
        node.destroy_node()


def test_the_cpg_monitor_table_is_its_parameters():
    node = CpgMonitor(node_name='readme_cpg_monitor')
    try:
        check_table('### `cpg_monitor`', node)
    finally:
        node.destroy_node()


def test_the_cpg_table_has_every_subcommand_with_its_options():
    rows = table(section('### `cpg`'), 'subcommand')
    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == 'command').choices
    named = {}
    for row in rows:
        usage = code(row['subcommand'])[0].split()
        assert usage[0] == 'cpg', row
        named[usage[1]] = row
    assert sorted(named) == sorted(SUBCOMMANDS)
    for name, row in named.items():
        options = {o for a in sub[name]._actions for o in a.option_strings}
        given = set(re.findall(r'--[a-z][a-z-]*', ' '.join(row.values())))
        assert given <= options, f'cpg {name}: no such option {sorted(given - options)}'


def test_the_executables_table_is_the_console_scripts():
    scripts = re.findall(r"'(\w+) = cpg_ros", (REPO / 'setup.py').read_text(encoding='utf-8'))
    rows = table(section('## Executables'), 'executable')
    assert sorted(code(r['executable'])[0] for r in rows) == sorted(scripts)

"""The offline ``cpg`` command."""

import json

import pytest

from cpg_ros.cli import main


def run(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_gaits_lists_table_1_and_library(capsys):
    code, out, _ = run(capsys, 'gaits')
    assert code == 0
    assert 'walk+' in out and 'walk-' in out and 'trot' in out
    # walk+ row, cells top -> bottom (7|8, 5|6, 3|4, 1|2) as Table 1
    walk = next(line for line in out.splitlines() if 'walk+' in line)
    assert '3/4|1/4  1/2|0  1/4|3/4  0|1/2' in walk
    assert ('pronk, pace, bound, trot, jump, walk, transverse_gallop, rotary_gallop, canter, '
            'stand') in out


def test_gaits_for_hexapod_lists_table_2(capsys):
    code, out, _ = run(capsys, 'gaits', '--legs', '6')
    assert code == 0
    for name in ('lurch', 'tripod', 'inchworm+', 'metachronal-', 'caterpillar+',
                 'rolling_tripod-'):
        assert name in out


def test_simulate_json(capsys):
    code, out, _ = run(capsys, 'simulate', '--gait', 'trot', '--json')
    assert code == 0
    data = json.loads(out)
    assert data['pattern'] == 'trot'
    assert data['max_cell_error'] < 0.01
    assert data['leg_phases'][1] == pytest.approx(0.5, abs=0.01)  # Table 1 trot: 0 | 1/2


def test_simulate_too_short_reports_no_oscillation(capsys):
    code, out, _ = run(capsys, 'simulate', '--gait', 'walk', '--duration', '10')
    assert code == 1 and 'no oscillation' in out


def test_analyze_marks_intended_mode_first(capsys):
    code, out, _ = run(capsys, 'analyze', '--gait', 'bound')
    assert code == 0
    rows = [line for line in out.splitlines() if line.strip().startswith('U')]
    assert len(rows) == 6 and 'bound' in rows[0] and 'intended' in rows[0]


@pytest.mark.parametrize('argv,match', [
    (['simulate', '--gait', 'gallop'], "no gait 'gallop'"),
    (['simulate', '--gait', 'stand'], 'stand has no oscillation'),
    (['gaits', '--legs', '5'], 'legs must be even'),
    (['gaits', '--legs', '202'], 'in 2..200, got 202'),
    (['simulate', '--gait', 'walk', '--duration', '-1'], 'positive'),
    (['analyze'], 'required'),
    (['bogus'], 'invalid choice'),
    (['gaits', '--gaits-file', '/nonexistent.yaml'], 'cannot read'),
])
def test_bad_arguments_one_line_error(capsys, argv, match):
    code, _, err = run(capsys, *argv)
    assert code == 2
    assert match in err
    assert err.count('\n') == 1 and 'Traceback' not in err

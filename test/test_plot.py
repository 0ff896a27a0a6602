"""cpg plot: the pictures are written and show something; bad arguments give one line."""

import numpy as np
import pytest

from cpg_ros.cli import main
from cpg_ros.plot import stance_intervals


def picture_stats(path):
    import matplotlib.image as mpimg
    img = mpimg.imread(str(path))
    rgb = img[:, :, :3]
    non_white = float(np.mean(np.any(rgb < 0.95, axis=2)))
    colours = len(np.unique((rgb * 255).astype(np.uint8).reshape(-1, 3), axis=0))
    return img.shape, non_white, colours


def test_gait_diagram_is_written(tmp_path, capsys):
    out = tmp_path / 'walk.png'
    assert main(['plot', '--gait', 'walk', '--out', str(out)]) == 0
    shape, non_white, colours = picture_stats(out)
    assert shape[0] >= 500 and shape[1] >= 800
    assert 0.05 < non_white < 0.8   # bars and traces, not a blank or a filled canvas
    assert colours > 50              # four leg colours, antialiased, text
    line = capsys.readouterr().out
    assert 'measured phases 0.000 0.500 0.250 0.750' in line  # Table 1 walk


def test_switch_picture_is_written(tmp_path, capsys):
    out = tmp_path / 'switch.png'
    assert main(['plot', '--switch', 'trot', 'walk', '--out', str(out)]) == 0
    shape, non_white, colours = picture_stats(out)
    assert shape[0] >= 500 and shape[1] >= 800
    assert 0.05 < non_white < 0.8
    assert colours > 50
    assert 'lands in' in capsys.readouterr().out


def test_stance_is_where_the_hip_decreases():
    t = np.linspace(0.0, 2.0, 401)
    rate = np.cos(2 * np.pi * t)          # signal sin: decreasing on (0.25, 0.75) + k
    iv = stance_intervals(t, rate)
    assert len(iv) == 2
    for (a, b), k in zip(iv, (0, 1)):
        assert a == pytest.approx(k + 0.25, abs=0.01)
        assert b == pytest.approx(k + 0.75, abs=0.01)


@pytest.mark.parametrize('argv, words', [
    (['plot', '--gait', 'gallop', '--out', 'x.png'], 'no gait \'gallop\''),
    (['plot', '--gait', 'stand', '--out', 'x.png'], 'stand has no oscillation'),
    (['plot', '--switch', 'walk', 'walk', '--out', 'x.png'], 'two different gaits'),
    (['plot', '--switch', 'walk', '--out', 'x.png'], 'expected 2 arguments'),
    (['plot', '--out', 'x.png'], 'one of the arguments --gait --switch is required'),
    (['plot', '--gait', 'walk', '--switch', 'trot', 'walk', '--out', 'x.png'],
     'not allowed with'),
    (['plot', '--gait', 'walk'], '--out'),
    (['plot', '--gait', 'walk', '--out', '/no/such/dir/x.png'], 'no directory'),
    (['plot', '--gait', 'walk', '--out', 'x.jpeg2'], 'must end in'),
    (['plot', '--gait', 'walk', '--legs', '198', '--out', 'x.png'], 'for 198 legs'),
])
def test_bad_arguments_one_line(argv, words, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count('\n') == 1 and err.startswith('cpg: error: ')
    assert words in err
    assert not (tmp_path / 'x.png').exists()

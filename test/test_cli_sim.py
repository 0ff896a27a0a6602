"""``cpg sim``: the offline physics run through the command's entry point (a few simulated
seconds)."""

import json

import pytest

from cpg_ros.cli import main


def run(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_hexapod_tripod_walks_forward_json(capsys):
    code, out, err = run(capsys, 'sim', '--robot', 'hexapod', '--gait', 'tripod',
                         '--stride-frequency', '1.5', '--seconds', '4', '--json')
    assert code == 0, err
    r = json.loads(out)
    assert r['robot'] == 'hexapod' and r['gait'] == 'tripod' and r['legs'] == 6
    assert r['kp'] == 100.0 and r['kd'] == 2.0            # the profile's gains
    assert not r['fell'] and r['fell_at'] is None
    assert r['bl_per_stride'] > 0.4                       # the goal (0.68 in the bench)
    assert r['speed'] == pytest.approx(r['bl_per_stride'] * 1.5 * 0.3)
    assert abs(r['heading_drift']) < 10.0 and abs(r['lateral_drift']) < 0.05
    assert max(r['max_roll'], r['max_pitch']) < 10.0
    # each foot down for about the commanded stance share (duty 0.55), measured from contacts
    assert set(r['duty']) == {'LH', 'RH', 'LM', 'RM', 'LF', 'RF'}
    assert all(0.4 < d < 0.75 for d in r['duty'].values())


def test_text_output_with_a_switch_and_a_command(capsys):
    code, out, err = run(capsys, 'sim', '--robot', 'hexapod', '--gait', 'tripod',
                         '--seconds', '5', '--switch', 'metachronal@3',
                         '--cmd-vel=0.1,0,0')
    assert code == 0, err
    for words in ('forward speed', 'body lengths a stride', 'sideways drift',
                  'heading drift', 'largest roll', 'duty factor from the foot contacts',
                  'segments', 'fell: no'):
        assert words in out
    # the legs laid out as Tables 1-2: the front pair first, left | right
    lines = out.splitlines()
    head = next(i for i, line in enumerate(lines) if 'duty factor' in line)
    rows = [line.split() for line in lines[head + 1:head + 4]]
    assert [r[0] for r in rows] == ['LF', 'LM', 'LH'] and [r[4] for r in rows] == [
        'RF', 'RM', 'RH']
    # the commanded 0.1 m/s forward, not the gait's own step (0.2 m a stride = 0.3 m/s)
    speed = float(next(line for line in lines if 'forward speed' in line).split()[2])
    assert speed == pytest.approx(0.1, abs=0.02)


@pytest.mark.parametrize('argv, match', [
    (['--robot', 'no_such_robot', '--gait', 'trot'], "no robot profile 'no_such_robot'"),
    (['--robot', 'hexapod', '--gait', 'trot'], "no gait 'trot' for 6 legs (hexapod)"),
    (['--robot', 'millipede_40', '--gait', 'wave_9'], "no gait 'wave_9' for 40 legs"),
    (['--robot', 'millipede_7', '--gait', 'wave_3'], 'must be an even'),
    (['--robot', 'hexapod', '--gait', 'tripod', '--switch', 'pace'], 'GAIT@SECONDS'),
    (['--robot', 'hexapod', '--gait', 'tripod', '--switch', 'pace@99'], 'after the end'),
    (['--robot', 'hexapod', '--gait', 'tripod', '--cmd-vel', '1,2'], 'VX,VY,WZ'),
    (['--robot', 'hexapod', '--gait', 'tripod', '--cmd-vel', 'nan,0,0'], 'finite'),
    # the speed is bounded whatever its direction, as cpg_node's cmd_vel bounds it
    (['--robot', 'hexapod', '--gait', 'tripod', '--cmd-vel', '8,8,0'], 'faster than 10 m/s'),
    (['--robot', 'hexapod', '--gait', 'tripod', '--cmd-vel', '0,0,-25'], 'faster than 20 rad'),
    (['--robot', 'hexapod', '--gait', 'tripod', '--seconds', '0'], 'positive'),
    (['--robot', 'hexapod', '--gait', 'tripod', '--stride-frequency', '50'], '(0, 10]'),
    (['--robot', 'hexapod', '--gait', 'tripod', '--png', 'x.gif'], '.png'),
    (['--gait', 'tripod'], 'required'),
])
def test_bad_arguments_are_one_line_errors(capsys, argv, match):
    code, _, err = run(capsys, 'sim', '--seconds', '1', *argv)
    assert code == 2
    assert match in err
    assert err.count('\n') == 1 and 'Traceback' not in err


def test_a_fall_is_reported_with_exit_status_1(capsys, tmp_path):
    # the hexapod with joints too weak to carry it collapses (the path as it is: the
    # compensation would give the weak PD the torque it needs)
    code, out, _ = run(capsys, 'sim', '--robot', 'hexapod', '--gait', 'tripod',
                       '--seconds', '3', '--kp', '0.5', '--kd', '0', '--compensation', 'off',
                       '--json')
    r = json.loads(out)
    assert code == 1 and r['fell'] and 0.0 < r['fell_at'] < 3.0


def test_png_smoke(capsys, tmp_path):
    from cpg_ros.sim import render
    ok, why = render.egl_available()
    if not ok:
        pytest.skip(f'no offscreen rendering here: {why}')
    out_file = tmp_path / 'tripod.png'
    code, out, err = run(capsys, 'sim', '--robot', 'hexapod', '--gait', 'tripod',
                         '--seconds', '2', '--png', str(out_file))
    assert code == 0, err
    assert f'wrote {out_file}' in out
    data = out_file.read_bytes()
    assert data[:8] == b'\x89PNG\r\n\x1a\n'
    import matplotlib.image as mpimg
    img = mpimg.imread(str(out_file))
    assert img.shape[0] > 400 and img.shape[1] > 800
    # not blank: the rendered frames have light and shade
    assert img[..., :3].std() > 0.05


def test_joint_dynamics_and_their_compensation(capsys):
    """--joint-damping sets the model's joints (the profile's told value unchanged unless
    --told-damping), --compensation and --adaptation switch the output stage's parts; the
    JSON says what ran and the damping the compensation used at the end."""
    code, out, err = run(capsys, 'sim', '--robot', 'unitree_go2', '--gait', 'trot',
                         '--stride-frequency', '2', '--seconds', '1.5', '--joint-damping',
                         '0.5', '--told-damping', '2', '--adaptation', 'on', '--json')
    assert code == 0, err
    r = json.loads(out)
    assert r['model_damping'] == 0.5 and r['adaptation'] is True
    used = r['joint_damping']
    assert len(used) == 12 and all(0.0 <= d <= 2.0 for d in used)
    assert max(used[1::3] + used[2::3]) < 2.0        # moving from the told 2 toward 0.5
    code, out, err = run(capsys, 'sim', '--robot', 'unitree_go2', '--gait', 'trot',
                         '--seconds', '1', '--compensation', 'off')
    assert code == 0, err
    assert 'damping 2 N m s/rad (the model\'s); compensation off' in out


@pytest.mark.parametrize('argv, match', [
    (['--robot', 'unitree_go2', '--gait', 'trot', '--compensation', 'off', '--adaptation',
      'on'], 'need the compensation'),
    (['--robot', 'unitree_go2', '--gait', 'trot', '--compensation', 'off', '--told-damping',
      '1'], 'need the compensation'),
    (['--robot', 'gym_ant', '--gait', 'trot', '--joint-damping', '1'], 'its own model'),
    (['--robot', 'unitree_go2', '--gait', 'trot', '--joint-damping', '-1'], '>= 0'),
])
def test_joint_options_refused_in_one_line(capsys, argv, match):
    code, _, err = run(capsys, 'sim', '--seconds', '1', *argv)
    assert code == 2 and match in err and err.count('\n') == 1


@pytest.mark.parametrize('argv, match', [
    (['--push', '0,1'], 'VX,VY@SECONDS'),
    (['--push', '0,1@x'], 'VX,VY@SECONDS'),
    (['--push', 'nan,0@0.5'], 'finite'),
    (['--push', '0,1@0'], 'a time > 0'),
    (['--push', '4,4@0.5'], 'at most 5 m/s'),
    (['--push', '0,1@0.5', '--push', '0,1@3'], 'after the end of the run (1 s)'),
    (['--slope', '70'], 'in [-45, 45] deg'),
    (['--cross-slope', 'up'], 'in [-45, 45] deg'),
    (['--payload', '-1'], 'positive'),
    (['--payload', '500'], 'in (0, 100] kg'),
    (['--friction', '0'], 'positive'),
    (['--blocks', '0.5'], 'in (0, 0.3] m'),
    (['--step-down', 'nan'], 'positive'),
    (['--feedback', 'maybe'], 'invalid choice'),
])
def test_perturbations_refused_in_one_line(capsys, argv, match):
    code, _, err = run(capsys, 'sim', '--robot', 'unitree_go2', '--gait', 'trot',
                       '--seconds', '1', *argv)
    assert code == 2 and match in err and err.count('\n') == 1, err


def test_perturbations_need_the_generated_model(capsys):
    code, _, err = run(capsys, 'sim', '--robot', 'gym_ant', '--gait', 'trot', '--seconds',
                       '1', '--payload', '1')
    assert code == 2 and 'gym_ant has its own model' in err and err.count('\n') == 1


def test_a_push_and_the_closed_loop_reach_the_run(capsys):
    """A 1 m/s push sideways after the warm-up moves the trunk sideways (open loop); the
    JSON and the text say what the world did and whether the loop was closed."""
    base = ['sim', '--robot', 'unitree_go2', '--gait', 'trot', '--stride-frequency', '2',
            '--seconds', '3', '--cmd-vel', '0.5,0,0', '--json']
    code, out, err = run(capsys, *base)
    calm = json.loads(out)
    code, out, err = run(capsys, *base, '--push', '0,1@2.1')
    assert code == 0, err
    pushed = json.loads(out)
    assert pushed['feedback'] is False and pushed['world'] == 'feedback off; push 0,1 m/s at 2.1 s'
    assert pushed['lateral_drift'] - calm['lateral_drift'] > 0.1
    code, out, err = run(capsys, *base[:-1], '--feedback', 'on', '--slope', '-5')
    assert code == 0, err
    assert 'world           feedback on; slope -5 deg' in out

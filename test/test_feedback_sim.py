"""The simulated perturbations and the closed loop in MuJoCo: the world does what each
perturbation says, and the closed loop reaches figures near those bench/robustness.py
measured (bounds a little inside them)."""

import math

import numpy as np
import pytest

from cpg_ros.body.feedback.feedback import Feedback
from cpg_ros.body.robot_profile import load_profile
from cpg_ros.sim import model as sim_model
from cpg_ros.sim.terrain import Pushes, Terrain
from cpg_ros.sim.world import World, euler, simulate

GO2 = load_profile('unitree_go2')


def stand(world, seconds=0.3):
    pose = world.reset_stance()
    for _ in range(int(seconds / world.dt)):
        world.step(pose.reshape(-1), np.zeros(pose.size))
    return pose


# -- the perturbations -------------------------------------------------------------------


def test_the_joint_dynamics_and_the_payload_reach_the_model():
    m = sim_model.build(GO2, payload=3.0)
    world = World(GO2, joint_dynamics={'damping': 0.1})
    assert np.allclose(m.dof_damping[world.vadr], 2.0)       # the profile's
    assert np.allclose(world.model.dof_damping[world.vadr], 0.1)
    assert np.allclose(world.model.dof_frictionloss[world.vadr], 0.2)
    assert np.sum(m.body_mass) == pytest.approx(15.2 + 3.0, rel=1e-6)


def test_a_slope_tilts_gravity_and_the_imu_reads_the_trunk_against_it():
    """On a 15 deg uphill the trunk stands parallel to the ground: nose up 15 deg
    against gravity (negative pitch), while its pose in the floor frame is level."""
    world = World(GO2, terrain=Terrain(slope=15.0))
    assert world.gravity == pytest.approx(
        [-9.81 * math.sin(math.radians(15)), 0.0, -9.81 * math.cos(math.radians(15))])
    world.reset_stance()
    roll, pitch, _ = euler(world.imu()[0])
    assert math.degrees(pitch) == pytest.approx(-15.0, abs=1e-6) and roll == pytest.approx(0)
    assert euler(world.base()[1])[1] == pytest.approx(0.0, abs=1e-9)


def test_standing_still_the_accelerometer_reads_the_ground_holding_the_trunk_up():
    world = World(GO2)
    stand(world, 0.6)
    _, gyro, acc = world.imu()
    assert acc == pytest.approx([0.0, 0.0, 9.81], abs=0.2)
    assert np.abs(gyro).max() < 0.05


def test_a_cross_slope_reads_as_roll_left_side_up():
    world = World(GO2, terrain=Terrain(cross_slope=10.0))
    world.reset_stance()
    roll, _, _ = euler(world.imu()[0])
    assert math.degrees(roll) == pytest.approx(10.0, abs=1e-6)


def test_blocks_are_ground_and_repeat_with_their_seed():
    a = Terrain(blocks=(0.02, 0.04), blocks_seed=3)
    b = Terrain(blocks=(0.02, 0.04), blocks_seed=3)
    assert a.boxes() == b.boxes() and a.boxes() != Terrain(blocks=(0.02, 0.04)).boxes()
    heights = [2.0 * half[2] for _, _, half, _ in a.boxes()]
    assert min(heights) >= 0.02 and max(heights) <= 0.04
    # a block under the start: the feet stand on it, and it counts as ground
    t = Terrain(blocks=(0.05, 0.05), blocks_from=-0.4, blocks_to=0.4, blocks_width=0.4,
                blocks_cover=3.0)
    world = World(GO2, terrain=t)
    stand(world, 0.5)
    assert world.contacts().any() and world.foot_forces().sum() > 100.0


def test_a_step_down_starts_on_the_platform():
    world = World(GO2, terrain=Terrain(step_down=0.05))
    stand(world)
    assert world.base()[0][2] > GO2.body.stance.body_height - 0.03 + 0.05 - 0.03
    assert world.contacts().all()


def test_a_push_adds_the_velocity_along_the_heading():
    world = World(GO2)
    stand(world)
    before = world.base_twist()[0].copy()
    world.push(0.0, 1.0)
    after = world.base_twist()[0]
    assert after - before == pytest.approx([0.0, 1.0, 0.0], abs=1e-9)
    with pytest.raises(ValueError):
        Pushes(((1.0, float('nan'), 0.0),))


def test_a_fed_feedback_that_is_off_leaves_the_run_as_it_was():
    ref = simulate(GO2, 'trot', 2.0, 2.5, cmd_vel=(0.5, 0.0, 0.0))
    off = simulate(GO2, 'trot', 2.0, 2.5, cmd_vel=(0.5, 0.0, 0.0),
                   feedback=Feedback(GO2, enabled=False))
    assert off.speed == ref.speed and off.heading_drift == ref.heading_drift


# -- the closed loop: the figures of BENCHMARKS.md's "Closed loop (issue 18)" table, on
# runs of 4 simulated s (the table's are 8 s: over the 2 s measured here the closed-loop
# trot made 0.507 m/s on flat, 0.501 on the 20 deg cross-slope, 0.479 up 20 deg) -----------


def trot(closed, **kwargs):
    return simulate(GO2, 'trot', 2.0, 4.0, cmd_vel=(0.5, 0.0, 0.0),
                    feedback=Feedback(GO2) if closed else None, **kwargs)


def test_closed_loop_trot_holds_the_command_on_flat():
    r = trot(True)
    assert not r.fell and r.speed == pytest.approx(0.5, rel=0.05)


def test_closed_loop_trot_crosses_the_20_deg_cross_slope_that_fells_the_open_loop():
    t = Terrain(cross_slope=20.0)
    assert trot(False, terrain=t).fell
    r = trot(True, terrain=t)
    assert not r.fell and r.speed == pytest.approx(0.5, rel=0.1)


def test_closed_loop_trot_climbs_20_deg_within_20_percent_of_the_command():
    """Open loop the Go2 slides back down the 20 deg slope (and falls, at 3.1 s)."""
    t = Terrain(slope=20.0)
    open_ = trot(False, terrain=t)
    assert open_.fell or open_.speed < 0.0
    r = trot(True, terrain=t)
    assert not r.fell and r.speed == pytest.approx(0.5, rel=0.2)


def test_hexapod_tripod_keeps_half_a_body_length_a_stride_with_feedback():
    hexapod = load_profile('hexapod')
    r = simulate(hexapod, 'tripod', 1.5, 4.0, feedback=Feedback(hexapod))
    assert not r.fell and r.bl_per_stride >= 0.5

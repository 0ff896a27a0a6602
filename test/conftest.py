"""Test isolation: every run gets its own random ROS domain, on loopback only, and its own
limit-cycle cache (never the user's)."""

import os
import random

import pytest

os.environ.setdefault('ROS_DOMAIN_ID', str(random.SystemRandom().randint(1, 100)))
os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')


@pytest.fixture(scope='session', autouse=True)
def cycle_cache_dir(tmp_path_factory):
    """``CPG_ROS_CACHE_DIR`` (``cpg_ros.cycles.cycle_cache``) in this run's temporary
    directory, for the nodes in this process and the processes the tests start."""
    path = tmp_path_factory.mktemp('cycle_cache')
    old = os.environ.get('CPG_ROS_CACHE_DIR')
    os.environ['CPG_ROS_CACHE_DIR'] = str(path)
    yield path
    if old is None:
        os.environ.pop('CPG_ROS_CACHE_DIR', None)
    else:
        os.environ['CPG_ROS_CACHE_DIR'] = old


@pytest.fixture(scope='module')
def ros():
    """rclpy initialised for one test module (ROS tests name it in ``pytestmark``)."""
    import rclpy
    rclpy.init()
    yield
    rclpy.try_shutdown()

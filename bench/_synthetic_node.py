"""cpg_node for any leg count: ``_synthetic_node.py LEGS [ros args...]``.

For a leg count the library has gaits for, this is plain ``cpg_node``. Otherwise it writes
a gaits file with the synthetic walk of ``synthetic.py`` (the quadruped walk's parameters on
the bigger network) and runs ``cpg_node`` on it with the cycle supply's cache lookup
(``CycleJob.cached``) replaced by the synthetic cycle (no limit-cycle computation), so the
node's per-tick work is the real one.
"""

import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import synthetic  # noqa: E402

from cpg_ros.ros import cpg_node  # noqa: E402


def main():
    legs = int(sys.argv[1])
    ros = list(sys.argv[2:]) or ['--ros-args']
    if legs in synthetic.LIB.leg_counts():
        sys.argv = ['cpg_node'] + ros + ['-p', f'legs:={legs}']
        return cpg_node.main()
    fd, path = tempfile.mkstemp(prefix='cpg_bench_gaits_', suffix='.yaml')
    os.close(fd)
    try:
        synthetic.write_library(legs, path)
        from cpg_ros.cycles import cycle_supply
        cycle_supply.CycleJob.cached = lambda job, cache: (job.gait,
                                                           synthetic.synthetic_cycle(job.gait))
        sys.argv = ['cpg_node'] + ros + ['-p', f'legs:={legs}', '-p', f'gaits_file:={path}']
        return cpg_node.main()
    finally:
        os.unlink(path)


if __name__ == '__main__':
    sys.exit(main())

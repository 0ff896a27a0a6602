"""cpg_ros: the modular CPG network of Golubitsky, Stewart, Buono and Collins (1998).

The mathematical core (``cells``, ``network``, ``symmetry``, ``gaits``, ``stability``,
``simulation``, ``phases``) is plain numpy/scipy and imports no rclpy.
"""

__version__ = '0.1.0'   # as setup.py and package.xml

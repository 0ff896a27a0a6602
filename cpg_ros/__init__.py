"""cpg_ros: the modular CPG network of Golubitsky, Stewart, Buono and Collins (1998).

Layers (docs/design.md): ``model`` (the paper), ``analysis``, ``rhythm``, ``cycles``,
``body``, ``scheduling`` and ``sim`` are plain numpy/scipy (MuJoCo for ``sim``) and import no
rclpy; ``ros`` holds the nodes, ``cli`` the ``cpg`` command.
"""

__version__ = '0.1.0'   # as setup.py and package.xml

"""``python -m cpg_ros.cli``: the ``cpg`` command."""

import sys

from cpg_ros.cli import main

sys.exit(main())

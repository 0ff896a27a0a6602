"""The supply of limit cycles: cached on disk (``cycle_cache``), computed behind the first
gait in a worker process (``worker``, ``cycle_supply``), and designed for leg counts the
library has no gaits for (``gait_design``). No ROS."""

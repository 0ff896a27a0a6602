"""The rhythm: the network integrated in real time (``pattern_generator``), steered gait
switches (``steering``), many ticks at once (``batching``), the gaits' limit cycles
(``limit_cycle``) and the network's own setpoints (``setpoints``). No ROS."""

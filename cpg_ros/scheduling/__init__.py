"""The node's scheduling, free of ROS: the samples of the tick grid computed ahead
(``lookahead``) from a source of setpoints (``sources``)."""

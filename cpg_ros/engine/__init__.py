"""The output stage of the CPG, free of ROS: leg phases from the network, foot paths, leg
kinematics and robot profiles (see each module)."""

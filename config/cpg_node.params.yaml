# Every parameter of cpg_node with its default (4 legs), for
#   ros2 run cpg_ros cpg_node --ros-args --params-file <this file>
# `/**` applies it to the node whatever its name and namespace. Ranges and meanings: README.
/**:
  ros__parameters:
    robot: ''                   # a profile (unitree_go2), a path, a .urdf, or robot_description
    robot_description: ''       # a URDF, for robot:=robot_description (else the topic's)
    robot_overlay: ''           # with a URDF: what it cannot know (cpg profile --help)
    robot_description_timeout: 10.0   # s, 0.1..600: wait for the robot_description topic
    legs: 4                     # even, 2..200, read-only (with a robot: the profile's)
    gait: walk                  # a gait of the library for `legs`, stand, or auto (robot)
    gaits_file: ''              # empty: the package's config/gaits.yaml; read-only
    rate_hz: 200.0              # 1..2000
    stride_frequency_hz: 1.0    # 0.05..10
    leg_names: [left_hind, right_hind, left_fore, right_fore]   # cell order; read-only
    hip_amplitude: 0.3          # rad, 0..pi
    hip_offset: 0.0             # rad, -pi..pi
    knee_amplitude: 0.3         # rad, 0..pi
    knee_offset: 0.0            # rad, -pi..pi
    outputs: [joint_state]      # and/or forward_command, joint_trajectory; read-only
    command_joints: ['']        # the controllers' joint order; [''] = the node's; read-only
    forward_command_topic: forward_position_controller/commands      # read-only
    trajectory_topic: joint_trajectory_controller/joint_trajectory    # read-only
    trajectory_rate_hz: 50.0    # 1..500
    trajectory_horizon_s: 0.1   # s, 0.01..2
    per_leg_topics: true        # also ~/legs/<leg>; read-only
    autostart: true             # configure and activate once spinning; read-only
    design_timeout: 60.0        # s, 0..3600: longest wait for the first limit cycle; read-only
    use_sim_time: false         # follow /clock
    # With a robot profile (robot: unitree_go2) the node declares these instead of the four
    # hip_/knee_ parameters (defaults shown; ranges from the profile):
    # step_length: 0.0          # m a stride without ~/cmd_vel; 0: each gait's own
    # swing_height: 0.0         # m; 0: each gait's own
    # body_height: 0.0          # m; 0: the profile's
    # cmd_vel_timeout: 0.5      # s, 0.05..60
    # joint_compensation: true  # targets made for the joints to follow; read-only
    # joint_adaptation: true    # the joints' damping estimated from joint_states
    # joint_states_timeout: 0.1 # s, 0.01..10: older joint_states adapt nothing
    # feedback: true            # the closed loop on joint_states, imu, odom, foot_contacts
    # feedback_timeout: 0.1     # s, 0.01..10: an older input's terms are open loop

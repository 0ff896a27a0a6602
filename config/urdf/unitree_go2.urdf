<?xml version="1.0" encoding="utf-8"?>
<!-- Unitree Go2, for cpg_ros: written by hand from the facts of config/robots/unitree_go2.yaml
     (joint names, axes, ranges, torque limits, link lengths, masses) and the public Go2 model's
     numbers (go2_description's URDF: its link frames, joint origins, inertials, collision
     shapes and sensor links); the joints' <dynamics> (damping 2 N m s/rad, friction 0.2 N m)
     are the profile's, MuJoCo Menagerie's unitree_go2/go2.xml. Its purpose is `cpg profile` (from a URDF) and its tests: it has the
     structure of the robot's description package (a root link, the trunk, sensor and head
     links on fixed joints, side links on the calves, the feet as fixed leaf links, a
     ros2_control block), so the profile generator meets what a ROS user's robot_description
     holds. The visual meshes are named as the description package names them and are not
     shipped (nothing here loads them). -->
<robot name="go2_description">
  <link name="base"/>
  <joint name="base_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="base"/>
    <child link="base_link"/>
  </joint>
  <link name="base_link">
    <inertial>
      <origin xyz="0.021112 0 -0.005366" rpy="0 0 0"/>
      <mass value="6.921"/>
      <inertia ixx="0.02448" ixy="0.00012166" ixz="0.0014849" iyy="0.098077" iyz="-3.12e-05"
               izz="0.107"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://go2_description/dae/base.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3762 0.0935 0.114"/></geometry>
    </collision>
  </link>

  <link name="Head_upper">
    <inertial>
      <mass value="0.001"/>
      <inertia ixx="9.6e-06" ixy="0" ixz="0" iyy="9.6e-06" iyz="0" izz="9.6e-06"/>
    </inertial>
    <collision><geometry><cylinder radius="0.05" length="0.09"/></geometry></collision>
  </link>
  <joint name="Head_upper_joint" type="fixed">
    <origin xyz="0.285 0 0.01" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="Head_upper"/>
  </joint>
  <link name="Head_lower">
    <inertial>
      <mass value="0.001"/>
      <inertia ixx="9.6e-06" ixy="0" ixz="0" iyy="9.6e-06" iyz="0" izz="9.6e-06"/>
    </inertial>
    <collision><geometry><sphere radius="0.047"/></geometry></collision>
  </link>
  <joint name="Head_lower_joint" type="fixed">
    <origin xyz="0.008 0 -0.07" rpy="0 0 0"/>
    <parent link="Head_upper"/>
    <child link="Head_lower"/>
  </joint>
  <link name="imu"/>
  <joint name="imu_joint" type="fixed">
    <origin xyz="-0.02557 0 0.04232" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="imu"/>
  </joint>
  <link name="radar"/>
  <joint name="radar_joint" type="fixed">
    <origin xyz="0.28945 0 -0.046825" rpy="0 2.8782 0"/>
    <parent link="base_link"/>
    <child link="radar"/>
  </joint>

  <!-- FL: left fore -->
  <joint name="FL_hip_joint" type="revolute">
    <origin xyz="0.1934 0.0465 0" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="FL_hip"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0472" upper="1.0472" effort="23.7" velocity="30.1"/>
    <dynamics damping="2.0" friction="0.2"/>
  </joint>
  <link name="FL_hip">
    <inertial>
      <origin xyz="-0.0054 0.00194 -0.000105" rpy="0 0 0"/>
      <mass value="0.678"/>
      <inertia ixx="0.00048" ixy="-3.01e-06" ixz="1.11e-06" iyy="0.000884" iyz="-1.42e-06"
               izz="0.000596"/>
    </inertial>
    <visual><geometry><mesh filename="package://go2_description/dae/hip.dae"/></geometry></visual>
    <collision>
      <origin xyz="0 0.08 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder length="0.04" radius="0.046"/></geometry>
    </collision>
  </link>
  <joint name="FL_thigh_joint" type="revolute">
    <origin xyz="0 0.0955 0" rpy="0 0 0"/>
    <parent link="FL_hip"/>
    <child link="FL_thigh"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5708" upper="3.4907" effort="23.7" velocity="30.1"/>
    <dynamics damping="2.0" friction="0.2"/>
  </joint>
  <link name="FL_thigh">
    <inertial>
      <origin xyz="-0.00374 -0.0223 -0.0327" rpy="0 0 0"/>
      <mass value="1.152"/>
      <inertia ixx="0.00584" ixy="8.72e-05" ixz="-0.000289" iyy="0.0058" iyz="0.000808"
               izz="0.00103"/>
    </inertial>
    <visual><geometry><mesh filename="package://go2_description/dae/thigh.dae"/></geometry></visual>
    <collision>
      <origin xyz="0 0 -0.1065" rpy="0 1.5707963267948966 0"/>
      <geometry><box size="0.213 0.0245 0.034"/></geometry>
    </collision>
  </link>
  <joint name="FL_calf_joint" type="revolute">
    <origin xyz="0 0 -0.213" rpy="0 0 0"/>
    <parent link="FL_thigh"/>
    <child link="FL_calf"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.7227" upper="-0.83776" effort="45.43" velocity="15.70"/>
    <dynamics damping="2.0" friction="0.2"/>
  </joint>
  <link name="FL_calf">
    <inertial>
      <origin xyz="0.00548 -0.000975 -0.115" rpy="0 0 0"/>
      <mass value="0.154"/>
      <inertia ixx="0.00108" ixy="3.4e-07" ixz="1.72e-05" iyy="0.0011" iyz="8.28e-06"
               izz="3.29e-05"/>
    </inertial>
    <visual><geometry><mesh filename="package://go2_description/dae/calf.dae"/></geometry></visual>
    <collision>
      <origin xyz="0.008 0 -0.06" rpy="0 -0.21 0"/>
      <geometry><cylinder length="0.12" radius="0.012"/></geometry>
    </collision>
  </link>
  <link name="FL_calflower">
    <collision><geometry><cylinder length="0.065" radius="0.011"/></geometry></collision>
  </link>
  <joint name="FL_calflower_joint" type="fixed">
    <origin xyz="0.020 0 -0.148" rpy="0 0.05 0"/>
    <parent link="FL_calf"/>
    <child link="FL_calflower"/>
  </joint>
  <link name="FL_calflower1">
    <collision><geometry><cylinder length="0.03" radius="0.0155"/></geometry></collision>
  </link>
  <joint name="FL_calflower1_joint" type="fixed">
    <origin xyz="-0.01 0 -0.04" rpy="0 0.48 0"/>
    <parent link="FL_calflower"/>
    <child link="FL_calflower1"/>
  </joint>
  <link name="FL_foot">
    <inertial>
      <mass value="0.04"/>
      <inertia ixx="9.6e-06" ixy="0" ixz="0" iyy="9.6e-06" iyz="0" izz="9.6e-06"/>
    </inertial>
    <visual><geometry><mesh filename="package://go2_description/dae/foot.dae"/></geometry></visual>
    <collision>
      <origin xyz="-0.002 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.022"/></geometry>
    </collision>
  </link>
  <joint name="FL_foot_joint" type="fixed">
    <origin xyz="0 0 -0.213" rpy="0 0 0"/>
    <parent link="FL_calf"/>
    <child link="FL_foot"/>
  </joint>

  <!-- FR: right fore -->
  <joint name="FR_hip_joint" type="revolute">
    <origin xyz="0.1934 -0.0465 0" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="FR_hip"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0472" upper="1.0472" effort="23.7" velocity="30.1"/>
    <dynamics damping="2.0" friction="0.2"/>
  </joint>
  <link name="FR_hip">
    <inertial>
      <origin xyz="-0.0054 -0.00194 -0.000105" rpy="0 0 0"/>
      <mass value="0.678"/>
      <inertia ixx="0.00048" ixy="3.01e-06" ixz="1.11e-06" iyy="0.000884" iyz="1.42e-06"
               izz="0.000596"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="3.1415 0 0"/>
      <geometry><mesh filename="package://go2_description/dae/hip.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 -0.08 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder length="0.04" radius="0.046"/></geometry>
    </collision>
  </link>
  <joint name="FR_thigh_joint" type="revolute">
    <origin xyz="0 -0.0955 0" rpy="0 0 0"/>
    <parent link="FR_hip"/>
    <child link="FR_thigh"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5708" upper="3.4907" effort="23.7" velocity="30.1"/>
    <dynamics damping="2.0" friction="0.2"/>
  </joint>
  <link name="FR_thigh">
    <inertial>
      <origin xyz="-0.00374 0.0223 -0.0327" rpy="0 0 0"/>
      <mass value="1.152"/>
      <inertia ixx="0.00584" ixy="-8.72e-05" ixz="-0.000289" iyy="0.0058" iyz="-0.000808"
               izz="0.00103"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://go2_description/dae/thigh_mirror.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.1065" rpy="0 1.5707963267948966 0"/>
      <geometry><box size="0.213 0.0245 0.034"/></geometry>
    </collision>
  </link>
  <joint name="FR_calf_joint" type="revolute">
    <origin xyz="0 0 -0.213" rpy="0 0 0"/>
    <parent link="FR_thigh"/>
    <child link="FR_calf"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.7227" upper="-0.83776" effort="45.43" velocity="15.70"/>
    <dynamics damping="2.0" friction="0.2"/>
  </joint>
  <link name="FR_calf">
    <inertial>
      <origin xyz="0.00548 0.000975 -0.115" rpy="0 0 0"/>
      <mass value="0.154"/>
      <inertia ixx="0.00108" ixy="-3.4e-07" ixz="1.72e-05" iyy="0.0011" iyz="-8.28e-06"
               izz="3.29e-05"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://go2_description/dae/calf_mirror.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.01 0 -0.06" rpy="0 -0.2 0"/>
      <geometry><cylinder length="0.12" radius="0.013"/></geometry>
    </collision>
  </link>
  <link name="FR_calflower">
    <collision><geometry><cylinder length="0.065" radius="0.011"/></geometry></collision>
  </link>
  <joint name="FR_calflower_joint" type="fixed">
    <origin xyz="0.020 0 -0.148" rpy="0 0.05 0"/>
    <parent link="FR_calf"/>
    <child link="FR_calflower"/>
  </joint>
  <link name="FR_calflower1">
    <collision><geometry><cylinder length="0.03" radius="0.0155"/></geometry></collision>
  </link>
  <joint name="FR_calflower1_joint" type="fixed">
    <origin xyz="-0.01 0 -0.04" rpy="0 0.48 0"/>
    <parent link="FR_calflower"/>
    <child link="FR_calflower1"/>
  </joint>
  <link name="FR_foot">
    <inertial>
      <mass value="0.04"/>
      <inertia ixx="9.6e-06" ixy="0" ixz="0" iyy="9.6e-06" iyz="0" izz="9.6e-06"/>
    </inertial>
    <visual><geometry><mesh filename="package://go2_description/dae/foot.dae"/></geometry></visual>
    <collision>
      <origin xyz="-0.002 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.022"/></geometry>
    </collision>
  </link>
  <joint name="FR_foot_joint" type="fixed">
    <origin xyz="0 0 -0.213" rpy="0 0 0"/>
    <parent link="FR_calf"/>
    <child link="FR_foot"/>
  </joint>

  <!-- RL: left hind -->
  <joint name="RL_hip_joint" type="revolute">
    <origin xyz="-0.1934 0.0465 0" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="RL_hip"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0472" upper="1.0472" effort="23.7" velocity="30.1"/>
    <dynamics damping="2.0" friction="0.2"/>
  </joint>
  <link name="RL_hip">
    <inertial>
      <origin xyz="0.0054 0.00194 -0.000105" rpy="0 0 0"/>
      <mass value="0.678"/>
      <inertia ixx="0.00048" ixy="3.01e-06" ixz="-1.11e-06" iyy="0.000884" iyz="-1.42e-06"
               izz="0.000596"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 3.1415 0"/>
      <geometry><mesh filename="package://go2_description/dae/hip.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0.08 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder length="0.04" radius="0.046"/></geometry>
    </collision>
  </link>
  <joint name="RL_thigh_joint" type="revolute">
    <origin xyz="0 0.0955 0" rpy="0 0 0"/>
    <parent link="RL_hip"/>
    <child link="RL_thigh"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5236" upper="4.5379" effort="23.7" velocity="30.1"/>
    <dynamics damping="2.0" friction="0.2"/>
  </joint>
  <link name="RL_thigh">
    <inertial>
      <origin xyz="-0.00374 -0.0223 -0.0327" rpy="0 0 0"/>
      <mass value="1.152"/>
      <inertia ixx="0.00584" ixy="8.72e-05" ixz="-0.000289" iyy="0.0058" iyz="0.000808"
               izz="0.00103"/>
    </inertial>
    <visual><geometry><mesh filename="package://go2_description/dae/thigh.dae"/></geometry></visual>
    <collision>
      <origin xyz="0 0 -0.1065" rpy="0 1.5707963267948966 0"/>
      <geometry><box size="0.213 0.0245 0.034"/></geometry>
    </collision>
  </link>
  <joint name="RL_calf_joint" type="revolute">
    <origin xyz="0 0 -0.213" rpy="0 0 0"/>
    <parent link="RL_thigh"/>
    <child link="RL_calf"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.7227" upper="-0.83776" effort="45.43" velocity="15.70"/>
    <dynamics damping="2.0" friction="0.2"/>
  </joint>
  <link name="RL_calf">
    <inertial>
      <origin xyz="0.00548 -0.000975 -0.115" rpy="0 0 0"/>
      <mass value="0.154"/>
      <inertia ixx="0.00108" ixy="3.4e-07" ixz="1.72e-05" iyy="0.0011" iyz="8.28e-06"
               izz="3.29e-05"/>
    </inertial>
    <visual><geometry><mesh filename="package://go2_description/dae/calf.dae"/></geometry></visual>
    <collision>
      <origin xyz="0.01 0 -0.06" rpy="0 -0.2 0"/>
      <geometry><cylinder length="0.12" radius="0.013"/></geometry>
    </collision>
  </link>
  <link name="RL_calflower">
    <collision><geometry><cylinder length="0.065" radius="0.011"/></geometry></collision>
  </link>
  <joint name="RL_calflower_joint" type="fixed">
    <origin xyz="0.020 0 -0.148" rpy="0 0.05 0"/>
    <parent link="RL_calf"/>
    <child link="RL_calflower"/>
  </joint>
  <link name="RL_calflower1">
    <collision><geometry><cylinder length="0.03" radius="0.0155"/></geometry></collision>
  </link>
  <joint name="RL_calflower1_joint" type="fixed">
    <origin xyz="-0.01 0 -0.04" rpy="0 0.48 0"/>
    <parent link="RL_calflower"/>
    <child link="RL_calflower1"/>
  </joint>
  <link name="RL_foot">
    <inertial>
      <mass value="0.04"/>
      <inertia ixx="9.6e-06" ixy="0" ixz="0" iyy="9.6e-06" iyz="0" izz="9.6e-06"/>
    </inertial>
    <visual><geometry><mesh filename="package://go2_description/dae/foot.dae"/></geometry></visual>
    <collision>
      <origin xyz="-0.002 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.022"/></geometry>
    </collision>
  </link>
  <joint name="RL_foot_joint" type="fixed">
    <origin xyz="0 0 -0.213" rpy="0 0 0"/>
    <parent link="RL_calf"/>
    <child link="RL_foot"/>
  </joint>

  <!-- RR: right hind -->
  <joint name="RR_hip_joint" type="revolute">
    <origin xyz="-0.1934 -0.0465 0" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="RR_hip"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0472" upper="1.0472" effort="23.7" velocity="30.1"/>
    <dynamics damping="2.0" friction="0.2"/>
  </joint>
  <link name="RR_hip">
    <inertial>
      <origin xyz="0.0054 -0.00194 -0.000105" rpy="0 0 0"/>
      <mass value="0.678"/>
      <inertia ixx="0.00048" ixy="-3.01e-06" ixz="-1.11e-06" iyy="0.000884" iyz="1.42e-06"
               izz="0.000596"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="3.1415 3.1415 0"/>
      <geometry><mesh filename="package://go2_description/dae/hip.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 -0.08 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder length="0.04" radius="0.046"/></geometry>
    </collision>
  </link>
  <joint name="RR_thigh_joint" type="revolute">
    <origin xyz="0 -0.0955 0" rpy="0 0 0"/>
    <parent link="RR_hip"/>
    <child link="RR_thigh"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5236" upper="4.5379" effort="23.7" velocity="30.1"/>
    <dynamics damping="2.0" friction="0.2"/>
  </joint>
  <link name="RR_thigh">
    <inertial>
      <origin xyz="-0.00374 0.0223 -0.0327" rpy="0 0 0"/>
      <mass value="1.152"/>
      <inertia ixx="0.00584" ixy="-8.72e-05" ixz="-0.000289" iyy="0.0058" iyz="-0.000808"
               izz="0.00103"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://go2_description/dae/thigh_mirror.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.1065" rpy="0 1.5707963267948966 0"/>
      <geometry><box size="0.213 0.0245 0.034"/></geometry>
    </collision>
  </link>
  <joint name="RR_calf_joint" type="revolute">
    <origin xyz="0 0 -0.213" rpy="0 0 0"/>
    <parent link="RR_thigh"/>
    <child link="RR_calf"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.7227" upper="-0.83776" effort="45.43" velocity="15.70"/>
    <dynamics damping="2.0" friction="0.2"/>
  </joint>
  <link name="RR_calf">
    <inertial>
      <origin xyz="0.00548 0.000975 -0.115" rpy="0 0 0"/>
      <mass value="0.154"/>
      <inertia ixx="0.00108" ixy="-3.4e-07" ixz="1.72e-05" iyy="0.0011" iyz="-8.28e-06"
               izz="3.29e-05"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://go2_description/dae/calf_mirror.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.01 0 -0.06" rpy="0 -0.2 0"/>
      <geometry><cylinder length="0.12" radius="0.013"/></geometry>
    </collision>
  </link>
  <link name="RR_calflower">
    <collision><geometry><cylinder length="0.065" radius="0.011"/></geometry></collision>
  </link>
  <joint name="RR_calflower_joint" type="fixed">
    <origin xyz="0.020 0 -0.148" rpy="0 0.05 0"/>
    <parent link="RR_calf"/>
    <child link="RR_calflower"/>
  </joint>
  <link name="RR_calflower1">
    <collision><geometry><cylinder length="0.03" radius="0.0155"/></geometry></collision>
  </link>
  <joint name="RR_calflower1_joint" type="fixed">
    <origin xyz="-0.01 0 -0.04" rpy="0 0.48 0"/>
    <parent link="RR_calflower"/>
    <child link="RR_calflower1"/>
  </joint>
  <link name="RR_foot">
    <inertial>
      <mass value="0.04"/>
      <inertia ixx="9.6e-06" ixy="0" ixz="0" iyy="9.6e-06" iyz="0" izz="9.6e-06"/>
    </inertial>
    <visual><geometry><mesh filename="package://go2_description/dae/foot.dae"/></geometry></visual>
    <collision>
      <origin xyz="-0.002 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.022"/></geometry>
    </collision>
  </link>
  <joint name="RR_foot_joint" type="fixed">
    <origin xyz="0 0 -0.213" rpy="0 0 0"/>
    <parent link="RR_calf"/>
    <child link="RR_foot"/>
  </joint>

  <!-- as a ros2_control robot_description has it (a profile reader ignores this block) -->
  <ros2_control name="Go2System" type="system">
    <hardware><plugin>mock_components/GenericSystem</plugin></hardware>
    <joint name="FL_hip_joint"><command_interface name="position"/><state_interface name="position"/></joint>
    <joint name="FL_thigh_joint"><command_interface name="position"/><state_interface name="position"/></joint>
    <joint name="FL_calf_joint"><command_interface name="position"/><state_interface name="position"/></joint>
    <joint name="FR_hip_joint"><command_interface name="position"/><state_interface name="position"/></joint>
    <joint name="FR_thigh_joint"><command_interface name="position"/><state_interface name="position"/></joint>
    <joint name="FR_calf_joint"><command_interface name="position"/><state_interface name="position"/></joint>
    <joint name="RL_hip_joint"><command_interface name="position"/><state_interface name="position"/></joint>
    <joint name="RL_thigh_joint"><command_interface name="position"/><state_interface name="position"/></joint>
    <joint name="RL_calf_joint"><command_interface name="position"/><state_interface name="position"/></joint>
    <joint name="RR_hip_joint"><command_interface name="position"/><state_interface name="position"/></joint>
    <joint name="RR_thigh_joint"><command_interface name="position"/><state_interface name="position"/></joint>
    <joint name="RR_calf_joint"><command_interface name="position"/><state_interface name="position"/></joint>
  </ros2_control>
</robot>

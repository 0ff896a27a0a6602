<?xml version="1.0" encoding="utf-8"?>
<!-- The project's hexapod (config/robots/hexapod.yaml: its own design, no real robot), as a
     URDF: written from that profile's design numbers. Body frame x forward, y left, z up.
     Each leg: the coxa joint at its mount, its frame turned by the mount direction (yaw 55 deg
     fore, 90 middle, 125 hind), the coxa 0.05 m out, the femur 0.12 m, the tibia 0.16 m to the
     foot sphere's centre (a fixed foot link, radius 0.015 m). Joint angles are the servos':
     the coxa positive swinging the foot forward on both sides (axis down on the left), the
     femur positive raising it, the tibia 0 at a right angle below the femur and positive
     folding it in. Masses: trunk 2.0 kg, a leg 0.10 + 0.15 + 0.08 + 0.02 kg; 8 N m servos,
     their <dynamics> the profile's joint_dynamics (damping 0.1 N m s/rad, friction 0.2 N m). -->
<robot name="hexapod">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.006" ixy="0" ixz="0" iyy="0.0222" iyz="0" izz="0.027"/>
    </inertial>
    <collision><geometry><box size="0.36 0.18 0.06"/></geometry></collision>
  </link>

  <!-- LF -->
  <joint name="LF_coxa" type="revolute">
    <origin xyz="0.15 0.08 0" rpy="0 0 0.9599"/>
    <parent link="base_link"/>
    <child link="LF_coxa_link"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.9" upper="0.9" effort="8.0" velocity="6.0"/>
    <dynamics damping="0.1" friction="0.2"/>
  </joint>
  <link name="LF_coxa_link">
    <inertial>
      <origin xyz="0.025 0 0" rpy="0 0 0"/>
      <mass value="0.10"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="3e-05"/>
    </inertial>
  </link>
  <joint name="LF_femur" type="revolute">
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <parent link="LF_coxa_link"/>
    <child link="LF_femur_link"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.2" upper="1.4" effort="8.0" velocity="6.0"/>
    <dynamics damping="0.1" friction="0.2"/>
  </joint>
  <link name="LF_femur_link">
    <inertial>
      <origin xyz="0.06 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="0.00019" iyz="0" izz="0.00019"/>
    </inertial>
    <collision>
      <origin xyz="0.06 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder length="0.12" radius="0.01"/></geometry>
    </collision>
  </link>
  <joint name="LF_tibia" type="revolute">
    <origin xyz="0.12 0 0" rpy="0 1.5707963267948966 0"/>
    <parent link="LF_femur_link"/>
    <child link="LF_tibia_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3" upper="1.3" effort="8.0" velocity="6.0"/>
    <dynamics damping="0.1" friction="0.2"/>
  </joint>
  <link name="LF_tibia_link">
    <inertial>
      <origin xyz="0.08 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="3e-06" ixy="0" ixz="0" iyy="0.00017" iyz="0" izz="0.00017"/>
    </inertial>
    <collision>
      <origin xyz="0.0725 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder length="0.145" radius="0.008"/></geometry>
    </collision>
  </link>
  <joint name="LF_foot_joint" type="fixed">
    <origin xyz="0.16 0 0" rpy="0 0 0"/>
    <parent link="LF_tibia_link"/>
    <child link="LF_foot"/>
  </joint>
  <link name="LF_foot">
    <inertial>
      <mass value="0.02"/>
      <inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="2e-06"/>
    </inertial>
    <collision><geometry><sphere radius="0.015"/></geometry></collision>
  </link>

  <!-- RF -->
  <joint name="RF_coxa" type="revolute">
    <origin xyz="0.15 -0.08 0" rpy="0 0 -0.9599"/>
    <parent link="base_link"/>
    <child link="RF_coxa_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.9" upper="0.9" effort="8.0" velocity="6.0"/>
    <dynamics damping="0.1" friction="0.2"/>
  </joint>
  <link name="RF_coxa_link">
    <inertial>
      <origin xyz="0.025 0 0" rpy="0 0 0"/>
      <mass value="0.10"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="3e-05"/>
    </inertial>
  </link>
  <joint name="RF_femur" type="revolute">
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <parent link="RF_coxa_link"/>
    <child link="RF_femur_link"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.2" upper="1.4" effort="8.0" velocity="6.0"/>
    <dynamics damping="0.1" friction="0.2"/>
  </joint>
  <link name="RF_femur_link">
    <inertial>
      <origin xyz="0.06 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="0.00019" iyz="0" izz="0.00019"/>
    </inertial>
    <collision>
      <origin xyz="0.06 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder length="0.12" radius="0.01"/></geometry>
    </collision>
  </link>
  <joint name="RF_tibia" type="revolute">
    <origin xyz="0.12 0 0" rpy="0 1.5707963267948966 0"/>
    <parent link="RF_femur_link"/>
    <child link="RF_tibia_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3" upper="1.3" effort="8.0" velocity="6.0"/>
    <dynamics damping="0.1" friction="0.2"/>
  </joint>
  <link name="RF_tibia_link">
    <inertial>
      <origin xyz="0.08 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="3e-06" ixy="0" ixz="0" iyy="0.00017" iyz="0" izz="0.00017"/>
    </inertial>
    <collision>
      <origin xyz="0.0725 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder length="0.145" radius="0.008"/></geometry>
    </collision>
  </link>
  <joint name="RF_foot_joint" type="fixed">
    <origin xyz="0.16 0 0" rpy="0 0 0"/>
    <parent link="RF_tibia_link"/>
    <child link="RF_foot"/>
  </joint>
  <link name="RF_foot">
    <inertial>
      <mass value="0.02"/>
      <inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="2e-06"/>
    </inertial>
    <collision><geometry><sphere radius="0.015"/></geometry></collision>
  </link>

  <!-- LM -->
  <joint name="LM_coxa" type="revolute">
    <origin xyz="0 0.08 0" rpy="0 0 1.5708"/>
    <parent link="base_link"/>
    <child link="LM_coxa_link"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.9" upper="0.9" effort="8.0" velocity="6.0"/>
    <dynamics damping="0.1" friction="0.2"/>
  </joint>
  <link name="LM_coxa_link">
    <inertial>
      <origin xyz="0.025 0 0" rpy="0 0 0"/>
      <mass value="0.10"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="3e-05"/>
    </inertial>
  </link>
  <joint name="LM_femur" type="revolute">
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <parent link="LM_coxa_link"/>
    <child link="LM_femur_link"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.2" upper="1.4" effort="8.0" velocity="6.0"/>
    <dynamics damping="0.1" friction="0.2"/>
  </joint>
  <link name="LM_femur_link">
    <inertial>
      <origin xyz="0.06 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="0.00019" iyz="0" izz="0.00019"/>
    </inertial>
    <collision>
      <origin xyz="0.06 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder length="0.12" radius="0.01"/></geometry>
    </collision>
  </link>
  <joint name="LM_tibia" type="revolute">
    <origin xyz="0.12 0 0" rpy="0 1.5707963267948966 0"/>
    <parent link="LM_femur_link"/>
    <child link="LM_tibia_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3" upper="1.3" effort="8.0" velocity="6.0"/>
    <dynamics damping="0.1" friction="0.2"/>
  </joint>
  <link name="LM_tibia_link">
    <inertial>
      <origin xyz="0.08 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="3e-06" ixy="0" ixz="0" iyy="0.00017" iyz="0" izz="0.00017"/>
    </inertial>
    <collision>
      <origin xyz="0.0725 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder length="0.145" radius="0.008"/></geometry>
    </collision>
  </link>
  <joint name="LM_foot_joint" type="fixed">
    <origin xyz="0.16 0 0" rpy="0 0 0"/>
    <parent link="LM_tibia_link"/>
    <child link="LM_foot"/>
  </joint>
  <link name="LM_foot">
    <inertial>
      <mass value="0.02"/>
      <inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="2e-06"/>
    </inertial>
    <collision><geometry><sphere radius="0.015"/></geometry></collision>
  </link>

  <!-- RM -->
  <joint name="RM_coxa" type="revolute">
    <origin xyz="0 -0.08 0" rpy="0 0 -1.5708"/>
    <parent link="base_link"/>
    <child link="RM_coxa_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.9" upper="0.9" effort="8.0" velocity="6.0"/>
    <dynamics damping="0.1" friction="0.2"/>
  </joint>
  <link name="RM_coxa_link">
    <inertial>
      <origin xyz="0.025 0 0" rpy="0 0 0"/>
      <mass value="0.10"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="3e-05"/>
    </inertial>
  </link>
  <joint name="RM_femur" type="revolute">
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <parent link="RM_coxa_link"/>
    <child link="RM_femur_link"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.2" upper="1.4" effort="8.0" velocity="6.0"/>
    <dynamics damping="0.1" friction="0.2"/>
  </joint>
  <link name="RM_femur_link">
    <inertial>
      <origin xyz="0.06 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="0.00019" iyz="0" izz="0.00019"/>
    </inertial>
    <collision>
      <origin xyz="0.06 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder length="0.12" radius="0.01"/></geometry>
    </collision>
  </link>
  <joint name="RM_tibia" type="revolute">
    <origin xyz="0.12 0 0" rpy="0 1.5707963267948966 0"/>
    <parent link="RM_femur_link"/>
    <child link="RM_tibia_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3" upper="1.3" effort="8.0" velocity="6.0"/>
    <dynamics damping="0.1" friction="0.2"/>
  </joint>
  <link name="RM_tibia_link">
    <inertial>
      <origin xyz="0.08 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="3e-06" ixy="0" ixz="0" iyy="0.00017" iyz="0" izz="0.00017"/>
    </inertial>
    <collision>
      <origin xyz="0.0725 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder length="0.145" radius="0.008"/></geometry>
    </collision>
  </link>
  <joint name="RM_foot_joint" type="fixed">
    <origin xyz="0.16 0 0" rpy="0 0 0"/>
    <parent link="RM_tibia_link"/>
    <child link="RM_foot"/>
  </joint>
  <link name="RM_foot">
    <inertial>
      <mass value="0.02"/>
      <inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="2e-06"/>
    </inertial>
    <collision><geometry><sphere radius="0.015"/></geometry></collision>
  </link>

  <!-- LH -->
  <joint name="LH_coxa" type="revolute">
    <origin xyz="-0.15 0.08 0" rpy="0 0 2.1817"/>
    <parent link="base_link"/>
    <child link="LH_coxa_link"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.9" upper="0.9" effort="8.0" velocity="6.0"/>
    <dynamics damping="0.1" friction="0.2"/>
  </joint>
  <link name="LH_coxa_link">
    <inertial>
      <origin xyz="0.025 0 0" rpy="0 0 0"/>
      <mass value="0.10"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="3e-05"/>
    </inertial>
  </link>
  <joint name="LH_femur" type="revolute">
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <parent link="LH_coxa_link"/>
    <child link="LH_femur_link"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.2" upper="1.4" effort="8.0" velocity="6.0"/>
    <dynamics damping="0.1" friction="0.2"/>
  </joint>
  <link name="LH_femur_link">
    <inertial>
      <origin xyz="0.06 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="0.00019" iyz="0" izz="0.00019"/>
    </inertial>
    <collision>
      <origin xyz="0.06 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder length="0.12" radius="0.01"/></geometry>
    </collision>
  </link>
  <joint name="LH_tibia" type="revolute">
    <origin xyz="0.12 0 0" rpy="0 1.5707963267948966 0"/>
    <parent link="LH_femur_link"/>
    <child link="LH_tibia_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3" upper="1.3" effort="8.0" velocity="6.0"/>
    <dynamics damping="0.1" friction="0.2"/>
  </joint>
  <link name="LH_tibia_link">
    <inertial>
      <origin xyz="0.08 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="3e-06" ixy="0" ixz="0" iyy="0.00017" iyz="0" izz="0.00017"/>
    </inertial>
    <collision>
      <origin xyz="0.0725 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder length="0.145" radius="0.008"/></geometry>
    </collision>
  </link>
  <joint name="LH_foot_joint" type="fixed">
    <origin xyz="0.16 0 0" rpy="0 0 0"/>
    <parent link="LH_tibia_link"/>
    <child link="LH_foot"/>
  </joint>
  <link name="LH_foot">
    <inertial>
      <mass value="0.02"/>
      <inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="2e-06"/>
    </inertial>
    <collision><geometry><sphere radius="0.015"/></geometry></collision>
  </link>

  <!-- RH -->
  <joint name="RH_coxa" type="revolute">
    <origin xyz="-0.15 -0.08 0" rpy="0 0 -2.1817"/>
    <parent link="base_link"/>
    <child link="RH_coxa_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.9" upper="0.9" effort="8.0" velocity="6.0"/>
    <dynamics damping="0.1" friction="0.2"/>
  </joint>
  <link name="RH_coxa_link">
    <inertial>
      <origin xyz="0.025 0 0" rpy="0 0 0"/>
      <mass value="0.10"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="3e-05"/>
    </inertial>
  </link>
  <joint name="RH_femur" type="revolute">
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <parent link="RH_coxa_link"/>
    <child link="RH_femur_link"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.2" upper="1.4" effort="8.0" velocity="6.0"/>
    <dynamics damping="0.1" friction="0.2"/>
  </joint>
  <link name="RH_femur_link">
    <inertial>
      <origin xyz="0.06 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="0.00019" iyz="0" izz="0.00019"/>
    </inertial>
    <collision>
      <origin xyz="0.06 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder length="0.12" radius="0.01"/></geometry>
    </collision>
  </link>
  <joint name="RH_tibia" type="revolute">
    <origin xyz="0.12 0 0" rpy="0 1.5707963267948966 0"/>
    <parent link="RH_femur_link"/>
    <child link="RH_tibia_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3" upper="1.3" effort="8.0" velocity="6.0"/>
    <dynamics damping="0.1" friction="0.2"/>
  </joint>
  <link name="RH_tibia_link">
    <inertial>
      <origin xyz="0.08 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="3e-06" ixy="0" ixz="0" iyy="0.00017" iyz="0" izz="0.00017"/>
    </inertial>
    <collision>
      <origin xyz="0.0725 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder length="0.145" radius="0.008"/></geometry>
    </collision>
  </link>
  <joint name="RH_foot_joint" type="fixed">
    <origin xyz="0.16 0 0" rpy="0 0 0"/>
    <parent link="RH_tibia_link"/>
    <child link="RH_foot"/>
  </joint>
  <link name="RH_foot">
    <inertial>
      <mass value="0.02"/>
      <inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="2e-06"/>
    </inertial>
    <collision><geometry><sphere radius="0.015"/></geometry></collision>
  </link>
</robot>

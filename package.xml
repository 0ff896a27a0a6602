<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>cpg_ros</name>
  <version>0.1.0</version>
  <description>
    Central pattern generator for legged robots: the modular 4n-cell network of
    Golubitsky, Stewart, Buono and Collins (Physica D 115, 1998), with a real-time
    node that publishes per-leg JointState setpoints and a monitor that names gaits.
  </description>
  <maintainer email="cpg_ros@example.com">cpg_ros maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>trajectory_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>lifecycle_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <!-- urdf_parser_py: a profile from the robot's URDF (`cpg profile`, body/urdf_tree.py) -->
  <exec_depend>urdfdom_py</exec_depend>
  <!-- for `cpg plot` only (imported there, lazily) -->
  <exec_depend>python3-matplotlib</exec_depend>
  <!-- `cpg_sim` and `cpg sim` also need mujoco, `cpg record` and `cpg analyze-bag`
       rosbags, both from pip (no rosdep key is listed here: see the README and
       requirements.txt) -->

  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-setuptools</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>

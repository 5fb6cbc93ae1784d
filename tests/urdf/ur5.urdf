<?xml version='1.0' encoding='utf-8'?>
<robot name="ur5">
  <!-- kinematic content (links and joints) of example-robot-data 6.0.0 robots/ur_description/urdf/ur5_robot.urdf (upstream ros-industrial/universal_robot ur_description, BSD); see LICENSES.md -->
  <link name="base_link" />
  <link name="shoulder_link" />
  <link name="upper_arm_link" />
  <link name="forearm_link" />
  <link name="wrist_1_link" />
  <link name="wrist_2_link" />
  <link name="wrist_3_link" />
  <link name="ee_link" />
  <link name="base" />
  <link name="tool0" />
  <link name="world" />
  <joint name="shoulder_pan_joint" type="revolute">
    <origin rpy="0.0 0.0 0.0" xyz="0.0 0.0 0.089159" />
    <parent link="base_link" />
    <child link="shoulder_link" />
    <axis xyz="0 0 1" />
    <limit effort="150.0" lower="-6.28318530718" upper="6.28318530718" velocity="3.15" />
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <origin rpy="0.0 1.57079632679 0.0" xyz="0.0 0.13585 0.0" />
    <parent link="shoulder_link" />
    <child link="upper_arm_link" />
    <axis xyz="0 1 0" />
    <limit effort="150.0" lower="-6.28318530718" upper="6.28318530718" velocity="3.15" />
  </joint>
  <joint name="elbow_joint" type="revolute">
    <origin rpy="0.0 0.0 0.0" xyz="0.0 -0.1197 0.425" />
    <parent link="upper_arm_link" />
    <child link="forearm_link" />
    <axis xyz="0 1 0" />
    <limit effort="150.0" lower="-3.14159265359" upper="3.14159265359" velocity="3.15" />
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <origin rpy="0.0 1.57079632679 0.0" xyz="0.0 0.0 0.39225" />
    <parent link="forearm_link" />
    <child link="wrist_1_link" />
    <axis xyz="0 1 0" />
    <limit effort="28.0" lower="-6.28318530718" upper="6.28318530718" velocity="3.2" />
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <origin rpy="0.0 0.0 0.0" xyz="0.0 0.093 0.0" />
    <parent link="wrist_1_link" />
    <child link="wrist_2_link" />
    <axis xyz="0 0 1" />
    <limit effort="28.0" lower="-6.28318530718" upper="6.28318530718" velocity="3.2" />
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <origin rpy="0.0 0.0 0.0" xyz="0.0 0.0 0.09465" />
    <parent link="wrist_2_link" />
    <child link="wrist_3_link" />
    <axis xyz="0 1 0" />
    <limit effort="28.0" lower="-6.28318530718" upper="6.28318530718" velocity="3.2" />
  </joint>
  <joint name="ee_fixed_joint" type="fixed">
    <origin rpy="0.0 0.0 1.57079632679" xyz="0.0 0.0823 0.0" />
    <parent link="wrist_3_link" />
    <child link="ee_link" />
  </joint>
  <joint name="base_link-base_fixed_joint" type="fixed">
    <origin rpy="0 0 -3.14159265359" xyz="0 0 0" />
    <parent link="base_link" />
    <child link="base" />
  </joint>
  <joint name="wrist_3_link-tool0_fixed_joint" type="fixed">
    <origin rpy="-1.57079632679 0 0" xyz="0 0.0823 0" />
    <parent link="wrist_3_link" />
    <child link="tool0" />
  </joint>
  <joint name="world_joint" type="fixed">
    <origin rpy="0.0 0.0 0.0" xyz="0.0 0.0 0.0" />
    <parent link="world" />
    <child link="base_link" />
  </joint>
</robot>

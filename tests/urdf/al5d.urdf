<?xml version='1.0' encoding='utf-8'?>
<robot name="AL5D">
  <!-- kinematic content (links and joints) of rtb-data 2.0.0 rtbdata/xacro/lynxmotion_al5d_description/urdf/al5d_robot.urdf (rtb-data is MIT); see LICENSES.md -->
  <link name="base" />
  <link name="link1" />
  <link name="link2" />
  <link name="link3" />
  <link name="link4" />
  <joint name="j1" type="revolute">
    <origin rpy="0 3.141592653 0" xyz="0 0 0.06858" />
    <parent link="base" />
    <child link="link1" />
    <axis xyz="0 0 1" />
    <limit effort="1000.0" lower="-1.570796325" upper="1.570796325" velocity="0" />
  </joint>
  <joint name="j2" type="revolute">
    <origin rpy="0 1.570796325 -1.570796325" xyz="0.002 0 0" />
    <parent link="link1" />
    <child link="link2" />
    <axis xyz="0 0 1" />
    <limit effort="1000.0" lower="-1.570796325" upper="1.570796325" velocity="0" />
  </joint>
  <joint name="j3" type="revolute">
    <origin rpy="0 3.141592653 1.570796325" xyz="0.14679 0 0" />
    <parent link="link2" />
    <child link="link3" />
    <axis xyz="0 0 1" />
    <limit effort="1000.0" lower="-1.570796325" upper="1.570796325" velocity="0" />
  </joint>
  <joint name="j4" type="revolute">
    <origin rpy="3.141592653 0 1.570796325" xyz="0.17751 0 0" />
    <parent link="link3" />
    <child link="link4" />
    <axis xyz="0 0 1" />
    <limit effort="1000.0" lower="-1.570796325" upper="1.570796325" velocity="0" />
  </joint>
</robot>

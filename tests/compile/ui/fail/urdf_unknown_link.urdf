<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/>
  <link name="upper"/>
  <link name="fore"/>
  <joint name="shoulder" type="revolute">
    <origin xyz="0 0 0.4"/>
    <parent link="base"/>
    <child link="upper"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" velocity="2"/>
  </joint>
  <joint name="elbow" type="revolute">
    <origin xyz="0 0 0.3"/>
    <parent link="upper"/>
    <child link="forearm"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" velocity="2"/>
  </joint>
</robot>

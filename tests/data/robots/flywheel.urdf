<?xml version="1.0"?>
<!-- Test robot for the actuator models: a fixed base (massless) with two wheels on vertical axes,
     so gravity exerts no torque on either joint. wheel_a: a disc of 0.5 kg (izz 0.01 kg m^2),
     limited joint; wheel_b: a light shin-like link (izz 2e-4), limited. -->
<robot name="flywheel">
  <link name="base">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <link name="wheel_a">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.5"/><inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.2" length="0.02"/></geometry></collision>
  </link>
  <link name="wheel_b">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.05"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0002"/></inertial>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.02"/></geometry></collision>
  </link>
  <joint name="axle_a" type="revolute">
    <parent link="base"/><child link="wheel_a"/><origin xyz="0 0 1.0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-100" upper="100" effort="2" velocity="10"/>
  </joint>
  <joint name="axle_b" type="revolute">
    <parent link="base"/><child link="wheel_b"/><origin xyz="1.0 0 1.0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="2" velocity="10"/>
  </joint>
</robot>

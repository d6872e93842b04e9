<?xml version="1.0"?>
<!-- A small user robot for tests: a floating box with two hinged legs. -->
<robot name="pendulum_cart">
  <link name="body">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.025"/></inertial>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.3 0.2 0.1"/></geometry></collision>
  </link>
  <link name="leg_a">
    <inertial><origin xyz="0 0 -0.1" rpy="0 0 0"/><mass value="0.2"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0001"/></inertial>
    <collision name="capsule"><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><cylinder radius="0.02" length="0.2"/></geometry></collision>
  </link>
  <link name="leg_b">
    <inertial><origin xyz="0 0 -0.1" rpy="0 0 0"/><mass value="0.2"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0001"/></inertial>
    <collision><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><cylinder radius="0.02" length="0.2"/></geometry></collision>
  </link>
  <joint name="hinge_a" type="revolute">
    <parent link="body"/><child link="leg_a"/><origin xyz="0.12 0 -0.05" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.0" effort="5" velocity="10"/>
  </joint>
  <joint name="hinge_b" type="continuous">
    <parent link="leg_a"/><child link="body"/><origin xyz="-0.12 0 -0.05" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
</robot>

<?xml version="1.0"?>
<!-- Malformed-robot corpus: a box with one hinged link whose collision is under test. -->
<robot name="bad_mesh">
  <link name="body">
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.025"/></inertial>
    <collision><geometry><box size="0.3 0.2 0.1"/></geometry></collision>
  </link>
  <link name="leg">
    <inertial><origin xyz="0 0 -0.1"/><mass value="0.2"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0001"/></inertial>
    <collision><origin xyz="0 0 -0.1"/><geometry><mesh filename="package://mypkg/../secret.stl"/></geometry></collision>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="body"/><child link="leg"/><origin xyz="0.12 0 -0.05"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="5" velocity="10"/>
  </joint>
</robot>

<?xml version="1.0"?>
<!-- A small mesh robot (docs/robots.md worked example): a body made of two convex objects (one
     OBJ file, one hull per object), a leg from a binary STL scaled to 0.1 x 0.1 x 0.2 m, and a
     spherical toe with PyBullet <contact> parameters. No inertia tensors: the robot YAML says
     `inertia: collision`. -->
<robot name="mesh_robot">
  <link name="body">
    <contact><lateral_friction value="1.0"/></contact>
    <inertial><mass value="2.0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
    <visual><geometry><mesh filename="package://mesh_pkg/meshes/body_visual_not_shipped.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://mesh_pkg/meshes/two_cubes.obj"/></geometry></collision>
  </link>
  <link name="leg">
    <inertial><origin xyz="0 0 -0.1"/><mass value="0.3"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
    <collision><origin xyz="0 0 -0.1"/><geometry><mesh filename="mesh_pkg/meshes/cube_binary.stl" scale="0.5 0.5 1"/></geometry></collision>
  </link>
  <link name="toe">
    <contact><lateral_friction value="1.0"/><spinning_friction value="0.1"/><stiffness value="30000"/><damping value="1000"/><friction_anchor/></contact>
    <inertial><mass value="0.05"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
    <collision><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <joint name="hip" type="revolute">
    <parent link="body"/><child link="leg"/><origin xyz="0.15 0 -0.1"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="5" velocity="10"/>
  </joint>
  <joint name="toe_joint" type="fixed">
    <parent link="leg"/><child link="toe"/><origin xyz="0 0 -0.2"/>
  </joint>
</robot>

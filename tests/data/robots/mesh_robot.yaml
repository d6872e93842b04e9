# The mesh robot of docs/robots.md: PyBullet's loadURDF defaults (inertia from the collision
# shapes, 32-vertex cylinder hulls), package://mesh_pkg/... found next to this file.
urdf: mesh_robot.urdf
torso: body
inertia: collision
cylinder: hull
package_paths: [.]
motors:
  - {joint: hip, max_torque: 2.0}
feet: [toe]
base: {position: [0, 0, 0.5], rpy: [0, 0, 0]}
friction: {default: 0.5}

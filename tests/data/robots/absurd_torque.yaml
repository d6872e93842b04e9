urdf: pendulum_cart.urdf
torso: body
motors:
  - {joint: hinge_a, max_torque: 1.0e30}
  - {joint: hinge_b, max_torque: 1.0e30}
base: {position: [0, 0, 0.4], rpy: [0, 0, 0]}

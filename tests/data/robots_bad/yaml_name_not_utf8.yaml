# a robot name in Latin-1 (0xe9), not UTF-8
name: café
urdf: ../robots/pendulum_cart.urdf
torso: body
motors:
  - {joint: hinge_a, max_torque: 2.0}
  - {joint: hinge_b, max_torque: 2.0}
feet: [leg_a, leg_b]

# flow nesting 80 deep (limit 64): yaml-cpp recurses per level
urdf: ../robots/pendulum_cart.urdf
torso: body
motors:
  - {joint: hinge_a, max_torque: 2.0}
  - {joint: hinge_b, max_torque: 2.0}
feet: [leg_a, leg_b]
base: {position: [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[0]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]}

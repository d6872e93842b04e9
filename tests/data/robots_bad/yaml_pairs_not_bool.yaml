urdf: ../robots/pendulum_cart.urdf
torso: body
motors:
  - {joint: hinge_a, max_torque: 2.0}
  - {joint: hinge_b, max_torque: 2.0}
feet: [leg_a, leg_b]
base: {position: [0, 0, 0.4], rpy: [0, 0, 0]}
reset_noise: 0.05
collision: {self_collision: false, deterministic_overlapping_pairs: sorted}

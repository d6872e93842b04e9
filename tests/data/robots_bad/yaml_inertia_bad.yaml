# inertia must be file or collision
urdf: ../robots/pendulum_cart.urdf
inertia: guess
motors:
  - {joint: hinge_a, max_torque: 1.0}

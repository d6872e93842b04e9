# Two DC motors: stall torque 2 N m, no-load speed 8 rad/s; wheel_b's motor with viscous damping.
urdf: flywheel.urdf
actuator: {type: dc_motor, no_load_speed: 8.0}
motors:
  - {joint: axle_a, max_torque: 2.0}
  - {joint: axle_b, max_torque: 2.0, actuator: {damping: 0.05}}
collision: {self_collision: false}

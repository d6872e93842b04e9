# Two position servos (MG996R-like: 1.08 N m, 7.48 rad/s); wheel_a's targets span [-2, 2] rad.
urdf: flywheel.urdf
actuator: {type: position, kp: 12.0, kd: 0.14, max_speed: 7.48}
motors:
  - {joint: axle_a, max_torque: 1.08, actuator: {range: [-2.0, 2.0]}}
  - {joint: axle_b, max_torque: 1.08}
collision: {self_collision: false}

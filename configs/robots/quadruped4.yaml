# quadruped4: quadruped12 with hip abduction locked at 0 and knees locked at -0.6 rad (4 motors)
name: quadruped4
urdf: ../../robots/quadruped12.urdf
torso: base
motors:
  - {joint: fl_hip_flexion, max_torque: 1.5}
  - {joint: fr_hip_flexion, max_torque: 1.5}
  - {joint: rl_hip_flexion, max_torque: 1.5}
  - {joint: rr_hip_flexion, max_torque: 1.5}
locked:
  - {joint: fl_hip_abduction, angle: 0.0}
  - {joint: fl_knee, angle: -0.6}
  - {joint: fr_hip_abduction, angle: 0.0}
  - {joint: fr_knee, angle: -0.6}
  - {joint: rl_hip_abduction, angle: 0.0}
  - {joint: rl_knee, angle: -0.6}
  - {joint: rr_hip_abduction, angle: 0.0}
  - {joint: rr_knee, angle: -0.6}
feet: [fl_shin, fr_shin, rl_shin, rr_shin]
base: {position: [0, 0, 0.25], rpy: [0, 0, 0]}
reset_noise: 0.1
alive: {min_z: 0.06, bonus: 1.0}
collision: {self_collision: true, exclude_all_parents: true}
friction: {default: 0.8}

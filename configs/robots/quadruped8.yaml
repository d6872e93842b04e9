# quadruped8: quadruped12 with the four hip-abduction servos locked at 0 (8 motors)
name: quadruped8
urdf: ../../robots/quadruped12.urdf
torso: base
motors:
  - {joint: fl_hip_flexion, max_torque: 1.5}
  - {joint: fl_knee, max_torque: 1.5}
  - {joint: fr_hip_flexion, max_torque: 1.5}
  - {joint: fr_knee, max_torque: 1.5}
  - {joint: rl_hip_flexion, max_torque: 1.5}
  - {joint: rl_knee, max_torque: 1.5}
  - {joint: rr_hip_flexion, max_torque: 1.5}
  - {joint: rr_knee, max_torque: 1.5}
locked:
  - {joint: fl_hip_abduction, angle: 0.0}
  - {joint: fr_hip_abduction, angle: 0.0}
  - {joint: rl_hip_abduction, angle: 0.0}
  - {joint: rr_hip_abduction, angle: 0.0}
feet: [fl_shin, fr_shin, rl_shin, rr_shin]
base: {position: [0, 0, 0.25], rpy: [0, 0, 0]}
reset_noise: 0.1
alive: {min_z: 0.06, bonus: 1.0}
collision: {self_collision: true, exclude_all_parents: true}
friction: {default: 0.8}

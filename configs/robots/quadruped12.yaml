# quadruped12: the paper-style 12-servo quadruped (4 legs x hip abduction, hip flexion, knee); servo torque 1.5 N m
name: quadruped12
urdf: ../../robots/quadruped12.urdf
torso: base
motors:
  - {joint: fl_hip_abduction, max_torque: 1.5}
  - {joint: fl_hip_flexion, max_torque: 1.5}
  - {joint: fl_knee, max_torque: 1.5}
  - {joint: fr_hip_abduction, max_torque: 1.5}
  - {joint: fr_hip_flexion, max_torque: 1.5}
  - {joint: fr_knee, max_torque: 1.5}
  - {joint: rl_hip_abduction, max_torque: 1.5}
  - {joint: rl_hip_flexion, max_torque: 1.5}
  - {joint: rl_knee, max_torque: 1.5}
  - {joint: rr_hip_abduction, max_torque: 1.5}
  - {joint: rr_hip_flexion, max_torque: 1.5}
  - {joint: rr_knee, max_torque: 1.5}
locked: []
feet: [fl_shin, fr_shin, rl_shin, rr_shin]
base: {position: [0, 0, 0.25], rpy: [0, 0, 0]}
reset_noise: 0.1
alive: {min_z: 0.06, bonus: 1.0}
collision: {self_collision: true, exclude_all_parents: true}
friction: {default: 0.8}

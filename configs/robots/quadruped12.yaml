# quadruped12: the paper-style 12-servo quadruped (4 legs x hip abduction, hip flexion, knee); MG996R position servos
name: quadruped12
urdf: ../../robots/quadruped12.urdf
torso: base
# Hobby servos, commanded as such a robot is: each action is a target angle in the joint's range
# (a = -1 the lower limit, +1 the upper), reached by the servo's own PD loop. Values of the
# TowerPro MG996R datasheet at 6.0 V: stall torque 11 kgf cm = 1.08 N m (max_torque), no-load
# speed 0.14 s / 60 deg = 7.48 rad/s (max_speed); kp = 12 N m/rad gives the stall torque at
# 5 deg of error, kd = 0.14 N m s/rad is the motor's back-EMF slope 1.08 / 7.48
# (docs/robots.md, "Actuators").
actuator: {type: position, kp: 12.0, kd: 0.14, max_speed: 7.48}
motors:
  - {joint: fl_hip_abduction, max_torque: 1.08}
  - {joint: fl_hip_flexion, max_torque: 1.08}
  - {joint: fl_knee, max_torque: 1.08}
  - {joint: fr_hip_abduction, max_torque: 1.08}
  - {joint: fr_hip_flexion, max_torque: 1.08}
  - {joint: fr_knee, max_torque: 1.08}
  - {joint: rl_hip_abduction, max_torque: 1.08}
  - {joint: rl_hip_flexion, max_torque: 1.08}
  - {joint: rl_knee, max_torque: 1.08}
  - {joint: rr_hip_abduction, max_torque: 1.08}
  - {joint: rr_hip_flexion, max_torque: 1.08}
  - {joint: rr_knee, max_torque: 1.08}
locked: []
feet: [fl_shin, fr_shin, rl_shin, rr_shin]
base: {position: [0, 0, 0.25], rpy: [0, 0, 0]}
reset_noise: 0.1
alive: {min_z: 0.06, bonus: 1.0}
collision: {self_collision: true, exclude_all_parents: true}
friction: {default: 0.8}

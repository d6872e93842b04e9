# Hopper (pybullet_envs HopperBulletEnv): 3 motors, 1 foot, planar (fixed world base + x/z slides + y hinge).
name: hopper
urdf: ../../robots/hopper.urdf
torso: torso
motors:                       # torque limit = power 0.75 * power_coef 100
  - {joint: thigh_joint, max_torque: 75.0}
  - {joint: leg_joint, max_torque: 75.0}
  - {joint: foot_joint, max_torque: 75.0}
feet: [foot]
reset_noise: 0.1
alive: {min_z: 0.8, max_abs_pitch: 1.0, bonus: 1.0}
collision: {self_collision: true, exclude_all_parents: true}
friction: {default: 0.8}

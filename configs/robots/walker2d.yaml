# Walker2D (pybullet_envs Walker2DBulletEnv): 6 motors, 2 feet, planar.
name: walker2d
urdf: ../../robots/walker2d.urdf
torso: torso
motors:                       # power 0.40 * power_coef (100; feet 30)
  - {joint: thigh_joint, max_torque: 40.0}
  - {joint: leg_joint, max_torque: 40.0}
  - {joint: foot_joint, max_torque: 12.0}
  - {joint: thigh_left_joint, max_torque: 40.0}
  - {joint: leg_left_joint, max_torque: 40.0}
  - {joint: foot_left_joint, max_torque: 12.0}
feet: [foot, foot_left]
reset_noise: 0.1
alive: {min_z: 0.8, max_abs_pitch: 1.0, bonus: 1.0}
collision: {self_collision: false, exclude_all_parents: true}   # MJCF conaffinity 0
friction: {default: 0.8}

# Ant (pybullet_envs AntBulletEnv): 8 motors, 4 feet, floating base (torso sphere).
name: ant
urdf: ../../robots/ant.urdf
torso: torso
motors:                       # power 2.5 * power_coef 100
  - {joint: hip_1, max_torque: 250.0}
  - {joint: ankle_1, max_torque: 250.0}
  - {joint: hip_2, max_torque: 250.0}
  - {joint: ankle_2, max_torque: 250.0}
  - {joint: hip_3, max_torque: 250.0}
  - {joint: ankle_3, max_torque: 250.0}
  - {joint: hip_4, max_torque: 250.0}
  - {joint: ankle_4, max_torque: 250.0}
feet: [front_left_foot, front_right_foot, left_back_foot, right_back_foot]
base: {position: [0, 0, 0.75], rpy: [0, 0, 0]}
reset_noise: 0.1
alive: {min_z: 0.26, bonus: 1.0}
collision: {self_collision: false, exclude_all_parents: true}   # MJCF conaffinity 0
friction: {default: 1.5}

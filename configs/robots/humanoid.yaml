# Humanoid (pybullet_envs HumanoidBulletEnv): 17 motors, 2 feet, floating base.
# base.position is the base's centre of mass (PyBullet's base frame), 0.12 m below the torso body origin.
name: humanoid
urdf: ../../robots/humanoid.urdf
torso: torso
motors:                       # power 0.41 * motor_power
  - {joint: abdomen_z, max_torque: 41.0}
  - {joint: abdomen_y, max_torque: 41.0}
  - {joint: abdomen_x, max_torque: 41.0}
  - {joint: right_hip_x, max_torque: 41.0}
  - {joint: right_hip_z, max_torque: 41.0}
  - {joint: right_hip_y, max_torque: 123.0}
  - {joint: right_knee, max_torque: 82.0}
  - {joint: left_hip_x, max_torque: 41.0}
  - {joint: left_hip_z, max_torque: 41.0}
  - {joint: left_hip_y, max_torque: 123.0}
  - {joint: left_knee, max_torque: 82.0}
  - {joint: right_shoulder1, max_torque: 30.75}
  - {joint: right_shoulder2, max_torque: 30.75}
  - {joint: right_elbow, max_torque: 30.75}
  - {joint: left_shoulder1, max_torque: 30.75}
  - {joint: left_shoulder2, max_torque: 30.75}
  - {joint: left_elbow, max_torque: 30.75}
feet: [right_foot, left_foot]
base: {position: [0, 0, 1.4], rpy: [0, 0, 0]}
reset_noise: 0.1
alive: {min_z: 0.78, bonus: 2.0}
collision: {self_collision: true, exclude_all_parents: true}
friction: {default: 0.8}
pybullet: {electricity_cost: -8.5, stall_torque_cost: -0.425, initial_z: 0.8}

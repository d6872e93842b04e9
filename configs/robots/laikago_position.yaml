# Laikago with position actuators, as its real controllers run it (a PD loop per joint towards a
# target angle): the same URDF and settings as laikago.yaml, with an actuator block. The gains
# are motion_imitation's Laikago PD gains (kp 220 N m/rad, kd 2 N m s/rad), the torque limit
# the 30 N m of laikago.yaml; max_speed 20 rad/s is a bound on the commanded speed, not a
# datasheet value. The URDF gives no joint limits, so each motor names its target range (rad).
name: laikago_position
urdf: ../../robots/laikago/laikago_toes_zup.urdf
torso: chassis
inertia: collision            # PyBullet's default: inertia from the collision shapes' AABB and the mass
cylinder: hull                # PyBullet's default (the file has no cylinders)
actuator: {type: position, kp: 220.0, kd: 2.0, max_speed: 20.0}
motors:                       # PyBullet's joint order, 30 N·m each
  - {joint: FR_hip_motor_2_chassis_joint, max_torque: 30.0, actuator: {range: [-0.6, 0.6]}}
  - {joint: FR_upper_leg_2_hip_motor_joint, max_torque: 30.0, actuator: {range: [-1.0, 1.0]}}
  - {joint: FR_lower_leg_2_upper_leg_joint, max_torque: 30.0, actuator: {range: [-1.5, 1.5]}}
  - {joint: FL_hip_motor_2_chassis_joint, max_torque: 30.0, actuator: {range: [-0.6, 0.6]}}
  - {joint: FL_upper_leg_2_hip_motor_joint, max_torque: 30.0, actuator: {range: [-1.0, 1.0]}}
  - {joint: FL_lower_leg_2_upper_leg_joint, max_torque: 30.0, actuator: {range: [-1.5, 1.5]}}
  - {joint: RR_hip_motor_2_chassis_joint, max_torque: 30.0, actuator: {range: [-0.6, 0.6]}}
  - {joint: RR_upper_leg_2_hip_motor_joint, max_torque: 30.0, actuator: {range: [-1.0, 1.0]}}
  - {joint: RR_lower_leg_2_upper_leg_joint, max_torque: 30.0, actuator: {range: [-1.5, 1.5]}}
  - {joint: RL_hip_motor_2_chassis_joint, max_torque: 30.0, actuator: {range: [-0.6, 0.6]}}
  - {joint: RL_upper_leg_2_hip_motor_joint, max_torque: 30.0, actuator: {range: [-1.0, 1.0]}}
  - {joint: RL_lower_leg_2_upper_leg_joint, max_torque: 30.0, actuator: {range: [-1.5, 1.5]}}
feet: [toeFL, toeFR, toeRL, toeRR]
base: {position: [0, 0, 0.6], rpy: [0, 0, 0]}
reset_noise: 0.05
# loadURDF flags = 0; the reference's PyBullet script never called
# setPhysicsEngineParameter(deterministicOverlappingPairs=1) (pybullet_envs does): Bullet's default
collision: {self_collision: false, exclude_all_parents: true, deterministic_overlapping_pairs: false}
friction: {default: 0.5}      # btCollisionObject's default; every Laikago link sets 1 in <contact>

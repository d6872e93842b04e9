# Laikago (pybullet_data, robots/laikago/: URDF by Erwin Coumans, meshes from Unitree's CAD model;
# see robots/laikago/README.md): 12 motors, 4 toes, floating base, triangle-mesh collisions.
# Loaded with PyBullet's loadURDF defaults (flags = 0), as the reference trajectories were made.
name: laikago
urdf: ../../robots/laikago/laikago_toes_zup.urdf
torso: chassis
inertia: collision            # PyBullet's default: inertia from the collision shapes' AABB and the mass
cylinder: hull                # PyBullet's default (the file has no cylinders)
motors:                       # PyBullet's joint order, 30 N·m each
  - {joint: FR_hip_motor_2_chassis_joint, max_torque: 30.0}
  - {joint: FR_upper_leg_2_hip_motor_joint, max_torque: 30.0}
  - {joint: FR_lower_leg_2_upper_leg_joint, max_torque: 30.0}
  - {joint: FL_hip_motor_2_chassis_joint, max_torque: 30.0}
  - {joint: FL_upper_leg_2_hip_motor_joint, max_torque: 30.0}
  - {joint: FL_lower_leg_2_upper_leg_joint, max_torque: 30.0}
  - {joint: RR_hip_motor_2_chassis_joint, max_torque: 30.0}
  - {joint: RR_upper_leg_2_hip_motor_joint, max_torque: 30.0}
  - {joint: RR_lower_leg_2_upper_leg_joint, max_torque: 30.0}
  - {joint: RL_hip_motor_2_chassis_joint, max_torque: 30.0}
  - {joint: RL_upper_leg_2_hip_motor_joint, max_torque: 30.0}
  - {joint: RL_lower_leg_2_upper_leg_joint, max_torque: 30.0}
feet: [toeFL, toeFR, toeRL, toeRR]
base: {position: [0, 0, 0.6], rpy: [0, 0, 0]}
reset_noise: 0.05
# loadURDF flags = 0; the reference's PyBullet script never called
# setPhysicsEngineParameter(deterministicOverlappingPairs=1) (pybullet_envs does): Bullet's default
collision: {self_collision: false, exclude_all_parents: true, deterministic_overlapping_pairs: false}
friction: {default: 0.5}      # btCollisionObject's default; every Laikago link sets 1 in <contact>

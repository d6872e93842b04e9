# HalfCheetah (pybullet_envs HalfCheetahBulletEnv): 6 motors, 6 contact links, planar, never terminates.
name: half_cheetah
urdf: ../../robots/half_cheetah.urdf
torso: torso
motors:                       # power 0.90 * power_coef 120/90/60/140/60/30
  - {joint: bthigh, max_torque: 108.0}
  - {joint: bshin, max_torque: 81.0}
  - {joint: bfoot, max_torque: 54.0}
  - {joint: fthigh, max_torque: 126.0}
  - {joint: fshin, max_torque: 54.0}
  - {joint: ffoot, max_torque: 27.0}
feet: [ffoot, fshin, fthigh, bfoot, bshin, bthigh]
reset_noise: 0.1
alive: {max_abs_pitch: 1.0, bonus: 1.0, forbidden_contacts: [fshin, fthigh, bshin, bthigh]}
collision: {self_collision: false, exclude_all_parents: true}   # MJCF conaffinity 0
friction: {default: 0.8}

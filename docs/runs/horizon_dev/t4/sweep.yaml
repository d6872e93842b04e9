# resolved sweep configuration (selfmodel-sweep)
# root seed of the sweep
seed: 100
# robot names (DoF = motor count)
robots: ["hopper", "walker2d", "half_cheetah", "ant", "quadruped12"]
# seeds 0..n-1 per robot (range: >= 1)
seeds: 1
# |D| values: random-motion transitions (range: >= 1)
transitions: [100000]
# task names: walk, jump
tasks: ["walk"]
# arms: self_model, self_model_iterative, model_free, random
arms: ["horizon_k10", "self_model_iterative", "model_free", "random"]
# steps per episode (collection, training, evaluation) (range: >= 1)
episode_steps: 100
# deterministic real evaluation episodes per policy (range: >= 1)
eval_episodes: 10

# the real env (num_envs and threads are set per use)
env:
  # environments stepped together (range: >= 1)
  num_envs: 1
  # worker threads (results do not depend on it) (range: >= 1)
  threads: 1
  # zero: all joints at 0; noisy: PyBullet's random joint reset (one of: zero, noisy)
  reset_mode: noisy

  # the state vector
  state:
    # selfmodel: the paper's 2m+5 state; pybullet: PyBullet's 8+2m+f observation (one of: selfmodel, pybullet)
    kind: selfmodel
    # append the torso height z (m)
    torso_height: false
    # append the current foot contact flags
    foot_contacts: false

  # physics settings (PyBullet's by default)
  physics:
    # seconds per control step (range: > 0)
    control_dt: 0.0165
    # internal physics steps per control step (range: >= 1)
    substeps: 4
    # constraint solver iterations (range: >= 1)
    solver_iterations: 5
    # gravity along world z (m/s^2)
    gravity: -9.8
    # contact error reduction parameter (range: [0, 1])
    contact_erp: 0.9
    # lateral friction of the ground (range: >= 0)
    ground_friction: 0.8
    # restitution of the ground (range: [0, 1])
    ground_restitution: 0.5
    # merge fixed-joint links into their parent's Bullet link where exact (faster, same physics up to rounding)
    merge_fixed_links: true

# task options (name and episode_steps set per cell)
task:
  # task: walk, jump or pybullet
  name: "walk"

  # forward locomotion: reward = forward velocity x dt
  walk:
    # steps per episode (time limit) (range: >= 1)
    episode_steps: 100
    # end the episode when the robot's alive rule fails
    terminate_on_fall: false

  # vertical locomotion: reward = max(v_z, 0) x dt
  jump:
    # steps per episode (time limit) (range: >= 1)
    episode_steps: 100
    # height above the start (m) that ends the episode (range: > 0)
    target_height: 0.5

  # PyBullet's own locomotion reward
  pybullet:
    # steps per episode (time limit) (range: >= 1)
    episode_steps: 1000

# self-model fit (transitions = |D|)
model:
  # |D|: use the first N transitions of the data (0 = all) (range: >= 0)
  transitions: 0
  # fraction of episodes held out for early stopping (range: (0, 1))
  holdout_fraction: 0.1
  # hidden layer widths (range: >= 1)
  hidden: [256, 256]
  # hidden activation: relu, tanh, silu or identity
  activation: "silu"
  # K, the number of ensemble members (range: [1, 64])
  ensemble: 5
  # each member trains on its own bootstrap resample (K > 1)
  bootstrap: true
  # minibatch size (range: >= 1)
  batch_size: 256
  # upper bound on epochs per member (range: >= 1)
  max_epochs: 500
  # training samples per member; epochs = min(max_epochs, ceil(max_samples / N_train)) (range: >= 1)
  max_samples: 2500000
  # epochs without hold-out improvement before stopping a member (range: >= 1)
  patience: 15
  # Adam learning rate (range: > 0)
  lr: 0.001
  # AdamW decoupled weight decay (range: >= 0)
  weight_decay: 1e-05
  # global gradient-norm clip (0 = off) (range: >= 0)
  grad_clip: 0.0
  # variance floor of the input normaliser (range: > 0)
  input_eps: 1e-06
  # variance floor of the target normaliser (range: > 0)
  target_eps: 1e-08
  # member type: deterministic (MSE, the paper's) or gaussian (mean + log-variance, NLL) (one of: deterministic, gaussian)
  member: deterministic
  # keep the E members of lowest hold-out loss (0 = all K) (range: [0, 64])
  elites: 0

  # multi-step training loss (horizon 1 = one-step)
  rollout_loss:
    # H: steps each training window is unrolled (1 = one-step loss) (range: [1, 1000])
    horizon: 1
    # rho: step h of a window weighs rho^(h-1) (range: > 0)
    decay: 1.0
    # fit with the one-step loss first, then continue with the H-step loss
    warm_start: true
    # what early-stops the warm start: horizon (the selection error) or one_step (the one-step MSE) (one of: horizon, one_step)
    warm_start_selection: horizon

  # std of Gaussian noise on the normalised inputs while training (0 = off) (range: >= 0)
  input_noise: 0.0
  # early stopping and elites on the held-out open-loop error over steps 1..H (1 = one-step MSE) (range: [1, 1000])
  selection_horizon: 1

# self-model arm: PPO inside the self-model
dyna:
  # PPO inside the self-model (total_steps = imagined-step budget)
  ppo:
    # environment steps in total (all envs); a multiple of num_envs (range: >= 1)
    total_steps: 300032
    # steps per environment per rollout (range: >= 1)
    num_steps: 128
    # passes over each batch (range: >= 1)
    epochs: 10
    # minibatches per epoch (range: >= 1)
    num_minibatches: 32
    # Adam learning rate (range: >= 0)
    lr: 0.0003
    # anneal the learning rate linearly to 0
    anneal_lr: true
    # Adam epsilon (range: > 0)
    adam_eps: 1e-05
    # discount factor (range: [0, 1])
    gamma: 0.99
    # GAE lambda (range: [0, 1])
    gae_lambda: 0.95
    # surrogate clipping epsilon (range: > 0)
    clip_coef: 0.2
    # clip the value loss around the old values
    clip_value_loss: true
    # normalise advantages per minibatch
    norm_adv: true
    # entropy bonus coefficient (range: >= 0)
    ent_coef: 0.0
    # value loss coefficient (range: >= 0)
    vf_coef: 0.5
    # global gradient norm clip (range: > 0)
    max_grad_norm: 0.5
    # early-stop KL per update (null: off) (range: > 0)
    target_kl: null
    # running mean/std observation normalisation
    normalize_obs: true
    # scale rewards by the discounted-return std
    normalize_reward: true
    # clip of scaled rewards (0: off) (range: >= 0)
    reward_clip: 10.0
    # variance floor of the return normaliser (range: > 0)
    reward_eps: 1e-08
    # scalar type of the nets in the update: float (fast) or double (reference) (one of: float, double)
    update_precision: float

    # actor and critic networks
    policy:
      # hidden layer widths of actor and critic (range: >= 1)
      hidden: [64, 64]
      # hidden activation: identity, tanh, relu or silu
      activation: "tanh"
      # initial log standard deviation of the actions
      init_log_std: 0.0
      # orthogonal initialisation (false: PyTorch default)
      orthogonal_init: true
      # orthogonal gain of hidden layers (range: > 0)
      hidden_gain: 1.4142135623730951
      # orthogonal gain of the action-mean layer (range: > 0)
      actor_output_gain: 0.01
      # orthogonal gain of the value layer (range: > 0)
      critic_output_gain: 1.0
      # clip of normalised observations (0: no clip) (range: >= 0)
      obs_clip: 10.0
      # variance floor of the observation normaliser (range: > 0)
      obs_eps: 1e-08

  # the imagined env
  model_env:
    # imagined environments stepped together (range: >= 1)
    num_envs: 16
    # random: a random ensemble member per env per step; mean: ensemble mean; fixed: `member` (one of: random, mean, fixed)
    member_mode: random
    # ensemble member used by member_mode fixed (range: >= 0)
    member: 0
    # clip predicted states to the data range plus a margin
    clip_states: true
    # clip margin as a fraction of each value's data range (range: >= 0)
    clip_margin: 0.1
    # reward -= coef * mean ensemble std of the prediction (0 = off) (range: >= 0)
    disagreement_penalty: 0.0
    # episode_starts: dataset episode starts; dataset_states: any dataset state (branched) (one of: episode_starts, dataset_states)
    start: episode_starts
    # truncate imagined episodes after k steps (0 = the task's episode length) (range: >= 0)
    rollout_length: 0
    # MOReL HALT: end an episode where disagreement > this x the data's largest (0 = off) (range: >= 0)
    halt_threshold: 0.0
    # reward of the HALT step (MOReL's kappa)
    halt_reward: 0.0
    # MOPO penalty: reward -= this x u(s, a), normalised units (0 = off) (range: >= 0)
    uncertainty_penalty: 0.0
    # u of the penalty: max_pairwise (MOReL), mean_spread, max_sigma (MOPO, probabilistic) (one of: max_pairwise, mean_spread, max_sigma)
    uncertainty: max_pairwise

  # evaluate in the real and imagined env every K updates (0: final only) (range: >= 0)
  eval_every: 0
  # deterministic episodes per evaluation (range: >= 1)
  eval_episodes: 10
  # MBPO-style: k > 0 = k-step rollouts branched from any dataset state (0: full episodes) (range: >= 0)
  rollout_length: 0
  # branch for the model's trusted horizon h* (max(1, h*) steps from any dataset state)
  rollout_length_auto: false

  # iterative self-modelling under the same real budget
  iterative:
    # rounds of real episodes of the current policy (0 = plain Dyna) (range: >= 0)
    rounds: 2
    # share of |D| spent as random motion first (range: (0, 1))
    random_fraction: 0.5
    # real episodes use sampled actions (else the mean)
    sample_actions: true
    # hybrid: PPO also trains on each round's real episodes (model-free PPO on the real robot, from the current policy) before the imagined phase
    ppo_on_real: false

# model-free arm: PPO on |D| real steps
model_free:
  # real envs of the model-free PPO (|D| must be a multiple) (range: >= 1)
  num_envs: 4

# YAML file with a reference: section (relative to this file)
reference_file: ""

# the CI reproduction check
repro:
  # fail the repro test when the claim is not met (false: report only)
  enforce: false
  # R^2 threshold of the claim (range: [0, 1])
  min_r2: 0.0
  # the slope must be strictly above this
  min_slope: 0.0
  # benefit metric checked: improvement_pct, diff_m or normalised_gain
  metric: "normalised_gain"
  # self-model arm whose benefit is checked: self_model or self_model_iterative
  arm: "self_model_iterative"
  # robots of the checked regression: empty (all), morphology or same_body
  axis: "morphology"
  # the slope's bootstrap 95% CI must also lie above min_slope
  slope_ci_above: false
  # sanity claims: arms whose return minus random's (mean over robots, per seed) has a bootstrap CI above 0
  above_random: []

# robot subsets with their own regression on DoF
axes:
  # robots of different bodies (the paper's DoF axis)
  morphology: ["hopper", "walker2d", "half_cheetah", "ant", "quadruped12"]
  # robots of one body with its DoF varied
  same_body: []

# bootstrap replicates of the regression CIs (range: >= 10)
bootstrap_resamples: 2000

# R_ref per robot: model-free PPO at 1M real steps (a robot absent: unavailable)
reference:
  ant: 3.1549999999999998
  half_cheetah: 4.1803333333333335
  hopper: 6.2046666666666672
  humanoid: 2.7090104112197992
  quadruped12: 1.1388944293169996
  quadruped4: 0.60261228950095214
  quadruped8: 1.17095714117181
  walker2d: 3.0030000000000001

# Named arms: a base arm run with overlays (dotted keys) of env, task, model, dyna, model_free
variants:
  horizon_k10:
    arm: self_model_iterative
    set:
      model.rollout_loss.horizon: 10
      model.rollout_loss.decay: 0.9
      model.rollout_loss.warm_start_selection: one_step
      model.selection_horizon: 25
      model.grad_clip: 10
      model.max_samples: 1000000000
      dyna.rollout_length: 10

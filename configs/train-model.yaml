# selfmodel-train-model configuration with every key at its default (selfmodel-train-model --print-config).
# Use: selfmodel-train-model --config configs/train-model.yaml --data D --out M
# root random seed (the fit uses Rng(seed).derive("model"))
seed: 0

# the self-model: size of |D|, architecture, ensemble, training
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

# hold-out quality metrics
metrics:
  # open-loop horizons in steps (range: >= 1)
  horizons: [1, 5, 10, 25, 100]
  # steps between open-loop start points (range: >= 1)
  start_stride: 5

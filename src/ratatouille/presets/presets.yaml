# Training presets: the paper's 11 models and the H sweep, as overrides of the
# Ratatouille defaults in ratatouille.presets.TrainConfig. Configs are data.
#
# Schedules keep the paper's ratios: perturbation period P = steps / 40 and the
# decay start D = 0.375 * steps (paper: 2M steps, P = 50k, D = 750k).
schedules:
  paper:
    steps: 2000000
    perturb_period: 50000
    perturb_decay_start: 750000
    eval_every: 10000
    log_every: 1000
    checkpoint_every: 10000
  cpu:   # ends in under 15 minutes on the project's 2-core machine (see bench/train_throughput.py)
    steps: 8000
    perturb_period: 200
    perturb_decay_start: 3000
    eval_every: 100
    log_every: 50
    checkpoint_every: 1000
  smoke:  # for tests and the quick demo: a few steps, same ratios
    steps: 40
    perturb_period: 1
    perturb_decay_start: 15
    eval_every: 1
    log_every: 5
    checkpoint_every: 20

models:
  ratatouille: {}
  base:            # naive BC: no ingredient at all
    policy: {head: continuous, horizon: 1, path_embed_dim: 128}
    flip: false
    perturb: false
    reset_to_best: false
    optimizer: adam
    weight_decay: 0.0
  no_flip: {flip: false}
  no_perturbation: {perturb: false}
  no_reset_to_best: {reset_to_best: false}
  path_embedding_128: {policy: {path_embed_dim: 128}}
  adam: {optimizer: adam}          # Adam with the same (coupled, L2) weight decay
  no_weight_decay: {weight_decay: 0.0}
  h1: {policy: {horizon: 1}}
  continuous: {policy: {head: continuous}}
  discrete: {policy: {head: discrete, horizon: 1}}
  h2: {policy: {horizon: 2}}
  h3: {policy: {horizon: 3}}
  h4: {policy: {horizon: 4}}
  h5: {policy: {horizon: 5}}

# Training presets: the paper's 11 models and the H sweep, as overrides of the
# Ratatouille defaults in ratatouille.presets.TrainConfig. Configs are data.
#
# Schedules keep the paper's ratios: perturbation period P = steps / 40 and the
# decay start D = 0.375 * steps (paper: 2M steps, P = 50k, D = 750k).
schedules:
  # "Best" (for reset-to-best and the exported policy) is the closed-loop normalised reward on
  # the validation scenarios (seeds disjoint from suite27's), 1 episode per scenario.
  paper:
    steps: 2000000
    perturb_period: 50000
    perturb_decay_start: 750000
    eval_every: 10000
    log_every: 1000
    checkpoint_every: 10000
    best_metric: closed_loop
    val_scenarios: validation
    val_episodes: 1
  cpu:   # <= 15 minutes on the project's 2-core machine (see docs/training.md for the timing)
    # The paper's ratios (P = steps / 40) cannot survive a 400x shorter run: what a perturbed
    # network needs is enough absolute steps to recover. With P = 120 (the ratio) the network
    # never recovered from a 30% perturbation and reset-to-best kept restoring the step-240
    # network for the whole run. The cpu schedule therefore perturbs every 960 steps (5 periods;
    # decay from step 1920) and trains at lr 1e-3, 10x the paper's, to fit in 4.8k steps.
    # "Best" is judged every 240 steps, four times per period.
    lr: 0.001
    steps: 4800
    perturb_period: 960
    perturb_decay_start: 1920
    eval_every: 240
    log_every: 40
    checkpoint_every: 480
    best_metric: closed_loop
    val_scenarios: validation
    val_episodes: 1
  smoke:  # for tests: a few steps, same ratios, validation loss as "best" (no simulator runs)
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

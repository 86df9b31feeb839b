# Training presets: the paper's 11 models and the H sweep, as overrides of the
# Ratatouille defaults in ratatouille.learn.presets.TrainConfig. Configs are data.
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
  cpu:   # the paper's ratios in <= 15 minutes on the project's 2-core machine (docs/training.md)
    # 2M steps squeezed into 4.8k leave only P = 120 steps to recover from each 30% perturbation;
    # at lr 1e-4 the network never did (best stayed at step 120, validation loss flat), so the cpu
    # schedules train 10x faster. The paper schedule keeps the paper's 1e-4.
    lr: 0.001
    steps: 4800
    perturb_period: 120
    perturb_decay_start: 1800
    eval_every: 120
    log_every: 40
    checkpoint_every: 600
    best_metric: closed_loop
    val_scenarios: validation
    val_episodes: 1
  cpu_p960:   # cpu, but perturbing every 960 steps: the schedule of the sim-to-sim study
    # Even at lr 1e-3, P = 120 steps was too short: reset-to-best restored the step-240 network
    # for the whole run, because no perturbed network recovered within 120 steps to beat it. What
    # a perturbed network needs is enough absolute steps, so this schedule gives up the paper's
    # ratio P = steps / 40 for P = steps / 5 (decay from step 1920). "Best" is judged every 240
    # steps, four times per period.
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
  cpu_p960_x3:   # cpu_p960 trained 3x longer (15 periods, decay from the same 40 % of the run):
    # the study's test of whether training length, not the recipe, limits it at this scale.
    lr: 0.001
    steps: 14400
    perturb_period: 960
    perturb_decay_start: 5760
    eval_every: 480
    log_every: 40
    checkpoint_every: 960
    best_metric: closed_loop
    val_scenarios: validation
    val_episodes: 1
  cpu_p960_val2:   # cpu_p960 judging "best" on both validation seeds (54 episodes, not 27): the
    # study's test of whether a noisy best-of selection, not training, limits the recipe here.
    lr: 0.001
    steps: 4800
    perturb_period: 960
    perturb_decay_start: 1920
    eval_every: 240
    log_every: 40
    checkpoint_every: 480
    best_metric: closed_loop
    val_scenarios: validation
    val_episodes: 2
  cpu_long:   # the recipe at scale on the 2-core machine: two runs at once, one per core (docs/training.md)
    # lr between the paper's 1e-4 and the cpu schedules' 1e-3. Decoupled weight decay in total,
    # lr x wd x steps, is the paper's 1.0 (1e-4 x 5e-3 x 2M): 3e-4 x 0.0833 x 40k = 1.0.
    # P = steps / 10, not the paper's steps / 40: a perturbed network needs enough absolute
    # training to recover and overtake the best (cpu_p960: 960 steps at lr 1e-3, about 3,200 at
    # 3e-4). A first try with P = 2,000 trapped the run: every reset restored the step-1,000
    # network, because 2,000 steps at 3e-4 never beat it by the margin (docs/training.md).
    # D = 0.375 steps as in the paper. "Best" is judged on 108 validation episodes
    # (validation.yaml's 54 and the first 54 generated validation scenes), and a challenger must
    # beat the incumbent by more than best_margin.
    lr: 0.0003
    weight_decay: 0.0833
    steps: 40000
    perturb_period: 4000
    perturb_decay_start: 15000
    eval_every: 1000
    log_every: 200
    checkpoint_every: 1000
    best_metric: closed_loop
    val_scenarios: validation,generated_validation:54
    val_episodes: 2
    best_margin: 0.02
    # Best from step 8,000 on: with best from the start, the P = 4,000 run was trapped too, every
    # reset restoring the step-1,000 network (its one lucky evaluation, -0.246, was not beaten
    # by 0.02 in the next 3,000 steps, while validation loss fell 1.32 -> 1.20).
    best_after: 8000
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
  # Ratatouille at the paper's own weight decay coefficient, 5e-3, on any schedule. cpu_long's
  # 0.0833 keeps the paper's total decay (lr x wd x steps = 1.0) over a 50x shorter run: a
  # coefficient 17x the paper's, a per-step shrink lr x wd 50x the paper's. On cpu_long this
  # preset's total decay is 0.06. Study v2 runs it to see whether the decay makes Ratatouille underfit.
  paper_weight_decay: {weight_decay: 0.005}
  h1: {policy: {horizon: 1}}
  continuous: {policy: {head: continuous}}
  discrete: {policy: {head: discrete, horizon: 1}}
  h2: {policy: {horizon: 2}}
  h3: {policy: {horizon: 3}}
  h4: {policy: {horizon: 4}}
  h5: {policy: {horizon: 5}}
  scand:           # the paper's third baseline: naive BC (as base) on the LiDAR's bird's-eye view
    # in place of tracked people (docs/scand.md); the same path-tracking input and continuous head.
    policy: {head: continuous, horizon: 1, path_embed_dim: 128, encoder: bev}
    flip: false
    perturb: false
    reset_to_best: false
    optimizer: adam
    weight_decay: 0.0

# The sim-to-sim study (issue 7): data, runs and evaluation, as data.
# `python experiments/run_study.py` runs every missing piece in order and resumes where it
# stopped; `python experiments/report.py` turns experiments/results/*.json into docs/results.md.
#
# Training data use fresh seeds (ratatouille.sim.collect.fresh_seeds never returns a seed the
# suite lists), so no evaluation episode is ever a training episode.
datasets:
  # The paper's data-collection mix (MPC + expert override), successful episodes only.
  large:    {driver: mix, scenarios: suite27, repeats: 12, seed: 1}     # 324 episodes
  small:    {driver: mix, scenarios: suite27, repeats: 4,  seed: 2}     # 108 episodes
  no_cw:    {driver: mix, scenarios: suite27, repeats: 18, seed: 3, no_cw: true}  # same size, no clockwise path

evaluation: {scenarios: suite27}   # 27 scenarios x 4 seeds = 108 episodes

schedule: cpu_p960   # see src/ratatouille/learn/presets/presets.yaml for why not plain cpu

# Run order is priority order: the headline comparison first, then the ablations.
runs:
  - {name: ratatouille_s0,        preset: ratatouille,        data: large, seed: 0}
  - {name: base_s0,               preset: base,               data: large, seed: 0}
  - {name: ratatouille_s1,        preset: ratatouille,        data: large, seed: 1}
  - {name: base_s1,               preset: base,               data: large, seed: 1}
  - {name: ratatouille_s2,        preset: ratatouille,        data: large, seed: 2}
  - {name: base_s2,               preset: base,               data: large, seed: 2}
  - {name: no_flip_s0,            preset: no_flip,            data: large, seed: 0}
  - {name: no_perturbation_s0,    preset: no_perturbation,    data: large, seed: 0}
  - {name: no_reset_to_best_s0,   preset: no_reset_to_best,   data: large, seed: 0}
  - {name: path_embedding_128_s0, preset: path_embedding_128, data: large, seed: 0}
  - {name: adam_s0,               preset: adam,               data: large, seed: 0}
  - {name: no_weight_decay_s0,    preset: no_weight_decay,    data: large, seed: 0}
  - {name: continuous_s0,         preset: continuous,         data: large, seed: 0}
  - {name: discrete_s0,           preset: discrete,           data: large, seed: 0}
  - {name: h1_s0,                 preset: h1,                 data: large, seed: 0}
  - {name: h2_s0,                 preset: h2,                 data: large, seed: 0}
  - {name: h4_s0,                 preset: h4,                 data: large, seed: 0}
  - {name: h5_s0,                 preset: h5,                 data: large, seed: 0}
  # Flip analysis: trained without clockwise paths, evaluated on all three path types.
  - {name: flip_nocw_s0,          preset: ratatouille,        data: no_cw, seed: 0}
  - {name: base_nocw_s0,          preset: base,               data: no_cw, seed: 0}
  - {name: no_flip_nocw_s0,       preset: no_flip,            data: no_cw, seed: 0}
  # The smaller data regime.
  - {name: ratatouille_small_s0,  preset: ratatouille,        data: small, seed: 0}
  - {name: base_small_s0,         preset: base,               data: small, seed: 0}
  # Training length: the full recipe and Base for 3x the steps (cpu_p960_x3, 14,400 steps).
  - {name: ratatouille_long_s0,   preset: ratatouille,        data: large, seed: 0, schedule: cpu_p960_x3}
  - {name: base_long_s0,          preset: base,               data: large, seed: 0, schedule: cpu_p960_x3}
  # Selection noise: "best" judged on 54 validation episodes instead of 27 (cpu_p960_val2).
  - {name: ratatouille_val2_s0,   preset: ratatouille,        data: large, seed: 0, schedule: cpu_p960_val2}

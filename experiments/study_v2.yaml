# The sim-to-sim study at scale (issue 12): 100k-sample data, the cpu_long schedule, and every run
# scored on the held-out test sets with intervals. `python experiments/run_study.py --study v2`
# runs what is missing, two training runs at once (one per core), and resumes across sittings:
# collection by shards, training from last.pt, a run whose result file exists is skipped.
# "Best" (during training and for shipping) is judged on validation scenes only (cpu_long).
version: 2
work: runs/study_v2
results: experiments/results/v2
datasets:
  # The frozen expert (step-seeded sampler, elite mean) on 1,250 generator train scenes and the
  # suite's 27 scenario types at 8 fresh seeds each; goal-reaching episodes only.
  expert100k: {driver: expert, scenarios: suite27, repeats: 8, seed: 11, generated_train: 1250}
  # The 28k regime of the first study, cut from the same data by whole episodes, for the
  # data-regime comparison (same expert, same scenes' mix, a quarter of the samples).
  expert28k: {subset_of: expert100k, samples: 28000, seed: 0}
  # The same scenes and seeds run by an expert that plans with more room: clearance margin 0.16 m
  # at the first step, not 0.04 (experiments/expert_margin.py). On suite27_x10 the trained
  # policies pass people closer than the reward's too-close distance (0.22 m) in half their
  # episodes, and that penalty is most of their lost normalised reward
  # (experiments/results/v2/too_close.json; docs/results.md).
  expert100k_m16: {driver: expert, expert: {margin0: 0.16}, scenarios: suite27, repeats: 8, seed: 11,
                   generated_train: 1250}
  # The paper's data-collection mix (MPC + expert override) on the same scenes and seeds, at the
  # paper's expert share: thresholds from experiments/mix_share.py (26.3 % expert actions on a
  # 98-episode pilot of these scenes; the default thresholds gave 54.9 %).
  mix100k: {driver: mix, scenarios: suite27, repeats: 8, seed: 11, generated_train: 1250,
            mix: {take_cost: 60.0, release_cost: 20.0, release_steps: 1}}
  # The mix with expert100k_m16's roomier expert, which both drives and judges the takeovers. It
  # scores the MPC's plans as costlier, so its thresholds are tuned again to the paper's share:
  # take 65 gave 28.9 % on the 98-episode pilot, take 70 20.8 % with 23 collisions
  # (experiments/results/v2/mix_share_mix100k_m16.json).
  mix100k_m16: {driver: mix, expert: {margin0: 0.16}, scenarios: suite27, repeats: 8, seed: 11,
                generated_train: 1250, mix: {take_cost: 65.0, release_cost: 22.0, release_steps: 1}}

evaluation: {scenarios: [suite27_x10, generated_test]}

schedule: cpu_long

# Run order is priority order: the headline comparison first, then the ablations.
runs:
  - {name: ratatouille_s0,     preset: ratatouille,     data: expert100k, seed: 0}
  - {name: base_s0,            preset: base,            data: expert100k, seed: 0}
  # the paper's third baseline: Base's recipe on the LiDAR's bird's-eye view (docs/scand.md)
  - {name: scand_s0,           preset: scand,           data: expert100k, seed: 0}
  - {name: ratatouille_s1,     preset: ratatouille,     data: expert100k, seed: 1}
  - {name: base_s1,            preset: base,            data: expert100k, seed: 1}
  # The ablations that can tell why Ratatouille trails Base (experiments/discussion_v2.md) before
  # the third seeds.
  - {name: no_perturbation_s0, preset: no_perturbation, data: expert100k, seed: 0}
  # Ratatouille's imitation error is about 1.4x Base's on the training states (omega, mean |error|):
  # whether cpu_long's weight decay (0.0833: 17x the paper's 5e-3 coefficient) causes it.
  - {name: paper_wd_s0,        preset: paper_weight_decay, data: expert100k, seed: 0}
  - {name: continuous_s0,      preset: continuous,      data: expert100k, seed: 0}
  # The shipped recipe on demonstrations with more room around people (the dataset's comment).
  - {name: paper_wd_m16_s0,    preset: paper_weight_decay, data: expert100k_m16, seed: 0}
  - {name: base_m16_s0,        preset: base,            data: expert100k_m16, seed: 0}
  # Seed 0 of each ablation above brought Ratatouille level with Base: a second seed of each.
  - {name: paper_wd_s1,        preset: paper_weight_decay, data: expert100k, seed: 1}
  - {name: no_perturbation_s1, preset: no_perturbation, data: expert100k, seed: 1}
  # Ratatouille's failures are at the path (passing its end, leaving the corridor): its 16-wide path
  # embedding against Base's 128.
  - {name: path_embedding_128_s0, preset: path_embedding_128, data: expert100k, seed: 0}
  - {name: ratatouille_s2,     preset: ratatouille,     data: expert100k, seed: 2}
  - {name: base_s2,            preset: base,            data: expert100k, seed: 2}
  - {name: no_flip_s0,         preset: no_flip,         data: expert100k, seed: 0}
  - {name: adam_s0,            preset: adam,            data: expert100k, seed: 0}
  # Seed 2, not 0: these pair with ratatouille_s2, the one Ratatouille run on the collection of
  # expert100k they train on (runs/ was rebuilt on another CPU, whose collection holds other
  # samples: discussion_v2.md, "The third seed"); no_flip_s0 and adam_s0 had started before.
  - {name: h1_s2,              preset: h1,              data: expert100k, seed: 2}
  - {name: ratatouille_28k_s2, preset: ratatouille,     data: expert28k,  seed: 2}
  - {name: ratatouille_mix_s0, preset: ratatouille,     data: mix100k,    seed: 0}
  # The two data fixes together: the mix's path-following data (ratatouille_mix_s0's SR) with the
  # roomier expert's clearance (paper_wd_m16_s0's normalised reward), on the shipped recipe.
  - {name: paper_wd_mix_m16_s0, preset: paper_weight_decay, data: mix100k_m16, seed: 0}
  # Base on the shipped policy's data: the fair test of the shipped recipe.
  - {name: base_mix_m16_s0,    preset: base,            data: mix100k_m16, seed: 0}

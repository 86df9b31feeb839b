"""The whole ROS stack, closed loop, against `ratatouille eval` of the same policy.

Three suite episodes (one per path type) run through sim_bridge, fake_jackal,
override_mux, tracker, state and policy as separate processes over DDS. The
stack adds tracker estimates, latency and acceleration limits, so it is not
expected to reproduce eval's trajectories exactly. Stated tolerance: the same
number of successes give or take one episode, no collision where eval has none
more than once, and mean progress (metres driven) within 25%.

The episodes are ones whose eval outcome does not hang on a fine margin: the shipped policy
reaches the goal on the seed run here, and on most of the scenario's other suite seeds (checked
with `ratatouille eval` whenever a policy is shipped; for the policy shipped in stop 17, on all
four seeds of each circle and on 3 of 4 of `straight_s1_d3`, whose seed 1101 collides). On a marginal episode (eval collides or runs out of time near the
goal) the stack's timing decides the outcome either way, and a loaded run once failed because the
stack reached the goal on two episodes where eval had not. (The circles with people are marginal
for the shipped policies so far, so the circles here are empty and the people are on the straight
path: one standing, three walking. `straight_s2_d3`, used before, is marginal for the policy
shipped in stop 16: it passes the goal on one of its four seeds.)
"""


import pytest

from ros_harness import ROOT, unique_domain

MODEL = ROOT / "models" / "ratatouille_cpu.pt"
SCENARIOS = ("straight_s1_d3", "circle_cw_s1_d0", "circle_ccw_s1_d0")


@pytest.mark.skipif(not MODEL.exists(), reason="the shipped model is not in models/")
def test_stack_agrees_with_eval_on_three_scenarios(tmp_path):
    from ratatouille.sim.evaluate import evaluate
    from ratatouille.sim.scenarios import episodes, load_scenarios
    from ratatouille.stack.stack_eval import run_stack_episodes

    suite = {sc.name: sc for sc in load_scenarios("suite27")}
    chosen = [suite[n].with_seeds(suite[n].seeds[:1]) for n in SCENARIOS]
    items = episodes(chosen)
    stack = run_stack_episodes(items, "suite27", overrides={"policy": {"checkpoint": str(MODEL)}},
                               out_dir=tmp_path, timeout_s=240, domain=unique_domain())
    ref = evaluate(str(MODEL), chosen)["results"]
    logs = "; ".join(f"{r.scenario}: stack {r.outcome} {r.distance:.1f} m / eval {e.outcome} {e.distance:.1f} m"
                     for r, e in zip(stack, ref))
    assert all(r.outcome != "stack_error" for r in stack), logs
    assert abs(sum(r.success for r in stack) - sum(e.success for e in ref)) <= 1, logs
    extra_collisions = sum(r.outcome == "collision" and e.outcome != "collision" for r, e in zip(stack, ref))
    assert extra_collisions <= 1, logs
    d_stack, d_eval = sum(r.distance for r in stack), sum(e.distance for e in ref)
    assert abs(d_stack - d_eval) <= 0.25 * d_eval, logs

# Equivalent mutants: survivors of scripts/mutation.py that cannot change any behaviour.
# module (a key of MODULES in scripts/mutation.py) -> mutant name -> the mutated line (as the report
# prints it; an entry whose mutant no longer has that line, or no longer survives, is reported as
# stale and not excluded) and why it is equivalent. Read a mutant's diff with
#   cd runs/mutation/MODULE && ../../../.venv/bin/python -m mutmut show NAME
# List a mutant here only when no input the code can receive makes it behave differently.
metrics:
  ratatouille.sim.metrics.x__arrays__mutmut_3:
    mutant: ref = np.array([reference.get(r.key, np.nan) if reference else np.nan for r in results], dtype=None)
    why: 'dtype=None: the list holds Python floats and NaN (expert returns are written with float()), from which NumPy infers float64 anyway; ints would give int64, made float exactly by the np.where with 0.0'
  ratatouille.sim.metrics.x__arrays__mutmut_5:
    mutant: ref = np.array([reference.get(r.key, np.nan) if reference else np.nan for r in results], )
    why: 'dtype dropped: the list holds Python floats and NaN, from which NumPy infers float64 anyway; ints would give int64, made float exactly by the np.where with 0.0'
  ratatouille.sim.metrics.x__arrays__mutmut_9:
    mutant: ref = np.array([reference.get(r.key, None) if reference else np.nan for r in results], dtype=np.float64)
    why: 'get(key, None) into a float64 array: NumPy converts None to NaN, the same missing marker as np.nan'
  ratatouille.sim.metrics.x__arrays__mutmut_11:
    mutant: ref = np.array([reference.get(r.key, ) if reference else np.nan for r in results], dtype=np.float64)
    why: get(key) returns None for a missing key, which the float64 array stores as NaN, the same as np.nan
  ratatouille.sim.metrics.x__arrays__mutmut_17:
    mutant: 'return {"success": np.array([r.success for r in results], dtype=None),'
    why: 'success as a bool array: its sums are the same integer counts and time * success the same products as with 0.0/1.0'
  ratatouille.sim.metrics.x__arrays__mutmut_19:
    mutant: 'return {"success": np.array([r.success for r in results], ),'
    why: 'success as a bool array (dtype dropped): its sums are the same integer counts and time * success the same products'
  ratatouille.sim.metrics.x__arrays__mutmut_23:
    mutant: '"collision": np.array([r.outcome == "collision" for r in results], dtype=None),'
    why: 'collision as a bool array: its sums are the same integer counts, so coll / dist and coll == 0 are unchanged'
  ratatouille.sim.metrics.x__arrays__mutmut_25:
    mutant: '"collision": np.array([r.outcome == "collision" for r in results], ),'
    why: 'collision as a bool array (dtype dropped): its sums are the same integer counts, so coll / dist and coll == 0 are unchanged'
  ratatouille.sim.metrics.x__arrays__mutmut_32:
    mutant: '"distance": np.array([r.distance for r in results], dtype=None),'
    why: 'dtype=None: distances are Python floats (float64 inferred) or ints, whose int64 sums are exact and divide to the same float'
  ratatouille.sim.metrics.x__arrays__mutmut_34:
    mutant: '"distance": np.array([r.distance for r in results], ),'
    why: 'dtype dropped: distances are Python floats (float64 inferred) or ints, whose int64 sums are exact and divide to the same float'
  ratatouille.sim.metrics.x__arrays__mutmut_38:
    mutant: '"time": np.array([r.time for r in results], dtype=None),'
    why: 'dtype=None: times are Python floats (float64 inferred) or ints; time * success is float64 either way'
  ratatouille.sim.metrics.x__arrays__mutmut_40:
    mutant: '"time": np.array([r.time for r in results], ),'
    why: 'dtype dropped: times are Python floats (float64 inferred) or ints; time * success is float64 either way'
  ratatouille.sim.metrics.x__arrays__mutmut_44:
    mutant: '"reward": np.array([r.reward for r in results], dtype=None),'
    why: 'dtype=None: rewards are Python floats (float64 inferred) or ints, whose int64 sums are exact and divide by n to the same float'
  ratatouille.sim.metrics.x__arrays__mutmut_46:
    mutant: '"reward": np.array([r.reward for r in results], ),'
    why: 'dtype dropped: rewards are Python floats (float64 inferred) or ints, whose int64 sums are exact and divide by n to the same float'
  ratatouille.sim.metrics.x__arrays__mutmut_49:
    mutant: '"paired": paired.astype(None), "own_paired": np.where(paired, [r.reward for r in results], 0.0),'
    why: 'astype(None) is astype(float64): NumPy''s default dtype'
  ratatouille.sim.metrics.x__resample_indices__mutmut_9:
    mutant: return np.random.default_rng(seed).integers(n, size=(resamples, n))
    why: integers(n, size=...) draws from [0, n) like integers(0, n, size=...), and the same stream from the same generator (test_ratio_metrics_are_recomputed_on_each_resample draws with the two-argument form)
  ratatouille.sim.metrics.x__resampled_metrics__mutmut_52:
    mutant: nt = np.where(succ >= 0, (a["time"] * a["success"])[idx].sum(1) / succ, np.nan)
    why: succ >= 0 adds only resamples with no success, where the numerator is also 0 so 0 / 0 gives NaN (warning suppressed), the same NaN as the else branch
  ratatouille.sim.metrics.x__resampled_metrics__mutmut_63:
    mutant: npair = a["paired"][idx].sum(None)
    why: 'npair summed over everything: the npair > 0 test is implied by ref > 0 on each row (unpaired episodes add 0 to ref), so the result is unchanged'
  ratatouille.sim.metrics.x__resampled_metrics__mutmut_84:
    mutant: norm = np.where((npair >= 0) & (ref > 0), own / ref, np.nan)
    why: npair >= 0 is always true, and npair > 0 is implied by ref > 0 on each row (unpaired episodes add 0 to ref), so the result is unchanged
  ratatouille.sim.metrics.x_result_from_world__mutmut_47:
    mutant: min_clearance=float(min(clear)) if clear else float("INF"),
    why: 'float(''INF'') is float(''inf''): Python parses the name case-insensitively'
  ratatouille.sim.metrics.x_results_from_records__mutmut_7:
    mutant: 'if kw.get("min_clearance", None) is None:'
    why: 'the default only decides whether a missing key is replaced: None makes it inf, which is the dataclass default the 0.0 default leaves it to'
  ratatouille.sim.metrics.x_results_from_records__mutmut_9:
    mutant: 'if kw.get("min_clearance", ) is None:'
    why: 'the default only decides whether a missing key is replaced: None makes it inf, which is the dataclass default the 0.0 default leaves it to'
  ratatouille.sim.metrics.x_results_from_records__mutmut_12:
    mutant: 'if kw.get("min_clearance", 1.0) is None:'
    why: 'the default only decides whether a missing key is replaced: 1.0, like 0.0, is not None, so a missing key keeps the dataclass default inf'
  ratatouille.sim.metrics.x_results_from_records__mutmut_19:
    mutant: kw["min_clearance"] = float("INF")
    why: 'float(''INF'') is float(''inf''): Python parses the name case-insensitively'
mux:
  ratatouille.runtime.mux.xǁEstopStreamǁaccept__mutmut_18:
    mutant: self._seen[key] = ""
    why: '_seen is used as an insertion-ordered set: only its keys are read (membership, the oldest key), never the values'
  ratatouille.runtime.mux.xǁOverrideMuxǁ__init____mutmut_6:
    mutant: self._joy = _Source("joystick", self.config.joy_timeout, engaged=None)
    why: 'the joystick''s initial engaged flag is never read: output() reads it only while the joystick is fresh, which needs an accepted message, and joy() sets engaged on every acceptance'
  ratatouille.runtime.mux.xǁOverrideMuxǁ__init____mutmut_9:
    mutant: self._joy = _Source("joystick", self.config.joy_timeout, )
    why: 'the joystick''s initial engaged flag (now the default True) is never read: output() reads it only while the joystick is fresh, which needs an accepted message, and joy() sets engaged on every acceptance'
  ratatouille.runtime.mux.xǁOverrideMuxǁ__init____mutmut_12:
    mutant: self._joy = _Source("joystick", self.config.joy_timeout, engaged=True)
    why: 'the joystick''s initial engaged flag is never read: output() reads it only while the joystick is fresh, which needs an accepted message, and joy() sets engaged on every acceptance'
  ratatouille.runtime.mux.xǁOverrideMuxǁ__init____mutmut_24:
    mutant: 'self._seq = 1                  # counts inputs, to order them against e-stop releases'
    why: the counter is only used as seq > release_seq, release_seq being 0 before any release (below every accepted seq from either start) and the counter's own value after one, so starting at 1 changes no comparison
  ratatouille.runtime.mux.xǁOverrideMuxǁ_advance__mutmut_8:
    mutant: 'if self._last_now is not None and now <= self._last_now:'
    why: 'an equal time now enters the backward branch, where a 0 s step is within the tolerance and returns the last time, which equals now: the same result'
  ratatouille.runtime.mux.xǁOverrideMuxǁautonomous__mutmut_27:
    mutant: self._seq += 2
    why: the input counter is only compared with itself (seq > the counter at the last release); any strictly increasing step orders inputs and releases the same
  ratatouille.runtime.mux.xǁOverrideMuxǁjoy__mutmut_77:
    mutant: self._seq += 2
    why: the input counter is only compared with itself (seq > the counter at the last release); any strictly increasing step orders inputs and releases the same
extract:
  ratatouille.bags.extract.x__episodes__mutmut_4:
    mutant: 'while cur and np.abs(cur[0][0].robot_history[:cur[0][0].robot_len]).max(initial=None) < 1e-3:'
    why: the slice holds robot_len >= 1 rows (every state has its current position), so max() needs no initial value and returns the same
  ratatouille.bags.extract.x__episodes__mutmut_11:
    mutant: 'while cur and np.abs(cur[0][0].robot_history[:cur[0][0].robot_len]).max(initial=0.0) <= 1e-3:'
    why: 'robot histories are float32 (build_state) and NumPy compares float32 with the float 1e-3 in float64, where no float32 equals 1e-3: < and <= agree'
  ratatouille.bags.extract.x__events__mutmut_19:
    mutant: pts = np.array([[p.pose.position.x, p.pose.position.y] for p in m.poses], dtype=None)
    why: 'path points are the float64 fields of geometry_msgs/Point, from which NumPy infers float64 anyway (an empty path: float64 too)'
  ratatouille.bags.extract.x__events__mutmut_21:
    mutant: pts = np.array([[p.pose.position.x, p.pose.position.y] for p in m.poses], )
    why: 'path points are the float64 fields of geometry_msgs/Point, from which NumPy infers float64 anyway (an empty path: float64 too)'
  ratatouille.bags.extract.x__events__mutmut_23:
    mutant: ev.append((t, 1, "path", pts.reshape(-1, 2)))
    why: the sort is stable and the paths are appended first, so a path still precedes any other event at the same bag time
  ratatouille.bags.extract.x__events__mutmut_31:
    mutant: ev.append((t, 0, "path", pts.reshape(-2, 2)))
    why: 'NumPy 1.26 (pinned) takes any negative size in reshape as the unknown one: reshape(-2, 2) is reshape(-1, 2)'
  ratatouille.bags.extract.x__events__mutmut_67:
    mutant: 'ev.append((t, 2, kind, (s, *tracks_of_msg(m))))     # positions, velocities'
    why: a different priority only reorders events of different kinds received at the same bag time, and the replay feeds each kind into its own input (the last command only from commands), so every tick sees the same inputs
  ratatouille.bags.extract.x__events__mutmut_73:
    mutant: ev.append((t, 2, "command", (t, *twist_values(m), t if stamp is None else stamp)))
    why: a different priority only reorders events of different kinds received at the same bag time, and the replay feeds each kind into its own input (the last command only from commands), so every tick sees the same inputs
  ratatouille.bags.extract.x__tick__mutmut_47:
    mutant: best, best_score = None, -2
    why: agreement() is never negative, so the first option tried beats -2 exactly as it beats -1
  ratatouille.bags.extract.x__tick__mutmut_73:
    mutant: 'if score == 5:'
    why: 'without the early return the loop keeps the first option with the highest score (a later equal score does not replace it), which is the first score-4 option it would have returned: the same result, later'
  ratatouille.bags.extract.x_extract_bag__mutmut_29:
    mutant: raise BagError(None)
    why: 'unreachable: resolve_topics requires the command role with messages, and every command message is an event, so events is never empty'
  ratatouille.bags.extract.xǁ_Replayǁ__init____mutmut_5:
    mutant: self.path_id = 1
    why: 'path_id is only compared for equality between ticks (nxt_path == path_id): another starting value changes no comparison'
  ratatouille.bags.extract.xǁ_Replayǁapply__mutmut_6:
    mutant: self.path_id -= 1
    why: 'path_id is only compared for equality between ticks: stepping down instead of up still gives each path message its own id'
  ratatouille.bags.extract.xǁ_Replayǁapply__mutmut_7:
    mutant: self.path_id += 2
    why: 'path_id is only compared for equality between ticks: a step of 2 still gives each path message its own id'
  ratatouille.bags.extract.xǁ_Replayǁclone__mutmut_7:
    mutant: 'return copy.deepcopy(self, memo={} if (path is None) and False else {id(path): path})'
    why: the memo maps the path to itself whenever there is one, as before; with no path it maps None to None, which deepcopy returns as itself anyway
state:
  ratatouille.core.state.x__largest__mutmut_4:
    mutant: a = np.abs(np.asarray(arr, dtype=None))
    why: 'the arrays are float (float32 states, float64 inputs): abs and max of a float32 array give the value its float64 copy gives'
  ratatouille.core.state.x__largest__mutmut_6:
    mutant: a = np.abs(np.asarray(arr, ))
    why: 'the arrays are float (float32 states, float64 inputs): abs and max of a float32 array give the value its float64 copy gives'
  ratatouille.core.state.x__largest__mutmut_10:
    mutant: return float(a.max()) if a.size else 1.0
    why: the only empty arrays it gets are a command history of length 0 or no commands at all, compared with the 100 m/s or rad/s limit, which 1.0 does not exceed
  ratatouille.core.state.x_build_state__mutmut_12:
    mutant: poses = np.asarray(robot_poses, dtype=np.float64).reshape(-2, 3)
    why: 'NumPy 1.26 (pinned) takes any negative size in reshape as the unknown one: reshape(-2, 3) is reshape(-1, 3)'
  ratatouille.core.state.x_build_state__mutmut_65:
    mutant: cmds = np.asarray(commands, dtype=None).reshape(-1, 2)
    why: the commands end in the float32 command history either way, with the same values; the finiteness and limit checks read the same numbers
  ratatouille.core.state.x_build_state__mutmut_67:
    mutant: cmds = np.asarray(commands, ).reshape(-1, 2)
    why: the commands end in the float32 command history either way, with the same values; the finiteness and limit checks read the same numbers
  ratatouille.core.state.x_build_state__mutmut_69:
    mutant: cmds = np.asarray(commands, dtype=np.float64).reshape(-2, 2)
    why: 'NumPy 1.26 (pinned) takes any negative size in reshape as the unknown one: reshape(-2, 2) is reshape(-1, 2)'
  ratatouille.core.state.x_build_state__mutmut_94:
    mutant: track = np.asarray(track, dtype=None).reshape(-1, 2)
    why: world_to_robot converts the points to float64 itself, and the finiteness and world checks read the same numbers
  ratatouille.core.state.x_build_state__mutmut_96:
    mutant: track = np.asarray(track, ).reshape(-1, 2)
    why: world_to_robot converts the points to float64 itself, and the finiteness and world checks read the same numbers
  ratatouille.core.state.x_build_state__mutmut_98:
    mutant: track = np.asarray(track, dtype=np.float64).reshape(-2, 2)
    why: 'NumPy 1.26 (pinned) takes any negative size in reshape as the unknown one: reshape(-2, 2) is reshape(-1, 2)'
  ratatouille.core.state.x_build_state__mutmut_132:
    mutant: humans = np.stack(rows) if rows else np.zeros((0, t, 2), dtype=None)
    why: 'the empty array is converted with astype(np.float32) when the state is made: the same empty float32 array'
  ratatouille.core.state.x_build_state__mutmut_134:
    mutant: humans = np.stack(rows) if rows else np.zeros((0, t, 2), )
    why: 'the empty array is converted with astype(np.float32) when the state is made: the same empty float32 array'
  ratatouille.core.state.x_check_state_range__mutmut_32:
    mutant: 'for i, n in enumerate(np.asarray(state.human_len)[: state.humans.shape[0]]) if 0 <= n <= t]'
    why: 'a human of length 0 adds the empty slice humans[i, :0], which is finite and has largest value 0: no check changes'
  ratatouille.core.state.x_check_state_range__mutmut_48:
    mutant: for name, arr in (("XXpathXX", state.path), ("robot_history", state.robot_history),
    why: 'unreachable name: a non-finite path value is reported first by the ''path positions'' or ''path headings'' check, which together cover every column'
  ratatouille.core.state.x_check_state_range__mutmut_49:
    mutant: for name, arr in (("PATH", state.path), ("robot_history", state.robot_history),
    why: 'unreachable name: a non-finite path value is reported first by the ''path positions'' or ''path headings'' check, which together cover every column'
  ratatouille.core.state.x_flip_action__mutmut_5:
    mutant: out = np.array(action, )
    why: np.array copies by default (copy=True)
  ratatouille.core.state.x_flip_action__mutmut_8:
    mutant: out[..., 1] /= -1.0
    why: x / -1.0 is exactly -x in IEEE 754 arithmetic
  ratatouille.core.state.x_flip_state__mutmut_3:
    mutant: path[:, 1] /= -1.0
    why: x / -1.0 is exactly -x in IEEE 754 arithmetic
  ratatouille.core.state.x_flip_state__mutmut_8:
    mutant: path[:, 3] /= -1.0
    why: x / -1.0 is exactly -x in IEEE 754 arithmetic
  ratatouille.core.state.x_flip_state__mutmut_14:
    mutant: robot[:, 1] /= -1.0
    why: x / -1.0 is exactly -x in IEEE 754 arithmetic
  ratatouille.core.state.x_flip_state__mutmut_20:
    mutant: cmds[:, 1] /= -1.0
    why: x / -1.0 is exactly -x in IEEE 754 arithmetic
  ratatouille.core.state.x_flip_state__mutmut_26:
    mutant: humans[..., 1] /= -1.0
    why: x / -1.0 is exactly -x in IEEE 754 arithmetic
  ratatouille.core.state.xǁStateBatchǁflipped__mutmut_4:
    mutant: sign = torch.ones(b, dtype=None, device=self.path.device)
    why: the sign is +-1, exact in any float dtype, so the in-place products are the same whatever the sign's dtype
  ratatouille.core.state.xǁStateBatchǁflipped__mutmut_7:
    mutant: sign = torch.ones(b, device=self.path.device)
    why: the sign is +-1, exact in any float dtype, so the in-place products are the same whatever the sign's dtype
  ratatouille.core.state.xǁStateBatchǁflipped__mutmut_23:
    mutant: path[..., 1] /= sign[:, None]
    why: the sign is +-1 and x / s is exactly x * s for s = +-1 in IEEE 754 arithmetic
  ratatouille.core.state.xǁStateBatchǁflipped__mutmut_26:
    mutant: path[..., 3] /= sign[:, None]
    why: the sign is +-1 and x / s is exactly x * s for s = +-1 in IEEE 754 arithmetic
  ratatouille.core.state.xǁStateBatchǁflipped__mutmut_30:
    mutant: robot[..., 1] /= sign[:, None]
    why: the sign is +-1 and x / s is exactly x * s for s = +-1 in IEEE 754 arithmetic
  ratatouille.core.state.xǁStateBatchǁflipped__mutmut_34:
    mutant: cmds[..., 1] /= sign[:, None]
    why: the sign is +-1 and x / s is exactly x * s for s = +-1 in IEEE 754 arithmetic
  ratatouille.core.state.xǁStateBatchǁflipped__mutmut_38:
    mutant: humans[..., 1] /= sign[:, None, None]
    why: the sign is +-1 and x / s is exactly x * s for s = +-1 in IEEE 754 arithmetic
  ratatouille.core.state.xǁStateBatchǁflipped__mutmut_51:
    mutant: mirror = (sign <= 0).view(-1, 1, 1, 1)
    why: 'the sign is +-1: sign <= 0 and sign < 0 select the same rows'
  ratatouille.core.state.xǁStateBatchǁflipped__mutmut_52:
    mutant: mirror = (sign < 1).view(-1, 1, 1, 1)
    why: 'the sign is +-1: sign < 1 and sign < 0 select the same rows'

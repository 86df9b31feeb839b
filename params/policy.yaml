# policy: policy state -> model -> command + action chunk.
# Defaults: PolicyNodeParams (ratatouille_nodes/policy.py): checkpoint models/ratatouille_cpu.pt,
# receding-horizon execution, a zero command when the latest state is older than 0.5 s; the safety
# shield on (shield.enabled) with a 0.22 m margin between surfaces (shield.margin; ShieldConfig in
# ratatouille.core.shield).
# Only what differs from the defaults below.
/**:
  ros__parameters: {}

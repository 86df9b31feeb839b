# policy: policy state -> model -> command + action chunk.
# Defaults: PolicyNodeParams (ratatouille_nodes/policy.py): checkpoint models/ratatouille_cpu.pt,
# receding-horizon execution, a zero command when the latest state is older than 0.5 s.
# Only what differs from the defaults below.
/**:
  ros__parameters: {}

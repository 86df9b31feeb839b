# mpc: human-blind path-tracking MPC (stand-in for VT&R3's /vtr/command).
# Only what differs from the defaults goes here; defaults: MPCParams in ratatouille_nodes/mpc.py.
/**:
  ros__parameters: {}

# sim_bridge: one simulator episode for the ROS stack (see ratatouille_nodes/sim_bridge.py).
# Only what differs from the defaults goes here; defaults: SimBridgeParams in
# ratatouille_nodes/sim_bridge.py, and the expert's joystick mapping (enable_button, axis_linear,
# scale_linear, ...; it must be the mux's) JoyMapping in src/ratatouille/runtime/mux.py.
/**:
  ros__parameters: {}

# override_mux: the expert's joystick over the autonomous source, e-stop lock (ratatouille_nodes/override_mux.py).
# Defaults: OverrideMuxParams (the node) and MuxConfig / JoyMapping (ratatouille.runtime.mux):
# 20 Hz output, 0.5 s source timeouts as the Jackal's twist_mux, v in [0, 1] m/s, |omega| <= 1 rad/s,
# the Jackal controller's L1 deadman and R1 turbo. Joystick keys take teleop_twist_joy's names
# (enable_button, axis_linear.x, scale_angular.yaw, ...), so a teleop YAML carries over.
# Only what differs from the defaults below.
/**:
  ros__parameters: {}

# override_mux on the Jackal (J100) with Clearpath's Jazzy stack: only what differs from
# OverrideMuxParams / MuxConfig / JoyMapping (params/override_mux.yaml's defaults).
# - output: a twist_mux input, not platform/cmd_vel (Clearpath's twist_mux publishes that; add
#   the entry of docs/robot.md to its parameters so this input has the highest priority);
# - joystick: Clearpath's joy_node topic and its teleop_twist_joy scales for the J100's PS4
#   controller (deadman L1 = 4, turbo R1 = 5, left stick: axes 1 and 0, as the defaults). The
#   mux still clamps to the policy's limits (v in [0, 1] m/s, |omega| <= 1 rad/s), so turbo tops
#   out there;
# - e-stop: Clearpath's lock topic (std_msgs/Bool, published volatile; the mux hears volatile and
#   transient-local publishers alike).
/**:
  ros__parameters:
    output_topic: ratatouille/cmd_vel
    joy_topic: joy_teleop/joy
    estop_topic: platform/emergency_stop
    scale_linear.x: 0.4
    scale_linear_turbo.x: 2.0
    scale_angular.yaw: 0.6
    scale_angular_turbo.yaw: 1.4

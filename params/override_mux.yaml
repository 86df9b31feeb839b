# override_mux: the expert's joystick over the autonomous source, e-stop lock (ratatouille_nodes/override_mux.py).
# Types are strict: write floats with a decimal point.
/**:
  ros__parameters:
    rate_hz: 20.0                         # output (command + status) rate, node clock
    joy_topic: joy                        # sensor_msgs/Joy
    autonomous_topic: /ratatouille/policy/cmd_vel   # /vtr/command (Twist) while collecting with the MPC
    autonomous_stamped: true              # false for VT&R3's unstamped /vtr/command
    estop_topic: /ratatouille/estop       # std_msgs/Bool, true = locked (latched)
    output_topic: platform/cmd_vel
    status_topic: /ratatouille/mux/status
    use_stamped: true                     # TwistStamped out, as the Jazzy Jackal expects; false: Twist
    frame_id: base_link
    check_stamps: true                    # drop out-of-order / stale-on-arrival stamped inputs
    joy_timeout: 0.5                      # s, as the Jackal's twist_mux
    autonomous_timeout: 0.5               # s
    estop_timeout: 0.0                    # > 0: e-stop is a heartbeat, silence locks; 0: latched state
    estop_initially_locked: false
    v_min: 0.0                            # the policy's action space has no reverse
    v_max: 1.0
    omega_max: 1.0
    log_throttle_s: 2.0
    publish_on_input: true                # also publish at once when an input is accepted (lower latency)
    # Joystick mapping, teleop_twist_joy's names (Jackal controller: L1 deadman, R1 turbo).
    enable_button: 4
    enable_turbo_button: 5
    axis_linear:
      x: 1
    axis_angular:
      yaw: 0
    scale_linear:
      x: 0.5
    scale_linear_turbo:
      x: 1.0
    scale_angular:
      yaw: 1.0
    scale_angular_turbo:
      yaw: 1.0

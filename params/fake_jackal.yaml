# fake_jackal: kinematic Jackal platform (ratatouille_nodes/fake_jackal.py).
# Limits: Clearpath jackal_control control.yaml (jackal_velocity_controller).
/**:
  ros__parameters:
    cmd_topic: platform/cmd_vel
    odom_topic: platform/odom
    use_stamped: true           # TwistStamped in (Jazzy Jackal); false: Twist
    rate_hz: 50.0               # integration and odometry rate, node clock
    cmd_timeout: 0.5            # s without a command -> decelerate to a stop
    v_max: 2.0                  # m/s
    a_max: 20.0                 # m/s^2
    omega_max: 4.0              # rad/s
    alpha_max: 25.0             # rad/s^2
    odom_frame: odom
    base_frame: base_link
    initial_pose: [0.0, 0.0, 0.0]   # x, y, yaw in odom
    log_throttle_s: 2.0

# fake_jackal: kinematic Jackal platform (ratatouille_nodes/fake_jackal.py).
# Defaults: FakeJackalParams (the node) and JackalConfig (ratatouille.runtime.jackal): the Jackal
# controller's limits (2.0 m/s, 20 m/s^2, 4.0 rad/s, 25 rad/s^2), 50 Hz, 0.5 s command timeout,
# TwistStamped in, odometry in frame odom. Only what differs from the defaults below.
/**:
  ros__parameters: {}

# bag_player: a bag's input topics into the stack, owning /clock (ratatouille_nodes/bag_player.py, docs/bags.md).
/**:
  ros__parameters:
    bag: ""                     # bag directory (required)
    topics:                     # input topics to play (types and QoS from the bag and ratatouille.bags.topics)
      - joy
      - /vtr/command
      - /ratatouille/policy/cmd_vel
      - /ratatouille/estop
    timing: stamp               # stamp: stamped messages at their header stamp (<= receipt); receipt: as ros2 bag play
    clock_step: 0.01            # s of sim time between /clock messages (the simulator's clock period)
    real_time_factor: 1.0       # sim seconds per wall second
    settle_s: 0.003             # wall s between a /clock and the messages of that time, and between topics
    lead_in_s: 0.5              # s of clock before the first message
    tail_s: 1.0                 # s of clock after the last message, then exit 0 (ends the stack)
    start_s: 0.0                # play from this far into the bag (s after its first input message)
    duration_s: 0.0             # and this long (0 = to the end)
    wait_for: ["/clock:1"]      # topic:N -- start once each topic has N subscribers in the graph
    ready_timeout_s: 60.0       # wall s to wait for them, then exit 1 naming what is missing
    match_wait_s: 1.0           # wall s after that, for DDS to match every publisher/subscriber pair

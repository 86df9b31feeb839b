# tracker on the Jackal: only what differs from TrackerNodeParams / TrackerConfig. Set the Ouster's
# mount in base_link here (sensor_xyz in m, sensor_rpy in rad; from the robot's description:
# `ros2 run tf2_ros tf2_echo base_link os_sensor`), e.g. `sensor_xyz: [0.0, 0.0, 0.4]`. Until then the
# sensor is taken to sit at base_link, which places people off by the mount's offset.
/**:
  ros__parameters: {}

# tracker: person detections (sensor frame) + localised pose -> Norfair tracks in the T&R frame.
# Defaults: TrackerNodeParams (ratatouille_nodes/tracker.py) and TrackerConfig
# (ratatouille.runtime.tracking: 10 Hz, 1 m gate, constant-velocity Kalman filter).
# Only what differs from the defaults below.
/**:
  ros__parameters: {}

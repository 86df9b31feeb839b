# tracker: person detections (sensor frame) + localised pose -> Norfair tracks in the T&R frame.
# Defaults: TrackerNodeParams (ratatouille_nodes/tracker.py) and TrackerConfig
# (ratatouille.runtime.tracking: 10 Hz, 1 m gate, constant-velocity Kalman filter).
# Only what differs from the defaults below, and confirm_hits, stated where it is tuned:
# confirm_hits (N): a track enters the tracks, and so the policy state, only after N consecutive
# tracker steps matched to a detection; each step above 1 adds one tracker period (0.1 s at 10 Hz)
# before a new person is seen (docs/perception.md, "The detections -> state gate").
/**:
  ros__parameters:
    confirm_hits: 3

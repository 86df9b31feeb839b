# markers: tracks, the state's local path and the action chunks as MarkerArray topics (ratatouille_nodes/markers.py).
# Only what differs from the defaults goes here; defaults: MarkersParams in ratatouille_nodes/markers.py.
/**:
  ros__parameters: {}

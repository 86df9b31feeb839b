# detector: YOLOX person detection on the Ouster reflectivity/range images (ratatouille_nodes/detector.py).
# Only what differs from the defaults goes here; defaults: DetectorParams in ratatouille_nodes/detector.py.
/**:
  ros__parameters: {}

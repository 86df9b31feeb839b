# detector: YOLOX person detection on the Ouster reflectivity/range images (ratatouille_nodes/detector.py).
# Only what differs from the defaults goes here; defaults: DetectorParams in ratatouille_nodes/detector.py.
# score_threshold: the shipped model's, chosen on validation (models/yolox_nano_person.md): at most
# 0.1 false positives per real frame, cross-validated over the seven real scans.
/**:
  ros__parameters:
    score_threshold: 0.6

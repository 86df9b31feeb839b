# detector: YOLOX person detection on the Ouster reflectivity/range images (ratatouille_nodes/detector.py).
# Only what differs from the defaults goes here; defaults: DetectorParams in ratatouille_nodes/detector.py.
# score_threshold: the shipped model's, stored in its checkpoint (models/yolox_nano_person.md): the
# lowest with at most 0.1 false positives per frame on the synthetic validation frames and on the
# real training scans; 0 per real frame at it, cross-validated over the seven real scans.
/**:
  ros__parameters:
    score_threshold: 0.6

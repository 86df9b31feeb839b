"""Perception: YOLOX person detection on the Ouster reflectivity image, range-image geometry,
synthetic Ouster frames and the detector trainer (ROS-free; the ``detector`` node wraps it)."""

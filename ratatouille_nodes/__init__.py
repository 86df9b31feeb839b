"""Thin rclpy nodes around the ROS-free library ``ratatouille``.

Each module is one node with a small class and a ``main()``; run one with
``python -m ratatouille_nodes.<name> --ros-args --params-file params/<name>.yaml``
or start a configured set with ``ratatouille launch``.
"""

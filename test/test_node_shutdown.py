"""A node stopped by Ctrl-C while a callback is running exits cleanly (code 0).

rclpy's SIGINT handler shuts the context down at once; a timer callback already under way then
fails on its publish with "publisher's context is invalid". The override mux once exited 1 that way
in a loaded suite run (test_mux_dds's teardown). The test makes the same state deterministically:
a timer that shuts the context down and then publishes."""

from __future__ import annotations

import pytest


from ros_harness import ros  # noqa: F401 - the fixture

import rclpy  # noqa: E402
from rclpy.node import Node  # noqa: E402
from std_msgs.msg import Empty  # noqa: E402

from ratatouille_nodes.common import run_node  # noqa: E402


class PublishesAfterShutdown(Node):
    NAME = "publishes_after_shutdown"

    def __init__(self):
        super().__init__(self.NAME)
        self.pub = self.create_publisher(Empty, "tick", 10)
        self.create_timer(0.01, self._on_timer)

    def _on_timer(self):
        rclpy.shutdown()             # what the SIGINT handler does, between two lines of a callback
        self.pub.publish(Empty())    # raises: the publisher's context is invalid


class FailsWhileRunning(Node):
    NAME = "fails_while_running"

    def __init__(self):
        super().__init__(self.NAME)
        self.create_timer(0.01, self._on_timer)

    def _on_timer(self):
        raise RuntimeError("a real bug in a callback")


def test_a_publish_after_the_context_shut_down_is_a_clean_exit(ros):
    assert run_node(PublishesAfterShutdown, argv=["n"]) == 0


def test_a_runtime_error_with_the_context_up_still_fails_the_node(ros):
    with pytest.raises(RuntimeError, match="a real bug"):
        run_node(FailsWhileRunning, argv=["n"])

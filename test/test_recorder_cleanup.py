"""The recorder removes the bag folder it created when it fails to start (it once left a
half-made folder that blocked the next start with "exists already")."""

from __future__ import annotations

import os

import pytest

from ros_harness import ros, unique_domain  # noqa: F401 - ros: the fixture

from ratatouille_nodes import recorder as rec  # noqa: E402


@pytest.mark.parametrize("fail_in", ["create_timer", "create_subscription"])
def test_a_failed_start_removes_the_bag_it_created(tmp_path, ros, monkeypatch, capsys, fail_in):
    bag = tmp_path / "new" / "session"          # the recorder makes both folders
    def broken(self, *a, **k):
        raise RuntimeError("simulated failure\nsecond line")
    monkeypatch.setattr(rec.Recorder, fail_in, broken)
    code = rec.run_node(rec.Recorder, argv=["recorder", "--ros-args", "-p", f"bag:={bag}"], run=rec.record)
    assert code == 2
    err = [ln for ln in capsys.readouterr().err.splitlines() if ln.strip() and not ln.startswith("[")]
    assert len(err) == 1 and err[0].startswith("recorder: refusing to start: bag: could not start recording"), err
    assert "simulated failure" in err[0] and "removed" in err[0]
    assert not bag.exists() and not bag.parent.exists()
    assert tmp_path.exists() and os.listdir(tmp_path) == []
    # the next start is not blocked by a leftover folder
    monkeypatch.undo()
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    monkeypatch.setenv("ROS_DOMAIN_ID", str(unique_domain()))
    node_holder = {}

    def start_only(node):
        node.start()
        node_holder["bag"] = node.writer.path
        node.close()
        return 0
    assert rec.run_node(rec.Recorder, argv=["recorder", "--ros-args", "-p", f"bag:={bag}"], run=start_only) == 0
    assert bag.exists()


def test_an_absurd_flush_period_is_refused_before_any_bag(tmp_path, ros, capsys):
    bag = tmp_path / "b"
    code = rec.run_node(rec.Recorder, argv=["recorder", "--ros-args", "-p", f"bag:={bag}",
                                            "-p", "flush_period_s:=1e12"], run=rec.record)
    assert code == 2 and not bag.exists()
    assert "flush_period_s must be in (0, 60]" in capsys.readouterr().err

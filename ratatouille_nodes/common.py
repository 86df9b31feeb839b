"""What every node shares: loopback-only start-up, QoS profiles, strict parameters, clean spin.

Parameters have one owner: a frozen dataclass. :func:`declare_config` declares each of its
fields as a ROS parameter with the dataclass's default and reads the values back into the
dataclass (whose ``__post_init__`` validates them); the YAML files in ``params/`` hold only
what differs from those defaults. :func:`run_node` turns every bad setting -- a wrong type, an
unknown key, a value the dataclass rejects, an unreadable parameters file -- into one line on
stderr, ``NODE: refusing to start: PARAM: reason``, and exit code 2.
"""

from __future__ import annotations

import math
import os
import re
import sys
import time
from dataclasses import MISSING, fields, is_dataclass
from typing import Any, Callable, Mapping

from ratatouille.runtime.middleware import dds_environment

# Never multicast beyond this machine, and a shared-memory segment that holds LiDAR images:
# set before rclpy creates its participant.
dds_environment()

import rclpy  # noqa: E402
from rcl_interfaces.msg import ParameterDescriptor  # noqa: E402
from rclpy.exceptions import ParameterException  # noqa: E402
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor, SingleThreadedExecutor  # noqa: E402
from rclpy.node import Node  # noqa: E402
from rclpy.qos import (DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy,  # noqa: E402
                       qos_profile_sensor_data)

#: Sensor streams (detections, images, odometry): best effort, keep the latest few.
SENSOR_QOS = qos_profile_sensor_data
#: Commands and derived state: reliable, shallow queue.
RELIABLE_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10, reliability=ReliabilityPolicy.RELIABLE)
#: Published once, needed by late joiners (taught path, sensor metadata).
LATCHED_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1, reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL)
#: The profiles by the names the topic table (:mod:`ratatouille.core.topics`) uses.
QOS_BY_NAME = {"sensor": SENSOR_QOS, "reliable": RELIABLE_QOS, "latched": LATCHED_QOS}

#: Parameters every node has without declaring them.
_BUILTIN_PARAMETERS = {"use_sim_time", "start_type_description_service"}


class ParameterError(ValueError):
    """A parameter the node cannot start with; ``param`` names it."""

    def __init__(self, param: str, reason: str):
        super().__init__(f"{param}: {reason}")
        self.param, self.reason = param, reason


# ---------------------------------------------------------------- parameters
def _kind(value: Any, annotation: str) -> str:
    """The parameter kind of a dataclass field: bool, int, float, str, or one of them + '[]'."""
    if isinstance(value, bool):
        return "bool"
    if isinstance(value, int):
        return "int"
    if isinstance(value, float):
        return "float"
    if isinstance(value, str):
        return "str"
    if isinstance(value, (list, tuple)):
        if value:
            return _kind(value[0], "") + "[]"
        for name in ("str", "float", "int", "bool"):
            if name in str(annotation):
                return name + "[]"
        return "str[]"
    raise TypeError(f"field of type {type(value).__name__} cannot be a ROS parameter")


def _checked(param: str, kind: str, value: Any) -> Any:
    """``value`` as ``kind``, or ParameterError naming the parameter (ints pass as floats)."""
    if kind.endswith("[]"):
        if value is None:            # an empty YAML list arrives as an unset parameter
            return []
        if not isinstance(value, (list, tuple)):
            raise ParameterError(param, f"expected a list of {kind[:-2]}, got {type(value).__name__} {value!r}")
        return [_checked(param, kind[:-2], v) for v in value]
    ok = {"bool": lambda v: isinstance(v, bool),
          "int": lambda v: isinstance(v, int) and not isinstance(v, bool),
          "float": lambda v: isinstance(v, (int, float)) and not isinstance(v, bool),
          "str": lambda v: isinstance(v, str)}[kind]
    if not ok(value):
        raise ParameterError(param, f"expected {kind}, got {type(value).__name__} {value!r}")
    return float(value) if kind == "float" else value


def _field_default(f) -> Any:
    if f.default is not MISSING:
        return f.default
    if f.default_factory is not MISSING:  # type: ignore[misc]
        return f.default_factory()        # type: ignore[misc]
    raise TypeError(f"field {f.name} has no default: every node parameter needs one")


def declare_config(node: Node, cls: type, prefix: str = "", names: Mapping[str, str] | None = None,
                   defaults: Mapping[str, Any] | None = None):
    """Declare every field of dataclass ``cls`` on ``node`` and return the dataclass of their values.

    Parameters
    ----------
    node : rclpy.node.Node
    cls : type
        A dataclass whose fields all have defaults. A field that is itself a dataclass is
        declared field by field under ``prefix + name + "."``.
    prefix : str
        Prepended to every parameter name (``"state."`` gives ``state.dt``).
    names : mapping, optional
        Parameter names for some fields (``{"joy.axis_linear": "axis_linear.x"}``), keyed by
        the dotted field path below ``cls``: keeps names another package's YAML uses.
    defaults : mapping, optional
        Defaults that replace the dataclass's for some fields (same keys as ``names``).

    Raises
    ------
    ParameterError
        A value of the wrong type, or one the dataclass rejects.
    """
    names = dict(names or {})
    defaults = dict(defaults or {})
    values = {}
    for f in fields(cls):
        if not f.init:
            continue
        path = prefix + f.name
        default = defaults.get(f.name, _field_default(f))
        if is_dataclass(default):
            # A dataclass instance as the default: its values are the defaults of its fields.
            sub_names = {k[len(f.name) + 1:]: v for k, v in names.items() if k.startswith(f.name + ".")}
            sub_defaults = {g.name: getattr(default, g.name) for g in fields(default) if g.init}
            sub_defaults.update({k[len(f.name) + 1:]: v for k, v in defaults.items() if k.startswith(f.name + ".")})
            values[f.name] = declare_config(node, type(default), path + ".", sub_names, sub_defaults)
            continue
        param = names.get(f.name, path)
        kind = _kind(default, f.type)
        declared = list(default) if isinstance(default, (list, tuple)) else default
        # Typed by us, not by rclpy, so a wrong type gets a one-line reason naming the parameter.
        value = node.declare_parameter(param, declared, ParameterDescriptor(dynamic_typing=True)).value
        value = _checked(param, kind, value)
        values[f.name] = tuple(value) if isinstance(default, tuple) else value
    try:
        return cls(**values)
    except (ValueError, TypeError) as exc:
        raise ParameterError(_blamed(cls, prefix, str(exc)), str(exc)) from exc


def _blamed(cls: type, prefix: str, reason: str) -> str:
    """The parameter a dataclass's refusal names (its longest field name in the message), else the group."""
    for name in sorted((f.name for f in fields(cls)), key=len, reverse=True):
        if re.search(rf"(?<![\w.]){re.escape(name)}(?!\w)", reason):
            return prefix + name
    return prefix.rstrip(".") or cls.__name__


def unknown_parameters(node: Node) -> list[str]:
    """Parameters given to ``node`` (YAML, ``-p``) that it never declared: typos, or another node's."""
    # rclpy keeps the overrides it was started with here; undeclared ones it ignores silently.
    given = getattr(node, "_parameter_overrides", {})
    return sorted(n for n in given if n not in _BUILTIN_PARAMETERS and not node.has_parameter(n))


# ---------------------------------------------------------------- process
def refuse(name: str, reason: str) -> int:
    """Print the one-line refusal and return exit code 2."""
    print(f"{name}: refusing to start: {reason}", file=sys.stderr, flush=True)
    return 2


def run_node(make_node: Callable[[], Node], argv: list[str] | None = None,
             run: Callable[[Node], int] | None = None) -> int:
    """Init rclpy, build the node, spin it until Ctrl-C or shutdown, then tear down cleanly.

    ``make_node`` is a Node class with a ``NAME`` attribute (its default node name). ``run``, when
    given, replaces spinning (a node that plays a schedule and exits); it returns the exit code.

    Returns the process exit code: 2 for a node that refuses to start (discovery beyond loopback,
    an unreadable parameters file, a bad or unknown parameter), else 0, ``run``'s code, or the
    node's ``exit_code`` attribute when it shut the process down itself.
    """
    name = getattr(make_node, "NAME", getattr(make_node, "__name__", "node"))
    if os.environ.get("ROS_AUTOMATIC_DISCOVERY_RANGE") != "LOCALHOST":
        return refuse(name, "ROS_AUTOMATIC_DISCOVERY_RANGE must be LOCALHOST")
    try:
        rclpy.init(args=argv if argv is not None else sys.argv)
    except Exception as exc:  # noqa: BLE001 - rcl's error for an unparsable --params-file or argument
        return refuse(name, f"arguments: {str(exc).splitlines()[0]}")
    node = None
    code = 0
    try:
        try:
            node = make_node()
            unknown = unknown_parameters(node)
            if unknown:
                raise ParameterError(unknown[0], "unknown parameter" + (
                    f" (also unknown: {', '.join(unknown[1:])})" if len(unknown) > 1 else ""))
        except ParameterError as exc:
            return refuse(node.get_name() if node is not None else name, str(exc))
        except (ParameterException, ValueError) as exc:
            return refuse(node.get_name() if node is not None else name, str(exc).splitlines()[0])
        if run is not None:
            code = run(node)
        else:
            # A node whose callbacks sit in separate callback groups (the policy node: inference
            # apart from its watchdog) says how many may run at once.
            threads = int(getattr(node, "executor_threads", 1))
            executor = MultiThreadedExecutor(num_threads=threads) if threads > 1 else SingleThreadedExecutor()
            executor.add_node(node)
            executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except RuntimeError:
        # rclpy's SIGINT handler shuts the context down at once, and a callback already running
        # then fails on its next publish with "publisher's context is invalid" (rcl's RCLError,
        # a RuntimeError): that is the shutdown asked for, not a crash. With the context still
        # up, the error is real.
        if rclpy.ok():
            raise
    finally:
        if node is not None:
            # A node may end the process itself (rclpy.shutdown() in a callback) with a verdict.
            code = int(getattr(node, "exit_code", code))
            node.destroy_node()
        if rclpy.ok():
            rclpy.shutdown()
    return code


FRAME_ERROR_PERIOD_S = 2.0   # the wrong-frame error of one input is logged at most this often


def in_frame(node: Node, what: str, frame: str, expected: str) -> bool:
    """Whether a message's header frame is ``expected`` (or unset); logs an error if not.

    A pose, path or track list in another frame would be read as if it were in ``expected``
    and steer the robot by wrong coordinates, so the caller ignores such a message; an empty
    frame is accepted, as some recorders drop it. The error is throttled per ``what`` (rclpy's
    own throttle is per call site, and this is one site for every input): a one-off latched
    path rejected just after a pose is still logged.
    """
    if not frame or frame == expected:
        return True
    last = getattr(node, "_frame_error_times", None)
    if last is None:
        last = node._frame_error_times = {}
    now = time.monotonic()
    if now - last.get(what, -math.inf) >= FRAME_ERROR_PERIOD_S:
        last[what] = now
        node.get_logger().error(f"{what} in frame '{frame}', expected '{expected}': ignored")
    return False


def node_now(node: Node) -> float:
    """The node clock in seconds (sim time with ``use_sim_time``)."""
    return node.get_clock().now().nanoseconds * 1e-9

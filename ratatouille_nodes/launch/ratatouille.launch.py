"""``ros2 launch ratatouille_nodes ratatouille.launch.py stack:=STACK_FILE``: a stack on a Jazzy install.

Installed by the ``ratatouille_nodes`` package (``share/ratatouille_nodes/launch``). It reads the
same stack files as the project's own launcher (``ratatouille launch``,
:func:`ratatouille.stack.launch.load_stack`) and starts one ``launch_ros`` Node per stack node:
the package's executable of the node's module (``ratatouille_nodes.state`` -> ``state``), under
the stack's name and namespace, with its parameters file (relative paths from the repository
root, where the ``ratatouille`` library is pip-installed from) and the stack's ``use_sim_time``
and ``set:`` overrides. A node that exits ends the launch, as with ``ratatouille launch``::

    ros2 launch ratatouille_nodes ratatouille.launch.py stack:=params/robot/jackal_j100/stack.yaml

Every node refuses to start unless ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST (set below).
"""

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, OpaqueFunction, SetEnvironmentVariable, Shutdown
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node

PACKAGE = "ratatouille_nodes"


def stack_nodes(context):
    """One Node per node of the stack file named by the ``stack`` argument."""
    from ratatouille.stack.launch import load_stack, resolve

    stack = load_stack(LaunchConfiguration("stack").perform(context))
    nodes = []
    for spec in stack.nodes:
        package, _, executable = spec.module.rpartition(".")
        if package != PACKAGE:
            raise ValueError(f"stack node {spec.name!r}: module {spec.module!r} is not a {PACKAGE} node")
        parameters = [str(resolve(spec.params))] if spec.params else []
        parameters.append({"use_sim_time": spec.use_sim_time, **spec.set})
        nodes.append(Node(
            package=PACKAGE, executable=executable, name=spec.name, namespace=spec.namespace or "",
            parameters=parameters, output="screen", emulate_tty=True,
            on_exit=Shutdown(reason=f"{spec.name} exited"),     # one node ending ends the stack
        ))
    return nodes


def generate_launch_description():
    from ratatouille import REPO_ROOT

    return LaunchDescription([
        SetEnvironmentVariable("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST"),
        DeclareLaunchArgument("stack", default_value=str(REPO_ROOT / "params/stacks/sim_policy.yaml"),
                              description="stack file (relative paths from the repository root)"),
        OpaqueFunction(function=stack_nodes),
    ])

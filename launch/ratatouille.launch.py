"""Standard ROS 2 launch file for users with a full Jazzy install (``ros2 launch``).

It reads the same stack files as ``ratatouille launch`` so both start the same
nodes with the same parameters:

    ros2 launch launch/ratatouille.launch.py stack:=params/stacks/sim_policy.yaml

PyPI has no ``launch``/``launch_ros``, so this file is not exercised by the test
suite; ``ratatouille launch`` (tested) is the supported way without a full install.
Set ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST and a ROS_DOMAIN_ID before launching.
"""

import os
import sys

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, OpaqueFunction, SetEnvironmentVariable, Shutdown
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "src"))


def _nodes(context):
    from ratatouille.stack.launch import load_stack, resolve

    stack = load_stack(LaunchConfiguration("stack").perform(context))
    actions = []
    for spec in stack.nodes:
        params = [str(resolve(spec.params))] if spec.params else []
        params.append({"use_sim_time": spec.use_sim_time, **spec.set})
        actions.append(Node(
            executable=sys.executable, arguments=["-m", spec.module], name=spec.name,
            parameters=params, output="screen", emulate_tty=True,
            # a node that exits stops the launch, as with `ratatouille launch`
            on_exit=Shutdown(reason=f"{spec.name} exited"),
        ))
    return actions


def generate_launch_description():
    return LaunchDescription([
        SetEnvironmentVariable("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST"),
        DeclareLaunchArgument("stack", default_value=os.path.join(ROOT, "params/stacks/sim_policy.yaml")),
        OpaqueFunction(function=_nodes),
    ])

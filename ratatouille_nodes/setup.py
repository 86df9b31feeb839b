"""ament_python build of the ``ratatouille_nodes`` ROS 2 package (``colcon build``, ``ros2 run``).

This directory is both the ROS package (package.xml, resource marker, this script) and the
Python package ``ratatouille_nodes`` (``package_dir`` maps it onto itself), so the nodes keep
running as ``python -m ratatouille_nodes.NODE`` from the repository too. One console entry point
per node, installed where ``ros2 run ratatouille_nodes NODE`` looks (``lib/ratatouille_nodes``,
setup.cfg); the launch file goes to ``share/ratatouille_nodes/launch``. The nodes import the
ROS-free library ``ratatouille``, which is pip-installed from the repository root (docs/ros.md).
"""

from setuptools import setup
from setuptools.command.build_py import build_py

PACKAGE = "ratatouille_nodes"
#: Every node module (each has ``main()``); ``ros2 run ratatouille_nodes NAME``.
NODES = ("state", "policy", "tracker", "detector", "override_mux", "fake_jackal", "mpc", "sim_bridge",
         "recorder", "bag_player", "markers")


class BuildPy(build_py):
    """The package's modules, less this build script (the package directory is its own source)."""

    def find_package_modules(self, package, package_dir):
        return [m for m in super().find_package_modules(package, package_dir) if m[1] != "setup"]


setup(
    name=PACKAGE,
    version="0.1.0",
    packages=[PACKAGE],
    package_dir={PACKAGE: "."},
    data_files=[
        ("share/ament_index/resource_index/packages", [f"resource/{PACKAGE}"]),
        (f"share/{PACKAGE}", ["package.xml"]),
        (f"share/{PACKAGE}/launch", ["launch/ratatouille.launch.py"]),
    ],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="Ratatouille maintainers",
    maintainer_email="maintainers@ratatouille.invalid",
    description="The Ratatouille social-navigation stack's ROS 2 nodes",
    license="Apache-2.0",
    entry_points={"console_scripts": [f"{node} = {PACKAGE}.{node}:main" for node in NODES]},
    cmdclass={"build_py": BuildPy},
)

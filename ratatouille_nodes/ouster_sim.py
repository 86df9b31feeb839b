"""A simulated Ouster OS0-128 for the sim bridge: synthetic destaggered images + metadata.

Publishes what ouster-ros would: `/ouster/metadata` (std_msgs/String JSON, latched) once, and per
frame `/ouster/reflec_image` and `/ouster/range_image` (sensor_msgs/Image mono16, one stamp,
frame `os_sensor`, SensorDataQoS), rendered from the simulator's world state by
:mod:`ratatouille.perception.render` (people as bodies, a room and clutter fixed per episode).
"""

from __future__ import annotations

import numpy as np
from sensor_msgs.msg import Image
from std_msgs.msg import String

from ratatouille.core import topics
from ratatouille.perception.ouster import synthetic_os0_128
from ratatouille.perception.render import Renderer, SensorModel, world_scene_for

from .common import LATCHED_QOS, SENSOR_QOS


class SimOuster:
    """Renders and publishes frames of ``world`` for ``node``.

    Parameters
    ----------
    node : rclpy Node
    world : ratatouille.sim.world.World
    width : int
        Columns (lidar_mode ``{width}x10``).
    sensor_height : float
        Sensor above the ground (m).
    env_seed : int
        Seed of the room, the clutter, the people's looks and the noise.
    frame_id : str
    """

    def __init__(self, node, world, width: int, sensor_height: float, env_seed: int, frame_id: str):
        self.meta = synthetic_os0_128(int(width))
        self.renderer = Renderer(self.meta, SensorModel(sensor_height=float(sensor_height)))
        self.scene_of = world_scene_for(world, int(env_seed), self.renderer.ground_z)
        self.rng = np.random.default_rng(int(env_seed) + 1)
        self.frame_id = frame_id
        self.meta_pub = node.create_publisher(String, topics.OUSTER_METADATA, LATCHED_QOS)
        self.reflec_pub = node.create_publisher(Image, topics.REFLEC_IMAGE, SENSOR_QOS)
        self.range_pub = node.create_publisher(Image, topics.RANGE_IMAGE, SENSOR_QOS)
        self.meta_pub.publish(String(data=self.meta.to_json()))

    def _image(self, arr: np.ndarray, stamp) -> Image:
        msg = Image()
        msg.header.stamp = stamp
        msg.header.frame_id = self.frame_id
        msg.height, msg.width = arr.shape
        msg.encoding = "mono16"
        msg.is_bigendian = 0
        msg.step = 2 * arr.shape[1]
        msg.data = arr.astype("<u2").tobytes()
        return msg

    def publish(self, stamp, sensor_pose: np.ndarray, human_pos: np.ndarray, human_vel: np.ndarray,
                t: float) -> None:
        """Render the world from ``sensor_pose`` (world x, y, yaw) and publish both images."""
        frame = self.renderer.render(self.scene_of.scene(sensor_pose, human_pos, human_vel, t), self.rng)
        self.reflec_pub.publish(self._image(frame.reflec, stamp))
        self.range_pub.publish(self._image(frame.range, stamp))

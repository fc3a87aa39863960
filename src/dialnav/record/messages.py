"""Conversions between dialnav's value types and ROS 2 messages (rosbags' typed classes).

Frames follow REP 105: ``map`` → ``odom`` → ``base_link``; the LiDAR sits at ``base_link``'s
origin, so scans are stamped in ``base_link``. Ground truth, when recorded, is in ``world``.
"""

from __future__ import annotations

import math
from functools import cache
from typing import Any

import numpy as np

from dialnav._optional import require
from dialnav.types import LaserScan, OccupancyGrid, Pose2D, Twist

__all__ = [
    "from_laser_scan",
    "from_occupancy_grid",
    "from_pose",
    "laser_scan",
    "occupancy_grid",
    "odometry",
    "pose_stamped",
    "seconds",
    "stamp_ns",
    "tf_message",
    "typestore",
]

MAP, ODOM, BASE = "map", "odom", "base_link"


@cache
def typestore() -> Any:
    """The ROS 2 Humble message types."""
    typesys = require("rosbags.typesys", "ros")
    return typesys.get_typestore(typesys.Stores.ROS2_HUMBLE)


def _t(name: str) -> Any:
    return typestore().types[name]


def stamp_ns(stamp: float) -> int:
    """Seconds (simulated) as integer nanoseconds."""
    return round(stamp * 1e9)


def _header(stamp: float, frame: str) -> Any:
    ns = stamp_ns(stamp)
    time = _t("builtin_interfaces/msg/Time")(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)
    return _t("std_msgs/msg/Header")(stamp=time, frame_id=frame)


def seconds(header: Any) -> float:
    """A message header's stamp in seconds."""
    return float(header.stamp.sec) + float(header.stamp.nanosec) * 1e-9


def _pose_msg(pose: Pose2D) -> Any:
    point = _t("geometry_msgs/msg/Point")(x=pose.x, y=pose.y, z=0.0)
    q = _t("geometry_msgs/msg/Quaternion")(
        x=0.0, y=0.0, z=math.sin(pose.yaw / 2.0), w=math.cos(pose.yaw / 2.0)
    )
    return _t("geometry_msgs/msg/Pose")(position=point, orientation=q)


def from_pose(msg: Any) -> Pose2D:
    """A ``geometry_msgs/Pose`` (or ``Transform``) as a planar pose."""
    position = msg.position if hasattr(msg, "position") else msg.translation
    q = msg.orientation if hasattr(msg, "orientation") else msg.rotation
    yaw = math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))
    return Pose2D(float(position.x), float(position.y), yaw)


def laser_scan(scan: LaserScan) -> Any:
    """``sensor_msgs/LaserScan`` in ``base_link``; nan and inf are kept, as drivers send them."""
    n = scan.ranges.shape[0]
    return _t("sensor_msgs/msg/LaserScan")(
        header=_header(scan.stamp, BASE),
        angle_min=scan.angle_min,
        angle_max=scan.angle_max,
        angle_increment=scan.angle_increment,
        time_increment=0.0,
        scan_time=0.0,
        range_min=scan.range_min,
        range_max=scan.range_max,
        ranges=np.asarray(scan.ranges, dtype=np.float32),
        intensities=np.zeros(n, dtype=np.float32),
    )


def from_laser_scan(msg: Any) -> LaserScan:
    """The message as a :class:`~dialnav.types.LaserScan` (ranges widened to float64)."""
    return LaserScan(
        stamp=seconds(msg.header),
        angle_min=float(msg.angle_min),
        angle_max=float(msg.angle_max),
        angle_increment=float(msg.angle_increment),
        range_min=float(msg.range_min),
        range_max=float(msg.range_max),
        ranges=np.asarray(msg.ranges, dtype=np.float64),
    )


def odometry(stamp: float, pose: Pose2D, twist: Twist, frame: str = ODOM) -> Any:
    """``nav_msgs/Odometry``: ``pose`` in ``frame``, ``twist`` in ``base_link``."""
    vector = _t("geometry_msgs/msg/Vector3")
    twist_msg = _t("geometry_msgs/msg/Twist")(
        linear=vector(x=twist.linear, y=0.0, z=0.0), angular=vector(x=0.0, y=0.0, z=twist.angular)
    )
    return _t("nav_msgs/msg/Odometry")(
        header=_header(stamp, frame),
        child_frame_id=BASE,
        pose=_t("geometry_msgs/msg/PoseWithCovariance")(
            pose=_pose_msg(pose), covariance=np.zeros(36, dtype=np.float64)
        ),
        twist=_t("geometry_msgs/msg/TwistWithCovariance")(
            twist=twist_msg, covariance=np.zeros(36, dtype=np.float64)
        ),
    )


def tf_message(stamp: float, transforms: list[tuple[str, str, Pose2D]]) -> Any:
    """``tf2_msgs/TFMessage`` holding ``(parent, child, pose of child in parent)`` triples."""
    vector, quat = _t("geometry_msgs/msg/Vector3"), _t("geometry_msgs/msg/Quaternion")
    out = []
    for parent, child, pose in transforms:
        transform = _t("geometry_msgs/msg/Transform")(
            translation=vector(x=pose.x, y=pose.y, z=0.0),
            rotation=quat(x=0.0, y=0.0, z=math.sin(pose.yaw / 2), w=math.cos(pose.yaw / 2)),
        )
        out.append(
            _t("geometry_msgs/msg/TransformStamped")(
                header=_header(stamp, parent), child_frame_id=child, transform=transform
            )
        )
    return _t("tf2_msgs/msg/TFMessage")(transforms=out)


def occupancy_grid(grid: OccupancyGrid) -> Any:
    """``nav_msgs/OccupancyGrid`` in ``map``; row-major from the bottom row, as ROS stores it."""
    info = _t("nav_msgs/msg/MapMetaData")(
        map_load_time=_header(grid.stamp, MAP).stamp,
        resolution=grid.resolution,
        width=grid.width,
        height=grid.height,
        origin=_pose_msg(grid.origin),
    )
    data = np.ascontiguousarray(grid.data, dtype=np.int8).ravel()
    return _t("nav_msgs/msg/OccupancyGrid")(header=_header(grid.stamp, MAP), info=info, data=data)


def from_occupancy_grid(msg: Any) -> OccupancyGrid:
    """The message as an :class:`~dialnav.types.OccupancyGrid`."""
    h, w = int(msg.info.height), int(msg.info.width)
    data = np.asarray(msg.data, dtype=np.int8).reshape(h, w).copy()
    return OccupancyGrid(
        data,
        float(np.format_float_positional(np.float32(msg.info.resolution))),  # float32 on the wire
        from_pose(msg.info.origin),
        seconds(msg.header),
    )


def pose_stamped(stamp: float, pose: Pose2D, frame: str = MAP) -> Any:
    """``geometry_msgs/PoseStamped`` (a navigation goal)."""
    return _t("geometry_msgs/msg/PoseStamped")(header=_header(stamp, frame), pose=_pose_msg(pose))

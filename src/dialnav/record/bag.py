"""Write a run as a ROS 2 bag (rosbags, sqlite3 storage) and read it back for replay.

A bag is built in a hidden temporary folder beside its destination and renamed into place only
when it is closed, so an interrupted run never leaves a bag that looks complete.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path
from types import TracebackType
from typing import Any

from dialnav._optional import require
from dialnav.errors import DataError
from dialnav.record import messages as m
from dialnav.types import LaserScan, OccupancyGrid, Pose2D, Twist

__all__ = ["TOPICS", "BagWriter", "Recording", "StampedPose", "Transform", "read_bag"]

TOPICS = {
    "/scan": "sensor_msgs/msg/LaserScan",
    "/odom": "nav_msgs/msg/Odometry",
    "/tf": "tf2_msgs/msg/TFMessage",
    "/map": "nav_msgs/msg/OccupancyGrid",
    "/goal_pose": "geometry_msgs/msg/PoseStamped",
    "/ground_truth": "nav_msgs/msg/Odometry",
}


@dataclass(frozen=True, slots=True)
class StampedPose:
    """A pose at a time (seconds); ``twist`` where the message carries one."""

    stamp: float
    pose: Pose2D
    twist: Twist | None = None


@dataclass(frozen=True, slots=True)
class Transform:
    """One ``/tf`` entry: ``pose`` of ``child`` in ``parent`` at ``stamp``."""

    stamp: float
    parent: str
    child: str
    pose: Pose2D


@dataclass(frozen=True, slots=True)
class Recording:
    """A bag read back, each topic in time order."""

    scans: tuple[LaserScan, ...]
    odometry: tuple[StampedPose, ...]
    transforms: tuple[Transform, ...]
    maps: tuple[OccupancyGrid, ...]
    goals: tuple[StampedPose, ...]
    ground_truth: tuple[StampedPose, ...]


class BagWriter:
    """Writes one run's topics; use as a context manager (or call :meth:`open`/:meth:`close`).

    Nothing touches the disk before :meth:`open`. On an exception inside the ``with`` block the
    partial bag is deleted and ``path`` is left untouched.
    """

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = Path(path)
        self._tmp: Path | None = None
        self._writer: Any = None
        self._connections: dict[str, Any] = {}

    def open(self) -> BagWriter:
        """Start the bag in a temporary folder beside ``path``."""
        if self.path.exists():
            raise DataError(f"bag {self.path} exists already; expected a new path")
        rosbag2 = require("rosbags.rosbag2", "ros")
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._tmp = Path(
            tempfile.mkdtemp(prefix=f".{self.path.name}.partial-", dir=self.path.parent)
        )
        self._writer = rosbag2.Writer(self._tmp / self.path.name, version=9)
        self._writer.open()
        store = m.typestore()
        for topic, msgtype in TOPICS.items():
            self._connections[topic] = self._writer.add_connection(topic, msgtype, typestore=store)
        return self

    def _write(self, topic: str, stamp: float, msg: Any) -> None:
        if self._writer is None:
            raise DataError(f"bag {self.path} is not open; call open() or use it in a with block")
        data = m.typestore().serialize_cdr(msg, TOPICS[topic])
        self._writer.write(self._connections[topic], m.stamp_ns(stamp), data)

    def scan(self, scan: LaserScan) -> None:
        """``/scan``."""
        self._write("/scan", scan.stamp, m.laser_scan(scan))

    def odometry(self, stamp: float, pose: Pose2D, twist: Twist) -> None:
        """``/odom``: the wheel-odometry pose in ``odom`` and the velocity."""
        self._write("/odom", stamp, m.odometry(stamp, pose, twist))

    def transforms(self, stamp: float, map_to_odom: Pose2D, odom_to_base: Pose2D) -> None:
        """``/tf``: ``map → odom`` (what SLAM corrects) and ``odom → base_link``."""
        msg = m.tf_message(stamp, [(m.MAP, m.ODOM, map_to_odom), (m.ODOM, m.BASE, odom_to_base)])
        self._write("/tf", stamp, msg)

    def map(self, grid: OccupancyGrid) -> None:
        """``/map``, stamped with the grid's own stamp."""
        self._write("/map", grid.stamp, m.occupancy_grid(grid))

    def goal(self, stamp: float, pose: Pose2D) -> None:
        """``/goal_pose`` in ``map``."""
        self._write("/goal_pose", stamp, m.pose_stamped(stamp, pose))

    def ground_truth(self, stamp: float, pose: Pose2D, twist: Twist) -> None:
        """``/ground_truth``: the simulator's true pose, in ``world``."""
        self._write("/ground_truth", stamp, m.odometry(stamp, pose, twist, frame="world"))

    def close(self) -> Path:
        """Finish the bag and move it to ``path``; returns ``path``."""
        if self._writer is None or self._tmp is None:
            raise DataError(f"bag {self.path} is not open")
        self._writer.close()
        os.replace(self._tmp / self.path.name, self.path)
        shutil.rmtree(self._tmp, ignore_errors=True)
        self._writer = self._tmp = None
        return self.path

    def abort(self) -> None:
        """Drop the partial bag (``path`` stays as it was)."""
        if self._tmp is not None:
            shutil.rmtree(self._tmp, ignore_errors=True)
        self._writer = self._tmp = None

    def __enter__(self) -> BagWriter:
        return self.open()

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        if exc_type is None:
            self.close()
        else:
            self.abort()


def read_bag(path: str | os.PathLike[str]) -> Recording:
    """Read a bag written by :class:`BagWriter` (or any bag with these topics) for replay."""
    rosbag2 = require("rosbags.rosbag2", "ros")
    path = Path(path)
    if not (path / "metadata.yaml").is_file():
        raise DataError(f"{path} is not a complete ROS 2 bag (no metadata.yaml)")
    store = m.typestore()
    out: dict[str, list[Any]] = {topic: [] for topic in TOPICS}
    try:
        with rosbag2.Reader(path) as reader:
            wanted = [c for c in reader.connections if c.topic in TOPICS]
            for conn, _, raw in reader.messages(connections=wanted):
                out[conn.topic].append(store.deserialize_cdr(raw, conn.msgtype))
    except Exception as err:  # rosbags raises its own hierarchy and sqlite errors
        raise DataError(f"cannot read bag {path}: {err}") from err

    def poses(msgs: list[Any]) -> tuple[StampedPose, ...]:
        return tuple(
            StampedPose(
                m.seconds(x.header),
                m.from_pose(x.pose.pose),
                Twist(float(x.twist.twist.linear.x), float(x.twist.twist.angular.z)),
            )
            for x in msgs
        )

    return Recording(
        scans=tuple(m.from_laser_scan(x) for x in out["/scan"]),
        odometry=poses(out["/odom"]),
        transforms=tuple(
            Transform(
                m.seconds(t.header), t.header.frame_id, t.child_frame_id, m.from_pose(t.transform)
            )
            for x in out["/tf"]
            for t in x.transforms
        ),
        maps=tuple(m.from_occupancy_grid(x) for x in out["/map"]),
        goals=tuple(
            StampedPose(m.seconds(x.header), m.from_pose(x.pose)) for x in out["/goal_pose"]
        ),
        ground_truth=poses(out["/ground_truth"]),
    )

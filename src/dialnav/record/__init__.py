"""Runs as ROS 2 bags (``rosbags``, the ``ros`` extra): write while driving, read back to replay.

The front door::

    from dialnav.record import BagWriter, RunRecorder, read_bag
    with BagWriter("runs/drive1") as bag:          # atomic: appears only when closed
        rec = RunRecorder(bag)
        rec.sweep(scan, sim.odometry(), sim.velocity, slam, sim.true_pose)
    run = read_bag("runs/drive1")                    # Recording: scans, odometry, tf, maps, ...
"""

from dialnav.record.bag import TOPICS, BagWriter, Recording, StampedPose, Transform, read_bag
from dialnav.record.recorder import RunRecorder

__all__ = [
    "TOPICS",
    "BagWriter",
    "Recording",
    "RunRecorder",
    "StampedPose",
    "Transform",
    "read_bag",
]

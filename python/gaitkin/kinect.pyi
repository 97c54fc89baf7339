# Type stubs of gaitkin.kinect (Kinect v2 recordings; docs/kinect.md). mm, camera frame unless
# frame="gait".
import os
from typing import Any, Union

from . import Trial

PathLike = Union[str, "os.PathLike[str]"]

joint_names: list[str]

def read_skeleton(path: PathLike) -> dict[str, Any]:
    """time (s), positions (frames, 25, 3; mm), pixels (frames, 25, 2), state (0, 1, 2)."""
def skeleton_angles(
    path: PathLike, walking: str = "toward", min_state: str = "inferred"
) -> dict[str, Any]:
    """The thesis's chapter-2 angles (deg) as `gaitkin angles --kinect-skeleton`."""
def track(
    recording: PathLike,
    markers: str = "",
    intrinsics: PathLike = "kinect-v2",
    method: str = "gaitkin",
    frame: str = "camera",
    undistortion: str = "exact",
    sacrum: str = "behind-above",
    walking: str = "toward",
) -> tuple[Trial, dict[str, int]]:
    """IR marker tracking of a recording folder as `gaitkin kinect`: (trial, frames seen)."""

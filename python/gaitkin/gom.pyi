# Type stubs of gaitkin.gom (global optimisation over chain models; docs/gom.md). Coordinates
# in mm and radians, origins in mm.
import os
from typing import Any, Callable, Optional, Union

import numpy as np
import numpy.typing as npt

from . import Trial

PathLike = Union[str, "os.PathLike[str]"]

class Model:
    """A kinematic chain: segments, joints, markers (mm)."""
    @property
    def segment_names(self) -> list[str]: ...
    @property
    def coordinate_names(self) -> list[str]: ...
    @property
    def marker_names(self) -> list[str]: ...
    @property
    def dof_count(self) -> int: ...
    def write(self, path: PathLike) -> None: ...

class PluginGaitModel:
    """The Plug-in-Gait lower body as a chain, calibrated on a static trial."""
    @property
    def model(self) -> Model: ...
    @property
    def static_frames_used(self) -> int: ...
    @property
    def marker_spread_mm(self) -> npt.NDArray[np.float64]: ...

def read_model(path: PathLike) -> Model: ...
def lower_body_model(knee: str = "hinge", ankle: str = "universal") -> Model: ...
def plugin_gait_model(
    static: Trial,
    subject: Any = None,
    knee: str = "ball",
    ankle: str = "universal",
    heel: bool = True,
    prefix: str = "",
) -> PluginGaitModel: ...
def solve(
    model: Union[Model, PluginGaitModel],
    trial: Trial,
    method: str = "analytic",
    threads: int = 1,
    chunk_frames: int = 100,
    max_iterations: int = 50,
    initial: Optional[npt.ArrayLike] = None,
    progress: Optional[Callable[[int, int], None]] = None,
) -> dict[str, Any]:
    """Solves every frame ('analytic', 'ceres' or 'segment'): coordinates (frames, dofs),
    origins (frames, segments, 3), rotations (frames, segments, 3, 3), cost, rms_mm,
    iterations, markers_used, status, marker_residuals_mm; 'plugin_gait' for a
    PluginGaitModel. Releases the GIL; Ctrl-C raises KeyboardInterrupt."""

# Type stubs of the gaitkin package (the extension module gaitkin._gaitkin). Units: mm for
# positions and joint centres, degrees for Plug-in-Gait's output angles, radians for rotations.
import os
from types import MappingProxyType
from typing import Any, Callable, Mapping, Optional, Sequence, Tuple, Union

from . import gom as gom
from . import kinect as kinect

import numpy as np
import numpy.typing as npt

__version__: str

ArrayLike = npt.ArrayLike
PathLike = Union[str, "os.PathLike[str]"]
Subject = Union[PathLike, Mapping[str, float], None]

class FormatError(ValueError):
    """A file's content is not what its format allows (names the file and the offset)."""

class Trial:
    """A trial: points over frames, events, analog data and the file's parameters."""
    def __init__(
        self,
        labels: Optional[Sequence[str]] = None,
        positions: Optional[ArrayLike] = None,
        rate: Optional[float] = None,
        first_frame: int = 1,
    ) -> None:
        """Trial(): empty; Trial(labels, positions, rate): markers from a (frames, points, 3)
        array in mm (copied), NaN for gaps."""
    def copy(self) -> "Trial": ...
    @property
    def labels(self) -> list[str]: ...
    @property
    def kinds(self) -> list[str]: ...
    rate: float
    first_frame: int
    @property
    def frame_count(self) -> int: ...
    @property
    def point_count(self) -> int: ...
    @property
    def positions(self) -> npt.NDArray[np.float64]:
        """(frames, points, 3) view of the positions in mm, NaN for gaps. Writing through it
        changes the trial; the view keeps the trial alive."""
    def marker(self, name: str) -> npt.NDArray[np.float64]:
        """(frames, 3) view of one point, by label (with or without a subject prefix)."""
    def add_point(self, label: str, kind: str = "marker") -> int:
        """Adds a point (NaN everywhere); BufferError while numpy views of the trial exist."""
    @property
    def events(self) -> list[dict[str, Any]]: ...
    @property
    def analog(self) -> dict[str, Any]:
        """rate, labels, units, and samples as a (samples, channels) view."""
    @property
    def parameters(self) -> MappingProxyType[str, MappingProxyType[str, Any]]: ...

def read_trial(path: PathLike) -> Trial:
    """Reads a .c3d, .trc or .csv trial (FileNotFoundError, FormatError)."""
def write_trial(trial: Trial, path: PathLike) -> None:
    """Writes a .c3d, .trc or .csv trial, by the extension."""
def read_subject(path: PathLike) -> dict[str, float]:
    """A subject's measurements from a .vsk, gaitkin JSON or C3D file."""
def subject_from_trial(trial: Trial) -> dict[str, float]:
    """The measurements of a C3D's PROCESSING group."""
def static_calibration(static: Trial, subject: Subject = None, prefix: str = "") -> dict[str, Any]:
    """StaticPlantFlex and StaticRotOff per side (radians), frames used, pelvis travel (mm)."""
def plugin_gait(
    trial: Trial,
    subject: Subject = None,
    static: Optional[Trial] = None,
    body: str = "lower",
    segments: bool = False,
    static_foot: bool = False,
    prefix: str = "",
    kinetics: bool = False,
    plate_feet: Optional[Sequence[str]] = None,
    grf_window: str = "nexus",
) -> dict[str, Any]:
    """Plug-in-Gait (Vicon Nexus 2.6.1): Vicon's output names ('LKneeAngles' in deg, 'LHJC' in
    mm, 'CentreOfMass' with body='full') to (frames, 3) arrays, plus 'frame' and 'time'; with
    segments=True, 'segments': {'PEL': {'rotation', 'origin', 'size'}, ...}; with kinetics=True
    (force plates) the kinetics ('LKneeMoment' N.mm/kg, ...), 'contacts', 'body_mass_kg'."""
def euler_angles(R: ArrayLike, seq: str = "YXZ") -> npt.NDArray[np.float64]:
    """Intrinsic Euler angles (radians), shape (..., 3), of rotations of shape (..., 3, 3)."""
def rotation_from_euler(angles: ArrayLike, seq: str = "YXZ") -> npt.NDArray[np.float64]:
    """Rotations (..., 3, 3) of intrinsic Euler angles (radians) of shape (..., 3)."""
def pearson(reference: ArrayLike, test: ArrayLike, confidence: float = 0.95) -> dict[str, float]: ...
def ccc(reference: ArrayLike, test: ArrayLike, confidence: float = 0.95) -> dict[str, float]: ...
def icc(
    reference: ArrayLike, test: ArrayLike, kind: str = "agreement", confidence: float = 0.95
) -> dict[str, float]: ...
def rmse(reference: ArrayLike, test: ArrayLike) -> float: ...
def bland_altman(reference: ArrayLike, test: ArrayLike, confidence: float = 0.95) -> dict[str, float]: ...
def butter(
    N: int, Wn: float, btype: str = "low", output: str = "ba", fs: Optional[float] = None
) -> Union[Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]], npt.NDArray[np.float64]]:
    """A Butterworth filter as scipy.signal.butter ('low' or 'high'; output 'ba' or 'sos')."""
def filtfilt(
    b: ArrayLike, a: ArrayLike, x: ArrayLike, axis: int = -1, padlen: Optional[int] = None
) -> npt.NDArray[np.float64]: ...
def sosfiltfilt(
    sos: ArrayLike, x: ArrayLike, axis: int = -1, padlen: Optional[int] = None
) -> npt.NDArray[np.float64]: ...
def gait_events(trial: Trial, source: str = "stored") -> list[dict[str, Any]]:
    """Gait events ('stored' in the trial, or detected from 'markers'): side, type, frame, source."""
def gait_cycles(events: Sequence[Mapping[str, Any]], side: str) -> list[dict[str, Any]]:
    """One side's cycles (foot strike to foot strike) with their foot-off frames."""
def normalise_to_cycle(
    y: ArrayLike, first_frame: float, cycle: Mapping[str, Any], points: int = 101
) -> npt.NDArray[np.float64]:
    """A per-frame signal on `points` evenly spaced points of a cycle (0-100 %)."""
def fill_gaps(
    trial: Trial,
    max_gap: int = 10,
    context: int = 10,
    boundary: str = "not-a-knot",
    inplace: bool = False,
) -> Tuple[Optional[Trial], list[dict[str, Any]]]:
    """Cubic-spline fill of marker gaps up to max_gap frames (never at the ends): (filled copy,
    or None with inplace=True; per marker {label, gaps: [{first, length, outcome, filled}]})."""
def rigid_fill(
    trial: Trial,
    target: str,
    donors: Sequence[str],
    max_gap: Optional[int] = None,
    inplace: bool = False,
) -> Tuple[Optional[Trial], dict[str, Any]]:
    """Rigid-body fill of `target` from three or more donor markers of its segment."""
def resample(
    t: ArrayLike, y: ArrayLike, times: ArrayLike, boundary: str = "not-a-knot"
) -> npt.NDArray[np.float64]:
    """Cubic spline through (t, y) at `times` ('not-a-knot' as scipy, or 'natural'); NaN in a gap."""
def spatiotemporal(
    trial: Trial, events: Optional[Sequence[Mapping[str, Any]]] = None
) -> dict[str, Any]:
    """Per side ('Left', 'Right'): cycles, mean, foot_marker; stride/step lengths (mm), times (s),
    cadence (steps/min), speed (mm/s), stance/swing/double support (%); and 'progression'."""
def compare_tables(
    reference: Union[PathLike, Mapping[str, ArrayLike]],
    test: Union[PathLike, Mapping[str, ArrayLike]],
    columns: Optional[Sequence[str]] = None,
    resample: int = 0,
    offset: float = 0.0,
    confidence: float = 0.95,
) -> list[dict[str, Any]]:
    """Column-by-column agreement as `gaitkin agree`: per column n, pearson, ccc,
    icc_agreement, icc_consistency ({value, lo, hi}), rmse, bland_altman, and the paired series."""

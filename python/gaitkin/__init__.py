"""gaitkin: clinical gait analysis on the same C++ headers as the gaitkin library.

Plug-in-Gait (Vicon Nexus 2.6.1) kinematics, trials (C3D, TRC, CSV), rotations, Butterworth
filters, gap filling, spline resampling, events, cycles and spatiotemporal parameters,
agreement statistics, global optimisation (gaitkin.gom) and Kinect v2 recordings
(gaitkin.kinect), numpy in and out. Units: positions and joint centres in mm,
output angles in degrees (as Vicon writes them), rotation angles in radians (as scipy).

Errors: ValueError for bad shapes, values or options (with the C++ library's message);
FileNotFoundError / OSError for files; gaitkin.FormatError (a ValueError) for malformed files;
BufferError for a change that would move data numpy arrays still view. docs/python.md.
"""

import sys as _sys

from . import _gaitkin
from ._gaitkin import (  # noqa: F401
    FormatError,
    Trial,
    __version__,
    bland_altman,
    butter,
    ccc,
    compare_tables,
    euler_angles,
    fill_gaps,
    filtfilt,
    gait_cycles,
    gait_events,
    icc,
    normalise_to_cycle,
    pearson,
    plugin_gait,
    read_subject,
    read_trial,
    resample,
    rigid_fill,
    rmse,
    rotation_from_euler,
    sosfiltfilt,
    spatiotemporal,
    static_calibration,
    subject_from_trial,
    write_trial,
)

__all__ = [
    "FormatError",
    "Trial",
    "__version__",
    "bland_altman",
    "butter",
    "ccc",
    "compare_tables",
    "euler_angles",
    "fill_gaps",
    "filtfilt",
    "gait_cycles",
    "gait_events",
    "icc",
    "normalise_to_cycle",
    "pearson",
    "plugin_gait",
    "read_subject",
    "read_trial",
    "resample",
    "rigid_fill",
    "rmse",
    "rotation_from_euler",
    "sosfiltfilt",
    "spatiotemporal",
    "static_calibration",
    "subject_from_trial",
    "write_trial",
    "kinect",
]

# The extension's submodules, importable as `import gaitkin.kinect` too.
kinect = _gaitkin.kinect
_sys.modules[__name__ + ".kinect"] = kinect
if hasattr(_gaitkin, "gom"):  # built with Ceres (scripts/deps.sh installs it)
    gom = _gaitkin.gom
    _sys.modules[__name__ + ".gom"] = gom
    __all__.append("gom")

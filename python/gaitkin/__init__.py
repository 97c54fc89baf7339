"""gaitkin: clinical gait analysis on the same C++ headers as the gaitkin library.

Plug-in-Gait (Vicon Nexus 2.6.1) kinematics, trials (C3D, TRC, CSV), rotations, Butterworth
filters and agreement statistics, numpy in and out. Units: positions and joint centres in mm,
output angles in degrees (as Vicon writes them), rotation angles in radians (as scipy).

Errors: ValueError for bad shapes, values or options (with the C++ library's message);
FileNotFoundError / OSError for files; gaitkin.FormatError (a ValueError) for malformed files;
BufferError for a change that would move data numpy arrays still view. docs/python.md.
"""

from ._gaitkin import (  # noqa: F401
    FormatError,
    Trial,
    __version__,
    bland_altman,
    butter,
    ccc,
    euler_angles,
    filtfilt,
    gait_cycles,
    gait_events,
    icc,
    normalise_to_cycle,
    pearson,
    plugin_gait,
    read_subject,
    read_trial,
    rmse,
    rotation_from_euler,
    sosfiltfilt,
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
    "euler_angles",
    "filtfilt",
    "gait_cycles",
    "gait_events",
    "icc",
    "normalise_to_cycle",
    "pearson",
    "plugin_gait",
    "read_subject",
    "read_trial",
    "rmse",
    "rotation_from_euler",
    "sosfiltfilt",
    "static_calibration",
    "subject_from_trial",
    "write_trial",
]

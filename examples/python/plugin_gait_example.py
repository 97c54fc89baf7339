#!/usr/bin/env python3
"""Plug-in-Gait from Python on the bundled Vicon Nexus trial: the angles, gait cycles cut from
events detected in the markers, and the agreement with Vicon's own angles stored in the trial.

    PYTHONPATH=build/release/python python3 examples/python/plugin_gait_example.py [DATA_DIR]
"""
import pathlib
import sys

import numpy as np

import gaitkin

data = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "tests/data") / "vicon-pig"
trial = gaitkin.read_trial(str(data / "Movement_trial.c3d"))
angles = gaitkin.plugin_gait(trial, str(data / "Test.vsk"), body="full")
print(f"gaitkin {gaitkin.__version__}: {trial.frame_count} frames at {trial.rate:g} Hz, "
      f"{len(angles) - 2} outputs")

# Gait cycles from the events the markers give, and the left knee's flexion over each.
events = gaitkin.gait_events(trial, "markers")
for side in ("Left", "Right"):
    cycles = gaitkin.gait_cycles(events, side)
    name = side[0] + "KneeAngles"
    for c in cycles:
        curve = gaitkin.normalise_to_cycle(angles[name][:, 0], trial.first_frame, c)
        print(f"{side:5s} cycle frames {c['start_frame']:7.1f}-{c['end_frame']:7.1f}: "
              f"knee flexion {np.nanmin(curve):5.1f} to {np.nanmax(curve):5.1f} deg, "
              f"peak at {np.nanargmax(curve)} %")

# Agreement with Vicon's own outputs, stored in the trial as points of the same names.
worst = 0.0
count = 0
for name, value in angles.items():
    if not name.endswith(("Angles", "Angle")):
        continue
    vicon = trial.marker(name)
    for x in range(3):
        worst = max(worst, gaitkin.rmse(vicon[:, x], value[:, x]))
        count += 1
print(f"against Vicon Nexus's own angles: largest RMSE {worst:.2g} deg over {count} components")

# gaitkin.kinect on the synthetic recording the C++ end-to-end test writes (a ctest fixture,
# python/CMakeLists.txt): the `gaitkin kinect` command's trajectories and the skeleton angles of
# `gaitkin angles --kinect-skeleton`, bit for bit; the documented errors.
import os
import pathlib
import subprocess

import numpy as np
import pytest

import gaitkin
from conftest import read_csv


@pytest.fixture(scope="module")
def recording():
    build = os.environ.get("GAITKIN_BUILD_DIR", "")
    if not build:
        pytest.skip("run by ctest: the recording is test_ir_tracking's (GAITKIN_BUILD_DIR unset)")
    folder = pathlib.Path(build) / "tests" / "kinect_recording"
    assert (folder / "skeleton.csv").is_file(), "the fixture_kinect_recording test did not run"
    return folder


def test_read_skeleton(recording):
    s = gaitkin.kinect.read_skeleton(str(recording / "skeleton.csv"))
    n = s["time"].shape[0]
    assert n == 30
    assert s["positions"].shape == (n, 25, 3) and s["pixels"].shape == (n, 25, 2)
    assert s["state"].shape == (n, 25) and set(np.unique(s["state"])) <= {0, 1, 2}
    assert s["joint_names"][0] == "SpineBase" and len(s["joint_names"]) == 25
    # mm in the camera frame: the walker is 1.5 to 4.5 m in front of the sensor.
    z = s["positions"][:, 0, 2]
    assert np.all((z > 1500) & (z < 4500))


def test_skeleton_angles_equal_the_command_line(recording, cli, tmp_path):
    out = tmp_path / "angles.csv"
    subprocess.run([cli, "angles", "--kinect-skeleton", str(recording / "skeleton.csv"),
                    "--out", str(out)], check=True, capture_output=True)
    cpp = read_csv(out)
    a = gaitkin.kinect.skeleton_angles(str(recording / "skeleton.csv"))
    assert a["LKneeAngles"].shape == (30, 3)
    for name, value in a.items():
        if name in ("frame", "time"):
            continue
        for x, axis in enumerate("XYZ"):
            assert np.array_equal(value[:, x], cpp[f"{name}_{axis}"], equal_nan=True), name
    away = gaitkin.kinect.skeleton_angles(str(recording / "skeleton.csv"), walking="away")
    assert not np.array_equal(away["LPelvisAngles"], a["LPelvisAngles"], equal_nan=True)


def test_track_equals_the_command_line(recording, cli, tmp_path):
    out = tmp_path / "markers.csv"
    subprocess.run([cli, "kinect", str(recording), "--out", str(out)], check=True,
                   capture_output=True)
    cpp = read_csv(out)
    trial, seen = gaitkin.kinect.track(str(recording))
    assert trial.frame_count == 30 and trial.point_count == 13
    assert trial.rate == pytest.approx(30.0)
    assert seen["RASI"] == 30 and seen["RKNE"] == 27  # occluded in 3 frames
    for p, label in enumerate(trial.labels):
        for x, axis in enumerate("XYZ"):
            assert np.array_equal(trial.positions[:, p, x], cpp[f"{label}_{axis}"],
                                  equal_nan=True), label
    gait, _ = gaitkin.kinect.track(str(recording), frame="gait")
    assert not np.array_equal(gait.positions, trial.positions, equal_nan=True)


def test_bad_inputs_raise(recording, tmp_path):
    with pytest.raises(FileNotFoundError):
        gaitkin.kinect.track(str(tmp_path / "nowhere"))
    with pytest.raises(FileNotFoundError):
        gaitkin.kinect.read_skeleton(str(tmp_path / "skeleton.csv"))
    for option, value in (("method", "opencv"), ("frame", "lab"), ("walking", "sideways"),
                          ("undistortion", "none"), ("sacrum", "below")):
        with pytest.raises(ValueError, match=option):
            gaitkin.kinect.track(str(recording), **{option: value})
    bad = tmp_path / "skeleton.csv"
    bad.write_text("time,SpineBase_x\n0,oops\n")
    with pytest.raises(gaitkin.FormatError):
        gaitkin.kinect.read_skeleton(str(bad))

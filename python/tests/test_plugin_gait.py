# gaitkin.plugin_gait: Vicon's own outputs, and bit for bit the C++ library's numbers (through
# the gaitkin command, which writes shortest round-trip decimals).
import subprocess

import numpy as np
import pytest

import gaitkin
from conftest import read_csv

ANGLES = ["LPelvisAngles", "RHipAngles", "LKneeAngles", "RAnkleAngles", "LFootProgressAngles",
          "RAbsAnkleAngle"]
UPPER = ["LHeadAngles", "RThoraxAngles", "LNeckAngles", "RSpineAngles", "LShoulderAngles",
         "RElbowAngles", "LWristAngles"]


def vicon_point(trial, name):
    return trial.marker(name)


def test_lower_body_equals_vicon(movement, vicon):
    r = gaitkin.plugin_gait(movement, str(vicon / "Test.vsk"))
    assert r["frame"][0] == 695 and r["frame"].shape == (323,)
    for name in ANGLES:
        d = r[name] - vicon_point(movement, name)
        assert np.abs((d + 180) % 360 - 180).max() < 1e-4, name
    assert np.abs(r["LHJC"] - vicon_point(movement, "LFEP")).max() < 1e-3


def test_full_body_equals_vicon(movement, vicon):
    r = gaitkin.plugin_gait(movement, str(vicon / "Test.vsk"), body="full", segments=True)
    for name in UPPER:
        d = r[name] - vicon_point(movement, name)
        assert np.abs((d + 180) % 360 - 180).max() < 1e-4, name
    seg = r["segments"]["LHU"]
    assert np.abs(seg["origin"] - vicon_point(movement, "LHUO")).max() < 1e-3
    assert np.abs(r["CentreOfMass"] - vicon_point(movement, "CentreOfMass")).max() < 0.8


def test_subject_from_file_mapping_or_trial(movement, vicon):
    vsk = gaitkin.read_subject(str(vicon / "Test.vsk"))
    assert vsk["LeftLegLength"] == 877
    a = gaitkin.plugin_gait(movement, str(vicon / "Test.vsk"))
    b = gaitkin.plugin_gait(movement, vsk)
    c = gaitkin.plugin_gait(movement)  # the C3D's PROCESSING group
    assert np.array_equal(a["LKneeAngles"], b["LKneeAngles"])
    assert np.allclose(a["LKneeAngles"], c["LKneeAngles"], atol=1e-9)
    with pytest.raises(ValueError, match="LeftKneeWidth"):
        gaitkin.plugin_gait(movement, {k: v for k, v in vsk.items() if k != "LeftKneeWidth"})
    with pytest.raises(ValueError, match="body"):
        gaitkin.plugin_gait(movement, vsk, body="half")


def test_static_calibration(vicon):
    st = gaitkin.read_trial(str(vicon / "Static_trial.c3d"))
    vsk = gaitkin.read_subject(str(vicon / "Test.vsk"))
    blank = {k: v for k, v in vsk.items() if "Static" not in k}
    cal = gaitkin.static_calibration(st, blank)
    for k in ("LeftStaticPlantFlex", "RightStaticPlantFlex", "LeftStaticRotOff", "RightStaticRotOff"):
        assert abs(cal[k] - vsk[k]) < 1e-7, k
    assert cal["frames_used"] == (498, 498)



def test_bit_for_bit_the_cpp_library(movement, vicon, cli, tmp_path):
    out = tmp_path / "angles.csv"
    subprocess.run([cli, "angles", str(vicon / "Movement_trial.c3d"), "--subject",
                    str(vicon / "Test.vsk"), "--body", "full", "--out", str(out)],
                   check=True, capture_output=True)
    cpp = read_csv(out)
    r = gaitkin.plugin_gait(movement, str(vicon / "Test.vsk"), body="full")
    compared = 0
    for name, value in r.items():
        if name in ("frame", "time"):
            assert np.array_equal(value, cpp[name])
            continue
        for x, axis in enumerate("XYZ"):
            ours, theirs = value[:, x], cpp[f"{name}_{axis}"]
            assert np.array_equal(ours, theirs, equal_nan=True), f"{name}_{axis}"
            compared += 1
    assert compared == 3 * (12 + 6 + 14 + 8 + 2)


def test_events_and_cycles(movement, vicon):
    # Movement_trial stores no events: detect them from the markers (sample_03's gait-pig.c3d
    # stores Vicon's, read below).
    assert gaitkin.gait_events(movement, "stored") == []
    events = gaitkin.gait_events(movement, "markers")
    assert events and all(e["source"] == "markers" for e in events)
    cycles = gaitkin.gait_cycles(events, "Left")
    assert cycles
    r = gaitkin.plugin_gait(movement, str(vicon / "Test.vsk"))
    curve = gaitkin.normalise_to_cycle(r["LKneeAngles"][:, 0], movement.first_frame, cycles[0])
    assert curve.shape == (101,)
    assert np.isfinite(curve).all()
    assert curve[0] == pytest.approx(r["LKneeAngles"][int(round(cycles[0]["start_frame"])) -
                                                      movement.first_frame, 0], abs=5.0)
    with pytest.raises(ValueError, match="side"):
        gaitkin.gait_cycles(events, "Middle")


def test_stored_events(data):
    t = gaitkin.read_trial(str(data / "c3d-formats" / "sample_03" / "gait-pig.c3d"))
    events = gaitkin.gait_events(t, "stored")
    assert events and all(e["source"] == "stored" for e in events)
    assert {e["type"] for e in events} == {"Foot Strike", "Foot Off"}
    assert len(t.events) >= len(events)


def test_an_installed_copy_imports_and_computes(tmp_path, vicon):
    import os
    import shutil
    import sys

    build = os.environ.get("GAITKIN_BUILD_DIR", "")
    cmake = shutil.which("cmake")
    if not build or not cmake:
        pytest.skip("no build tree to install from")
    prefix = tmp_path / "prefix"
    subprocess.run([cmake, "--install", build, "--prefix", str(prefix)], check=True,
                   capture_output=True)
    site = list(prefix.glob("lib*/python3*/site-packages"))
    assert len(site) == 1
    code = ("import gaitkin, sys; t = gaitkin.read_trial(sys.argv[1]); "
            "r = gaitkin.plugin_gait(t, sys.argv[2]); print(gaitkin.__file__); "
            "print(repr(float(r['LKneeAngles'][10, 0])))")
    env = dict(os.environ, PYTHONPATH=str(site[0]))
    out = subprocess.run([sys.executable, "-c", code, str(vicon / "Movement_trial.c3d"),
                          str(vicon / "Test.vsk")], check=True, capture_output=True, text=True,
                         env=env, cwd=tmp_path).stdout.split()
    assert out[0].startswith(str(site[0]))
    here = gaitkin.plugin_gait(gaitkin.read_trial(str(vicon / "Movement_trial.c3d")),
                               str(vicon / "Test.vsk"))
    assert float(out[1]) == float(here["LKneeAngles"][10, 0])


def test_kinetics_bit_for_bit_the_cpp_library(movement, vicon, cli, tmp_path):
    out = tmp_path / "kinetics.csv"
    subprocess.run([cli, "angles", str(vicon / "Movement_trial.c3d"), "--subject",
                    str(vicon / "Test.vsk"), "--kinetics", "--out", str(out)],
                   check=True, capture_output=True)
    cpp = read_csv(out)
    r = gaitkin.plugin_gait(movement, str(vicon / "Test.vsk"), kinetics=True)
    kinetic = [n for n in r if any(q in n for q in ("Force", "Moment", "Power"))]
    assert "LKneeMoment" in kinetic and "RHipPower" in kinetic
    for name in kinetic:
        for x, axis in enumerate("XYZ"):
            assert np.array_equal(r[name][:, x], cpp[f"{name}_{axis}"], equal_nan=True), name
    assert sum(c["valid"] for c in r["contacts"]) >= 1
    assert r["body_mass_kg"] == gaitkin.read_subject(str(vicon / "Test.vsk"))["Bodymass"]


def test_kinetics_equal_vicon_with_nexus_plate_setting(movement, vicon):
    # Nexus used plates 1 (left) and 4 (right) only (docs/kinetics.md; tests/test_kinetics.cpp).
    r = gaitkin.plugin_gait(movement, str(vicon / "Test.vsk"), kinetics=True,
                            plate_feet=["auto", "invalid", "invalid", "auto"])
    assert [c["valid"] for c in r["contacts"]] == [True, False, False, True]
    nexus = gaitkin.read_trial(str(vicon / "Movement_trial.csv"))
    for name in ("LKneeMoment", "RHipMoment", "LAnklePower", "RGroundReactionForce"):
        v = nexus.marker(name)
        ok = np.isfinite(r[name][:, 0]) & np.isfinite(v[:, 0])
        assert ok.sum() >= 100, name  # the ground reaction: during the contact only
        # The bar: the largest difference within 1 % of each component's range.
        err = np.abs(r[name][ok] - v[ok]).max(axis=0)
        span = np.ptp(v[ok], axis=0)
        assert (err <= 0.01 * span + 1e-9).all(), (name, err, span)
    with pytest.raises(ValueError, match="plate foot"):
        gaitkin.plugin_gait(movement, str(vicon / "Test.vsk"), kinetics=True, plate_feet=["up"])
    with pytest.raises(ValueError, match="5 settings"):
        gaitkin.plugin_gait(movement, str(vicon / "Test.vsk"), kinetics=True,
                            plate_feet=["auto"] * 5)


def test_kinetics_without_plates_raises():
    trial = gaitkin.Trial(["LASI"], np.zeros((3, 1, 3)), rate=100.0)
    with pytest.raises(ValueError, match="force plates"):
        gaitkin.plugin_gait(trial, {"Bodymass": 70.0}, kinetics=True)

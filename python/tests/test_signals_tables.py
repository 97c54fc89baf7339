# Trials built from arrays, gap filling, spline resampling, spatiotemporal parameters and the
# table comparison: the C++ library's numbers (through the gaitkin command where it has them),
# scipy's, and the documented errors.
import json
import subprocess

import numpy as np
import pytest
from scipy.interpolate import CubicSpline

import gaitkin
from conftest import read_csv


def synthetic(data, frames=200):
    t = gaitkin.read_trial(str(data / "synthetic" / "clean" / "markers.csv"))
    return gaitkin.Trial(t.labels, np.array(t.positions[:frames]), rate=t.rate)


def test_trial_from_arrays_copies_and_checks():
    p = np.arange(2 * 3 * 3, dtype=float).reshape(2, 3, 3)
    t = gaitkin.Trial(["A", "B", "C"], p, rate=50.0, first_frame=10)
    assert t.labels == ["A", "B", "C"] and t.kinds == ["marker"] * 3
    assert t.frame_count == 2 and t.rate == 50.0 and t.first_frame == 10
    assert np.array_equal(t.positions, p)
    p[0, 0, 0] = -1.0  # copied: the trial does not see the caller's array change
    assert t.positions[0, 0, 0] == 0.0
    c = t.copy()
    c.positions[1, 1, 1] = 99.0
    assert t.positions[1, 1, 1] != 99.0
    with pytest.raises(ValueError, match=r"shape \(frames, 3, 3\)"):
        gaitkin.Trial(["A", "B", "C"], np.zeros((4, 2, 3)), rate=100.0)
    with pytest.raises(ValueError, match="together"):
        gaitkin.Trial(["A"], np.zeros((4, 1, 3)))
    with pytest.raises(ValueError, match="rate"):
        gaitkin.Trial(["A"], np.zeros((4, 1, 3)), rate=0.0)


def test_fill_gaps_is_the_context_spline_and_leaves_what_it_cannot_fill(data):
    t = synthetic(data)
    pos = t.positions
    truth = np.array(pos)
    pos[40:46, 3] = np.nan   # a 6-frame gap: filled
    pos[80:100, 5] = np.nan  # 20 frames: too long for max_gap=10
    pos[0:3, 7] = np.nan     # at the start: never extrapolated
    del pos
    filled, report = gaitkin.fill_gaps(t, max_gap=10, context=10)
    # The C++ fill: a not-a-knot cubic spline through the 10 valid samples each side of the gap
    # (SplineFillOptions), here scipy's on the same knots.
    knots = np.r_[30:40, 46:56]
    for x in range(3):
        expected = CubicSpline(knots, truth[knots, 3, x])(np.arange(40, 46))
        np.testing.assert_allclose(filled.positions[40:46, 3, x], expected, rtol=0, atol=1e-9)
    # The synthetic walk is smooth: the fill is close to what was removed.
    assert np.abs(filled.positions[40:46, 3] - truth[40:46, 3]).max() < 0.5
    by_label = {m["label"]: m for m in report}
    assert by_label[t.labels[3]]["gaps"] == [
        {"first": 40, "length": 6, "outcome": "spline", "filled": 6}]
    assert by_label[t.labels[5]]["gaps"][0]["outcome"] == "too long"
    assert by_label[t.labels[7]]["gaps"][0]["outcome"] == "at edge"
    assert np.isnan(filled.positions[80:100, 5]).all() and np.isnan(filled.positions[:3, 7]).all()
    assert len(report) == 3
    # The original is untouched unless inplace=True, which keeps numpy views valid.
    assert np.isnan(t.positions[40:46, 3]).all()
    view = t.positions
    none, _ = gaitkin.fill_gaps(t, inplace=True)
    assert none is None and np.isfinite(view[40:46, 3]).all()
    assert np.array_equal(view, filled.positions, equal_nan=True)
    with pytest.raises(ValueError, match="boundary"):
        gaitkin.fill_gaps(t, boundary="periodic")


def test_rigid_fill_is_exact_on_a_rigid_cluster(data):
    t = synthetic(data, 100)
    labels = t.labels
    # The pelvis markers move rigidly in the synthetic data (its README): LASI from the other
    # three comes back to the measurement precision (4 decimals in the CSV).
    truth = np.array(t.marker("LASI"))
    t.positions[30:50, labels.index("LASI")] = np.nan
    filled, rep = gaitkin.rigid_fill(t, "LASI", ["RASI", "LPSI", "RPSI"])
    assert rep["filled_frames"] == 20 and rep["gaps"][0]["outcome"] == "rigid"
    assert np.abs(filled.marker("LASI") - truth).max() < 1e-3
    with pytest.raises(ValueError, match="at least 3"):
        gaitkin.rigid_fill(t, "LASI", ["RASI", "LPSI"])


def test_resample_is_scipys_not_a_knot_spline_and_never_bridges_a_gap():
    t = np.linspace(0.0, 2.0, 21)
    y = np.sin(3 * t) + t**2
    times = np.linspace(0.0, 2.0, 101)
    got = gaitkin.resample(t, y, times)
    np.testing.assert_allclose(got, CubicSpline(t, y)(times), rtol=0, atol=1e-12)
    natural = gaitkin.resample(t, y, times, boundary="natural")
    np.testing.assert_allclose(natural, CubicSpline(t, y, bc_type="natural")(times), atol=1e-12)
    y[8:11] = np.nan
    holed = gaitkin.resample(t, y, times)
    inside = (times > t[7]) & (times < t[11])
    assert np.isnan(holed[inside]).all() and np.isfinite(holed[~inside]).all()
    with pytest.raises(ValueError, match="boundary"):
        gaitkin.resample(t, y, times, boundary="clamped")
    with pytest.raises(ValueError, match="1-D"):
        gaitkin.resample(t, np.zeros((21, 2)), times)


@pytest.fixture(scope="module")
def angles_csv(vicon, cli, tmp_path_factory):
    """Plug-in-Gait angles of the Vicon trial, written by the gaitkin command."""
    out = tmp_path_factory.mktemp("angles") / "angles.csv"
    subprocess.run([cli, "angles", str(vicon / "Movement_trial.c3d"), "--subject",
                    str(vicon / "Test.vsk"), "--out", str(out)], check=True, capture_output=True)
    return out


def test_spatiotemporal_equals_the_command_line(vicon, cli, tmp_path, movement, angles_csv):
    # the command's --summary: its cycles and means, number for number
    out = tmp_path / "summary.json"
    subprocess.run([cli, "cycles", str(angles_csv), "--trial", str(vicon / "Movement_trial.c3d"),
                    "-o", str(tmp_path / "cycles.csv"), "--summary", str(out)],
                   check=True, capture_output=True)
    cpp = json.loads(out.read_text())
    st = gaitkin.spatiotemporal(movement)
    # The trial stores no events: detected ones, as the command does.
    assert st["events"] == "detected" and cpp["events"].startswith("detected")
    assert st["Left"]["foot_marker"] == "LHEE" and len(st["Left"]["cycles"]) >= 1
    np.testing.assert_array_equal(st["progression"], cpp["progression"])
    compared = 0
    for side in ("Left", "Right"):
        theirs = cpp[side.lower()]
        assert len(st[side]["cycles"]) == len(theirs["cycles"])
        for ours, c in zip(st[side]["cycles"] + [st[side]["mean"]],
                           theirs["cycles"] + [theirs["mean"]]):
            for key, value in c.items():
                assert (ours[key] == value) or (value is None and np.isnan(ours[key])), key
                compared += 1
    assert compared >= 2 * 10
    # The detected events given explicitly give the same parameters.
    again = gaitkin.spatiotemporal(movement, gaitkin.gait_events(movement, "markers"))
    assert again["events"] == "given" and again["Right"]["mean"] == st["Right"]["mean"]


def test_compare_tables_equals_gaitkin_agree(vicon, cli, movement, angles_csv):
    ours = gaitkin.plugin_gait(movement, str(vicon / "Test.vsk"))
    cols = ["LKneeAngles_X", "RHipAngles_Y"]
    run = subprocess.run([cli, "agree", str(vicon / "Movement_trial.csv"), str(angles_csv),
                          "--format", "json", "--columns", ",".join(cols)], check=True,
                         capture_output=True, text=True)
    cpp = {r["column"]: r for r in json.loads(run.stdout)}
    # From the file the command read, and from plugin_gait()'s mapping: the same numbers.
    for test in (str(angles_csv), ours):
        rows = gaitkin.compare_tables(str(vicon / "Movement_trial.csv"), test, columns=cols)
        assert [r["column"] for r in rows] == cols
        for r in rows:
            c = cpp[r["column"]]
            assert r["n"] == c["n"] == 323
            assert r["rmse"] == c["rmse"] and r["rmse"] < 1e-4  # Plug-in-Gait equals Vicon
            assert r["ccc"]["value"] == c["ccc"] and r["ccc"]["lo"] == c["ccc_lo"]
            assert r["icc_agreement"]["hi"] == c["icc_agreement_hi"]
            assert r["bland_altman"]["bias"] == c["bias"]
            assert r["bland_altman"]["loa_hi"] == c["loa_hi"]
            assert r["reference"].shape == r["test"].shape == (323,)
    with pytest.raises(ValueError, match="share no column"):
        gaitkin.compare_tables({"time": np.arange(3.0), "a": np.zeros(3)},
                               {"time": np.arange(3.0), "b": np.zeros(3)})
    with pytest.raises(ValueError, match=r"\(n, 3\)"):
        gaitkin.compare_tables({"a": np.zeros((3, 2))}, {"a": np.zeros(3)})
    with pytest.raises(FileNotFoundError):
        gaitkin.compare_tables("no_such_file.csv", ours)

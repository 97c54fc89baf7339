# gaitkin.gom: the C++ solver's numbers bit for bit (through the gaitkin command), the synthetic
# trial's ground truth, threads, progress, Ctrl-C and the documented errors.
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import gaitkin
from conftest import read_csv

gom = gaitkin.gom


@pytest.fixture(scope="module")
def clean(data):
    d = data / "synthetic" / "clean"
    return d, gaitkin.read_trial(str(d / "markers.csv")), gom.read_model(str(d / "model.json"))


def test_model_properties(clean):
    _, _, model = clean
    assert model.dof_count == 18 == len(model.coordinate_names)
    assert model.coordinate_names[:2] == ["pelvis_tx", "pelvis_ty"]
    assert "LASI" in model.marker_names and "pelvis" in model.segment_names


def test_solve_equals_the_command_line_and_the_truth(clean, cli, tmp_path):
    d, trial, model = clean
    out = tmp_path / "q.csv"
    subprocess.run([cli, "angles", str(d / "markers.csv"), "--method", "gom", "--model",
                    str(d / "model.json"), "--out", str(out)], check=True, capture_output=True)
    cpp = read_csv(out)
    r = gom.solve(model, trial)
    n = trial.frame_count
    assert r["coordinates"].shape == (n, 18)
    assert r["origins"].shape == (n, len(model.segment_names), 3)
    assert r["rotations"].shape == (n, len(model.segment_names), 3, 3)
    assert r["marker_residuals_mm"].shape == (n, len(model.marker_names))
    assert set(r["status"]) <= {"converged", "max-iterations"}
    assert np.array_equal(r["time"], cpp["time"])
    truth = read_csv(d / "truth.csv")
    for k, name in enumerate(r["coordinate_names"]):
        # The command writes degrees (coordinate_table(): q * (180 / pi)) and mm.
        scale = 1.0 if r["is_translation"][k] else 180.0 / np.pi
        ours = r["coordinates"][:, k] * scale
        assert np.array_equal(ours, cpp[name]), name
        assert np.sqrt(np.mean((ours - truth[name]) ** 2)) < 1e-4, name
    # Every rotation is one.
    R = r["rotations"]
    np.testing.assert_allclose(np.einsum("...ji,...jk->...ik", R, R),
                               np.broadcast_to(np.eye(3), R.shape), atol=1e-12)


def test_threads_give_the_same_bits_and_progress_counts_frames(clean):
    _, trial, model = clean
    one = gom.solve(model, trial, threads=1, chunk_frames=50)
    calls = []
    two = gom.solve(model, trial, threads=2, chunk_frames=50,
                    progress=lambda done, total: calls.append((done, total)))
    assert np.array_equal(one["coordinates"], two["coordinates"])
    assert np.array_equal(one["iterations"], two["iterations"])
    assert len(calls) == trial.frame_count // 50
    assert calls[-1] == (trial.frame_count, trial.frame_count)
    assert [c[0] for c in calls] == sorted(c[0] for c in calls)


def test_a_raising_progress_callback_stops_the_solve(clean):
    _, trial, model = clean
    calls = []

    def progress(done, total):
        calls.append(done)
        if len(calls) == 2:
            raise ValueError("stop here")

    with pytest.raises(ValueError, match="stop here"):
        gom.solve(model, trial, chunk_frames=50, progress=progress)
    assert len(calls) == 2


def test_plugin_gait_model_equals_the_command_line(vicon, cli, tmp_path, movement):
    out = tmp_path / "gom.csv"
    subprocess.run([cli, "angles", str(vicon / "Movement_trial.c3d"), "--subject",
                    str(vicon / "Test.vsk"), "--static", str(vicon / "Static_trial.c3d"),
                    "--method", "gom", "--out", str(out)], check=True, capture_output=True)
    cpp = read_csv(out)
    static = gaitkin.read_trial(str(vicon / "Static_trial.c3d"))
    pgm = gom.plugin_gait_model(static, str(vicon / "Test.vsk"))
    assert pgm.static_frames_used > 0 and pgm.marker_spread_mm.shape == (16,)
    assert pgm.model.dof_count == len(pgm.model.coordinate_names)
    r = gom.solve(pgm, movement)
    compared = 0
    for name, value in r["plugin_gait"].items():
        for x, axis in enumerate("XYZ"):
            assert np.array_equal(value[:, x], cpp[f"{name}_{axis}"], equal_nan=True), name
            compared += 1
    assert compared == 3 * (12 + 6)  # the twelve angles with AbsAnkleAngle, six centres
    # The solve itself: converged frames, markers as docs/gom.md reports for this trial.
    assert r["status"].count("converged") > 0.9 * movement.frame_count
    assert (r["markers_used"] == 16).mean() > 0.9


def test_a_static_trial_without_heels_keeps_the_subjects_foot_offsets(vicon, cli, tmp_path,
                                                                       movement):
    # heel=False: a static trial without LHEE/RHEE (a Kinect's front landmarks) calibrates the
    # chain, the feet keeping Test.vsk's offsets, which Nexus computed from this static: the
    # angles equal those calibrated on the same static with its heels.
    full = tmp_path / "static.csv"
    subprocess.run([cli, "convert", str(vicon / "Static_trial.c3d"), str(full)], check=True,
                   capture_output=True)
    rows = full.read_text().splitlines()
    keep = [i for i, c in enumerate(rows[0].split(",")) if not c.startswith(("LHEE_", "RHEE_"))]
    assert len(keep) == len(rows[0].split(",")) - 6
    noheel = tmp_path / "static_noheel.csv"
    noheel.write_text("\n".join(",".join(r.split(",")[i] for i in keep) for r in rows) + "\n")
    vsk = str(vicon / "Test.vsk")
    with pytest.raises(ValueError):  # with heels the HEE-TOE calibration needs them
        gom.plugin_gait_model(gaitkin.read_trial(str(noheel)), vsk)
    a = gom.solve(gom.plugin_gait_model(gaitkin.read_trial(str(full)), vsk, heel=False), movement)
    b = gom.solve(gom.plugin_gait_model(gaitkin.read_trial(str(noheel)), vsk, heel=False),
                  movement)
    for name, value in a["plugin_gait"].items():
        np.testing.assert_allclose(b["plugin_gait"][name], value, atol=1e-5, err_msg=name)


def test_bad_options_raise(clean, tmp_path):
    _, trial, model = clean
    with pytest.raises(ValueError, match="method"):
        gom.solve(model, trial, method="newton")
    with pytest.raises(ValueError, match="threads"):
        gom.solve(model, trial, threads=-1)
    with pytest.raises(ValueError, match="chunk_frames"):
        gom.solve(model, trial, chunk_frames=0)
    with pytest.raises(ValueError, match=r"shape \(1000, 18\)"):
        gom.solve(model, trial, initial=np.zeros((3, 18)))
    with pytest.raises(FileNotFoundError):
        gom.read_model(str(tmp_path / "none.json"))
    bad = tmp_path / "bad.json"
    bad.write_text('{"segments": [')
    with pytest.raises(gaitkin.FormatError):
        gom.read_model(str(bad))
    with pytest.raises(ValueError, match="slider"):
        gom.lower_body_model(knee="slider")
    copy = tmp_path / "model.json"
    model.write(str(copy))
    assert gom.read_model(str(copy)).coordinate_names == model.coordinate_names


CTRL_C = textwrap.dedent("""
    import os, signal, sys, threading
    import numpy as np
    import gaitkin
    trial = gaitkin.read_trial(sys.argv[1])
    model = gaitkin.gom.read_model(sys.argv[2])
    threads = int(sys.argv[3])
    # 100 copies of the trial: the Ceres path takes minutes on them.
    big = gaitkin.Trial(trial.labels, np.tile(trial.positions, (100, 1, 1)), rate=trial.rate)
    seen = [0]
    def progress(done, total):
        seen[0] = done
        if done >= 100 and not hasattr(progress, "fired"):
            # running: one Ctrl-C now, from another thread, as a terminal's would come
            progress.fired = True
            threading.Timer(0.0, os.kill, (os.getpid(), signal.SIGINT)).start()
    try:
        gaitkin.gom.solve(model, big, method="ceres", threads=threads, progress=progress)
        print("finished", seen[0], big.frame_count)
    except KeyboardInterrupt:
        print("interrupted", seen[0], big.frame_count)
""")


@pytest.mark.parametrize("threads", [1, 2])
def test_ctrl_c_stops_a_long_solve(clean, threads):
    d, _, _ = clean
    run = subprocess.run([sys.executable, "-c", CTRL_C, str(d / "markers.csv"),
                          str(d / "model.json"), str(threads)], capture_output=True, text=True,
                         timeout=600)
    assert run.returncode == 0, run.stderr
    word, done, total = run.stdout.split()
    assert word == "interrupted"
    assert int(total) == 100000 and 100 <= int(done) < int(total) // 10


def test_the_reports_marker_residuals_are_the_solves(vicon, cli, tmp_path, movement):
    # gaitkin report --method gom lists each model marker's residual RMS (mm, one decimal) in
    # its data quality; the same solve here, its residuals aggregated by numpy.
    html = tmp_path / "report.html"
    subprocess.run([cli, "report", str(vicon / "Movement_trial.c3d"), "--subject",
                    str(vicon / "Test.vsk"), "--static", str(vicon / "Static_trial.c3d"),
                    "--method", "gom", "-o", str(html)], check=True, capture_output=True)
    text = html.read_text()
    assert "global optimisation with joint constraints" in text
    static = gaitkin.read_trial(str(vicon / "Static_trial.c3d"))
    pgm = gom.plugin_gait_model(static, str(vicon / "Test.vsk"))
    r = gom.solve(pgm, movement)
    res = r["marker_residuals_mm"]
    cell = text[text.index("marker residuals, RMS (mm)"):]
    checked = 0
    for k, name in enumerate(pgm.model.marker_names):
        seen = res[:, k][np.isfinite(res[:, k])]
        rms = np.sqrt(np.mean(seen ** 2))
        assert f"{name} {rms:.1f}; " in cell, (name, rms)
        checked += 1
    assert checked == 16


def test_smooth_equals_the_command_line_and_reports_its_weights(data, cli, tmp_path):
    # gom.smooth: the smoother of `gaitkin angles --method gom --smooth` (same library call),
    # on the shared noisy trial; the smoothed angles are nearer the truth than per frame.
    d = data / "synthetic" / "noisy"
    trial = gaitkin.read_trial(str(d / "markers.csv"))
    model = gom.read_model(str(d / "model.json"))
    out = tmp_path / "smoothed.csv"
    subprocess.run([cli, "angles", str(d / "markers.csv"), "--method", "gom", "--model",
                    str(d / "model.json"), "--smooth", "--out", str(out)], check=True,
                   capture_output=True)
    cpp = read_csv(out)
    r = gom.smooth(model, trial)
    assert r["coordinates"].shape == r["per_frame_coordinates"].shape == (trial.frame_count, 18)
    assert r["weights"].shape == r["lambda"].shape == (18,) and (r["weights"] > 0).all()
    assert 1.5 < r["noise_mm"] < 2.5  # the generator put 2 mm (docs/gom.md)
    assert r["piece_count"] == 1 and (r["piece"] == 0).all() and not r["bridged"].any()
    truth = read_csv(d / "truth.csv")
    sq_smooth = sq_frame = 0.0
    for k, name in enumerate(r["coordinate_names"]):
        scale = 1.0 if r["is_translation"][k] else 180.0 / np.pi
        # The command writes the same values, in degrees and mm, to 1e-10 of their size.
        np.testing.assert_allclose(r["coordinates"][:, k] * scale, cpp[name], rtol=1e-10,
                                   atol=1e-9, err_msg=name)
        if not r["is_translation"][k]:
            sq_smooth += np.mean((r["coordinates"][:, k] * scale - truth[name]) ** 2)
            sq_frame += np.mean((r["per_frame_coordinates"][:, k] * scale - truth[name]) ** 2)
    assert np.sqrt(sq_smooth) < 0.8 * np.sqrt(sq_frame)
    # One weight, a weight per coordinate, and the errors.
    one = gom.smooth(model, trial, weight=100.0)
    assert (one["weights"] == 100.0).all()
    per = gom.smooth(model, trial, weight=list(one["weights"]))
    assert np.array_equal(per["coordinates"], one["coordinates"])
    assert np.array_equal(gom.smooth(model, trial, weight=np.float64(100.0))["coordinates"],
                          one["coordinates"])
    for bad in ("often", True, float("nan"), None):
        with pytest.raises(ValueError, match="auto"):
            gom.smooth(model, trial, weight=bad)
    with pytest.raises(ValueError):
        gom.smooth(model, trial, weight=-1.0)
    with pytest.raises(ValueError):
        gom.smooth(model, trial, weight=[1.0, 2.0])

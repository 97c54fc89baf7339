# gaitkin.read_trial / Trial / write_trial: the C++ trial seen from numpy, without copies.
import gc

import numpy as np
import pytest

import gaitkin


def test_read_c3d(movement):
    t = movement
    assert t.rate == 120.0
    assert t.first_frame == 695
    assert t.frame_count == 323
    assert "LASI" in [label.split(":")[-1] for label in t.labels]
    p = t.positions
    assert p.shape == (323, t.point_count, 3)
    assert p.dtype == np.float64
    # The view of one marker is the same memory as the positions' slice.
    lasi = t.marker("LASI")
    i = [label.split(":")[-1] for label in t.labels].index("LASI")
    assert lasi.shape == (323, 3)
    assert np.shares_memory(lasi, p)
    assert np.array_equal(lasi, p[:, i, :])


def test_positions_are_a_view_writing_changes_the_trial(vicon):
    t = gaitkin.read_trial(str(vicon / "Static_trial.c3d"))
    p = t.positions
    before = float(p[3, 2, 1])
    p[3, 2, 1] = 1234.5
    assert t.positions[3, 2, 1] == 1234.5  # a fresh view sees the write
    assert before != 1234.5


def test_view_keeps_the_trial_alive(vicon):
    t = gaitkin.read_trial(str(vicon / "Static_trial.c3d"))
    expected = t.positions.copy()
    view = t.positions
    del t
    gc.collect()
    assert np.array_equal(view, expected, equal_nan=True)


def test_growing_a_viewed_trial_fails_loudly(vicon):
    t = gaitkin.read_trial(str(vicon / "Static_trial.c3d"))
    view = t.positions
    assert t._exports == 1
    with pytest.raises(BufferError, match="viewed by 1 numpy array"):
        t.add_point("NEW")
    del view
    gc.collect()
    assert t._exports == 0
    n = t.point_count
    assert t.add_point("NEW") == n
    assert t.point_count == n + 1
    assert np.isnan(t.marker("NEW")).all()


def test_events_analog_parameters(movement):
    t = movement
    assert isinstance(t.events, list)
    a = t.analog
    assert a["rate"] == 1080.0
    assert a["samples"].shape == (323 * 9, len(a["labels"]))
    assert np.shares_memory(a["samples"], t.analog["samples"])
    params = t.parameters
    assert params["POINT"]["RATE"] == 120.0
    with pytest.raises(TypeError):
        params["POINT"] = {}


def test_write_and_read_back(movement, tmp_path):
    out = tmp_path / "copy.c3d"
    gaitkin.write_trial(movement, str(out))
    back = gaitkin.read_trial(str(out))
    assert back.labels == movement.labels
    # C3D stores float32: the positions come back to float32 precision.
    np.testing.assert_allclose(back.positions, movement.positions, rtol=1e-6, atol=1e-3)


def test_errors(tmp_path):
    with pytest.raises(FileNotFoundError):
        gaitkin.read_trial(str(tmp_path / "missing.c3d"))
    bad = tmp_path / "bad.c3d"
    bad.write_bytes(b"\x02\x50" + b"\x00" * 10)
    with pytest.raises(gaitkin.FormatError) as e:
        gaitkin.read_trial(str(bad))
    assert isinstance(e.value, ValueError)
    assert "bad.c3d" in str(e.value)
    t = gaitkin.Trial()
    with pytest.raises(ValueError, match="no point"):
        t.marker("LASI")
    with pytest.raises(ValueError, match="point kind"):
        t.add_point("X", "sphere")

# Rotations, filters and statistics against the reference vectors the C++ tests use (scipy, R)
# and against scipy itself.
import json

import numpy as np
import pytest

import gaitkin


def load(data, name):
    with open(data / "refvectors" / name) as f:
        return json.load(f)


def test_euler_angles_equal_the_reference_vectors(data):
    ref = load(data, "euler.json")
    for case in ref["cases"]:
        R = np.array(case["matrix"], dtype=float)
        for seq in ("YXZ", "XYZ", "ZXY"):
            got = gaitkin.euler_angles(R, seq)
            if case[seq]["scipy_gimbal_lock_warning"]:
                # At gimbal lock the angles are not unique: the rotation must come back.
                np.testing.assert_allclose(gaitkin.rotation_from_euler(got, seq), R, atol=1e-9)
                continue
            np.testing.assert_allclose(got, case[seq]["intrinsic_rad"], atol=1e-12,
                                       err_msg=f"{case['name']} {seq}")


def test_euler_vectorised_and_round_trip():
    rng = np.random.default_rng(7)
    angles = rng.uniform(-1.2, 1.2, size=(4, 50, 3))
    R = gaitkin.rotation_from_euler(angles, "YXZ")
    assert R.shape == (4, 50, 3, 3)
    back = gaitkin.euler_angles(R, "YXZ")
    assert back.shape == (4, 50, 3)
    np.testing.assert_allclose(back, angles, atol=1e-12)
    # One rotation at a time gives the same numbers as the vectorised call.
    assert np.array_equal(gaitkin.euler_angles(R[1, 7], "YXZ"), back[1, 7])
    with pytest.raises(ValueError, match=r"\(\.\.\., 3, 3\)"):
        gaitkin.euler_angles(np.zeros((5, 3)), "YXZ")
    with pytest.raises(ValueError):
        gaitkin.euler_angles(np.eye(3), "ABC")


def test_euler_equals_scipy():
    scipy_rotation = pytest.importorskip("scipy.spatial.transform").Rotation
    rng = np.random.default_rng(3)
    R = scipy_rotation.random(1000, random_state=11).as_matrix()
    ours = gaitkin.euler_angles(R, "YXZ")
    theirs = scipy_rotation.from_matrix(R).as_euler("YXZ")
    np.testing.assert_allclose(ours, theirs, atol=1e-9)
    assert rng is not None


def test_butterworth_and_filters_equal_scipy_reference(data):
    ref = load(data, "butterworth.json")
    for case in ref["cases"]:
        b, a = gaitkin.butter(case["order"], case["cutoff_hz"], fs=case["fs_hz"])
        np.testing.assert_allclose(b, case["b"], rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(a, case["a"], rtol=1e-12, atol=1e-15)
        sos = gaitkin.butter(case["order"], case["cutoff_hz"], fs=case["fs_hz"], output="sos")
        # The sections are an equivalent factorisation (the gains and zeros are grouped
        # differently from scipy's zpk2sos): the same count, and the same filtered signal below.
        assert sos.shape == np.array(case["sos"]).shape
        x = np.array(case["x"])
        exp = case["expected"]
        if "filtfilt" in exp:
            np.testing.assert_allclose(gaitkin.filtfilt(b, a, x), exp["filtfilt"], atol=1e-10)
        if "sosfiltfilt" in exp:
            np.testing.assert_allclose(gaitkin.sosfiltfilt(sos, x), exp["sosfiltfilt"], atol=1e-10)


def test_filters_along_an_axis():
    rng = np.random.default_rng(5)
    x = rng.normal(size=(3, 200, 2))
    sos = gaitkin.butter(2, 6.0, fs=100.0, output="sos")
    y = gaitkin.sosfiltfilt(sos, x, axis=1)
    assert y.shape == x.shape
    np.testing.assert_array_equal(y[1, :, 0], gaitkin.sosfiltfilt(sos, x[1, :, 0]))
    with pytest.raises(ValueError, match="axis"):
        gaitkin.sosfiltfilt(sos, x, axis=3)


def test_agreement_statistics_equal_r(data):
    ref = load(data, "agreement.json")
    for case in ref["cases"]:
        x, y = np.array(case["x"], dtype=float), np.array(case["y"], dtype=float)
        e = case["expected"]
        assert gaitkin.pearson(x, y)["value"] == pytest.approx(e["pearson_r"], rel=1e-10, abs=1e-10)
        assert gaitkin.ccc(x, y)["value"] == pytest.approx(e["ccc"], rel=1e-10, abs=1e-10)
        assert gaitkin.icc(x, y)["value"] == pytest.approx(e["icc_agreement"], rel=1e-10, abs=1e-10)
        assert gaitkin.icc(x, y, "consistency")["lo"] == pytest.approx(
            e["icc_consistency_lo"], rel=1e-8, abs=1e-8)
        assert gaitkin.rmse(x, y) == pytest.approx(e["rmse"], rel=1e-10, abs=1e-10)
    with pytest.raises(ValueError, match="same length"):
        gaitkin.rmse([1, 2, 3], [1, 2])
    with pytest.raises(ValueError, match="kind"):
        gaitkin.icc([1, 2, 3], [1, 2, 4], "absolute")
    ba = gaitkin.bland_altman([1.0, 2.0, 3.0, 4.0], [1.5, 2.5, 3.0, 4.5])
    assert ba["bias"] == pytest.approx(0.375)

# gaitkin norms build/import and gaitkin cycles --norms (docs/report.md): norms from sample_03's
# two walking trials (their stored Vicon angles and events), the bundled stair descent scored
# against them; every number checked against an independent numpy computation from
# `gaitkin cycles`' CSV output. Run by ctest (cli_norms) with GAITKIN_CLI and
# GAITKIN_TEST_DATA_DIR set.
import csv
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

CLI = os.environ.get("GAITKIN_CLI", "")
DATA = pathlib.Path(os.environ.get("GAITKIN_TEST_DATA_DIR", "tests/data"))
CONTROLS = [DATA / "c3d-formats" / "sample_03" / n for n in ("gait-pig-nz.c3d", "gait-pig.c3d")]
VICON = DATA / "vicon-pig"
GPS_VARIABLES = ["PelvisAngles_X", "PelvisAngles_Y", "PelvisAngles_Z", "HipAngles_X",
                 "HipAngles_Y", "HipAngles_Z", "KneeAngles_X", "AnkleAngles_X",
                 "FootProgressAngles_Z"]

pytestmark = pytest.mark.skipif(not CLI, reason="GAITKIN_CLI unset (run by ctest)")


def gaitkin(*args, check=True):
    return subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, check=check)


def cycle_rows(path):
    """gaitkin cycles' long CSV: {(side, cycle): {column: array over the points}}."""
    out = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            key = (row["side"], row["cycle"])
            d = out.setdefault(key, {})
            for name, cell in row.items():
                if name in ("side", "cycle", "percent"):
                    continue
                d.setdefault(name, []).append(float(cell) if cell != "" else np.nan)
    return {k: {n: np.array(v) for n, v in d.items()} for k, d in out.items()}


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    d = tmp_path_factory.mktemp("norms")
    gaitkin("norms", "build", *CONTROLS, "--subjects", "1", "-o", d / "norms.json")
    # The same trials cut by the cycles command at 51 points, for the independent computation.
    cut = []
    for i, c in enumerate(CONTROLS):
        gaitkin("convert", c, d / f"angles{i}.csv")
        gaitkin("cycles", d / f"angles{i}.csv", "--trial", c, "--points", "51", "-o",
                d / f"cycles{i}.csv")
        cut.append(cycle_rows(d / f"cycles{i}.csv"))
    return d, json.loads((d / "norms.json").read_text()), cut


def test_norms_are_every_cycle_pooled_over_both_sides(built):
    _, norms, cut = built
    assert norms["format"] == "gaitkin-norms" and norms["points"] == 51
    assert norms["trials"] == 2 and norms["subjects"] == 1
    pooled = {}
    cycles = 0
    for trial in cut:
        for (side, cycle), cols in trial.items():
            if cycle in ("mean", "sd"):
                continue
            cycles += 1
            for name, values in cols.items():
                if name[0] == side[0] and "Angle" in name and name[1].isupper():
                    pooled.setdefault(name.split(":")[-1][1:], []).append(values)
    assert norms["cycles"] == cycles >= 4
    assert set(GPS_VARIABLES) <= set(norms["variables"])
    for name, curves in pooled.items():
        a = np.array(curves)
        v = norms["variables"][name]
        ok = np.isfinite(a).all(axis=0)
        np.testing.assert_allclose(np.array(v["mean"], dtype=float)[ok], a[:, ok].mean(axis=0),
                                   rtol=1e-12, atol=1e-12, err_msg=name)
        np.testing.assert_allclose(np.array(v["sd"], dtype=float)[ok],
                                   a[:, ok].std(axis=0, ddof=1), rtol=1e-10, atol=1e-10,
                                   err_msg=name)
        assert v["unit"] == "deg"


def test_the_gps_of_the_stair_descent_against_the_walking_norms(built, tmp_path):
    d, norms, _ = built
    gaitkin("angles", VICON / "Movement_trial.c3d", "--subject", VICON / "Test.vsk", "-o",
            tmp_path / "angles.csv")
    gaitkin("cycles", tmp_path / "angles.csv", "--trial", VICON / "Movement_trial.c3d",
            "--points", "51", "-o", tmp_path / "cycles.csv", "--summary", tmp_path / "s.json",
            "--norms", d / "norms.json")
    scores = json.loads((tmp_path / "s.json").read_text())["scores"]
    rows = cycle_rows(tmp_path / "cycles.csv")
    # Independently: each side's mean curve (the command's 'mean' rows) against the norm mean.
    gvs = {}
    for side in ("Left", "Right"):
        mean = rows[(side, "mean")]
        for v in GPS_VARIABLES:
            x = mean[side[0] + v]
            n = np.array(norms["variables"][v]["mean"], dtype=float)
            gvs[side, v] = np.sqrt(np.mean((x - n) ** 2))
            assert scores["gvs"][side.lower()][v] == pytest.approx(gvs[side, v], rel=1e-12), v
        gps = np.sqrt(np.mean([gvs[side, v] ** 2 for v in GPS_VARIABLES]))
        assert scores["gps"][side.lower()] == pytest.approx(gps, rel=1e-12)
    fifteen = [gvs["Left", v] for v in GPS_VARIABLES[:3]] + [
        gvs[s, v] for s in ("Left", "Right") for v in GPS_VARIABLES[3:]]
    assert len(fifteen) == 15
    assert scores["gps"]["overall"] == pytest.approx(np.sqrt(np.mean(np.square(fifteen))),
                                                     rel=1e-12)
    # A stair descent is far from level walking: several degrees.
    assert scores["gps"]["overall"] > 5


def test_import_csv_and_refusals(built, tmp_path):
    d, norms, _ = built
    with open(tmp_path / "n.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["variable", "percent", "mean", "sd"])
        for name, v in norms["variables"].items():
            for k, (m, s) in enumerate(zip(v["mean"], v["sd"])):
                w.writerow([name, 2 * k, repr(m), "" if s is None else repr(s)])
    gaitkin("norms", "import", tmp_path / "n.csv", "-o", tmp_path / "imported.json")
    back = json.loads((tmp_path / "imported.json").read_text())
    assert back["points"] == 51
    for name, v in norms["variables"].items():
        assert back["variables"][name]["mean"] == v["mean"], name
    r = gaitkin("cycles", d / "angles0.csv", "--trial", CONTROLS[0], "-o", tmp_path / "c.csv",
                "--norms", d / "norms.json", check=False)
    assert r.returncode == 2 and "--summary" in r.stderr
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "gaitkin-norms", "version": 7}')
    r = gaitkin("cycles", d / "angles0.csv", "--trial", CONTROLS[0], "-o", tmp_path / "c.csv",
                "--summary", tmp_path / "s.json", "--norms", bad, check=False)
    assert r.returncode == 1 and "version 1" in r.stderr
    r = gaitkin("norms", "build", VICON / "Static_trial.c3d", "-o", tmp_path / "x.json",
                check=False)
    assert r.returncode == 1

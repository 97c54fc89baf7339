# Shared fixtures of the Python package's tests: the bundled data and the gaitkin command; and
# read_csv(), the columns of a CSV file the gaitkin command wrote.
import csv
import os
import pathlib

import numpy as np
import pytest

HERE = pathlib.Path(__file__).resolve().parent
DATA = pathlib.Path(os.environ.get("GAITKIN_TEST_DATA_DIR", HERE.parent.parent / "tests" / "data"))
VICON = DATA / "vicon-pig"


@pytest.fixture(scope="session")
def data():
    return DATA


@pytest.fixture(scope="session")
def vicon():
    return VICON


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("GAITKIN_CLI", "")
    if not path:
        pytest.skip("the gaitkin command was not built (GAITKIN_CLI unset)")
    return path


@pytest.fixture(scope="session")
def movement():
    import gaitkin

    return gaitkin.read_trial(str(VICON / "Movement_trial.c3d"))


def read_csv(path):
    """The columns of a CSV file (gaitkin's layout: a header row, empty cells for NaN)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names = rows[0]
    return {n: np.array([float(r[i]) if r[i] != "" else np.nan for r in rows[1:]])
            for i, n in enumerate(names)}

#!/usr/bin/env python3
"""Speed of the gaitkin Python package, each figure beside a baseline measured in the same run
(docs/performance.md, "Python package"):

1. euler_angles over 1,000,000 rotations against scipy's Rotation.from_matrix(R).as_euler("YXZ"),
   and the largest difference between the two (radians);
2. plugin_gait on Movement_trial from Python against the C++ pig_run_trial() of the same trial
   (bench_plugin_gait's BM_pig_run_trial, run by scripts/bench_python.sh, given as --cpp-us);
3. the per-call overhead of a small function (rmse of two 3-element arrays) against a call of
   numpy's own on the same arrays.

    PYTHONPATH=build/bench/python python3 benchmarks/python/bench_python.py [--cpp-us T] [DATA_DIR]
"""
import argparse
import pathlib
import time

import numpy as np

import gaitkin


def best_of(fn, repeats):
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("data", nargs="?", default="tests/data")
    ap.add_argument("--cpp-us", type=float, default=None,
                    help="C++ pig_run_trial time per trial (us), from bench_plugin_gait")
    args = ap.parse_args()

    from scipy.spatial.transform import Rotation

    R = Rotation.random(1_000_000, random_state=1).as_matrix()
    t_ours = best_of(lambda: gaitkin.euler_angles(R, "YXZ"), 5)
    t_scipy = best_of(lambda: Rotation.from_matrix(R).as_euler("YXZ"), 3)
    diff = np.abs(gaitkin.euler_angles(R, "YXZ") - Rotation.from_matrix(R).as_euler("YXZ")).max()
    print(f"euler_angles, 1e6 rotations: gaitkin {t_ours * 1e3:.1f} ms, scipy {t_scipy * 1e3:.1f} ms "
          f"({t_scipy / t_ours:.1f}x); largest difference {diff:.1e} rad")

    vicon = pathlib.Path(args.data) / "vicon-pig"
    trial = gaitkin.read_trial(str(vicon / "Movement_trial.c3d"))
    subject = gaitkin.read_subject(str(vicon / "Test.vsk"))
    t_pig = best_of(lambda: gaitkin.plugin_gait(trial, subject), 50)
    line = f"plugin_gait, Movement_trial (323 frames): {t_pig * 1e6:.0f} us from Python"
    if args.cpp_us:
        line += f", C++ pig_run_trial {args.cpp_us:.0f} us ({t_pig * 1e6 / args.cpp_us:.2f}x)"
    print(line)

    a, b = np.array([1.0, 2.0, 3.0]), np.array([1.5, 2.0, 2.5])
    n = 100_000
    t_small = best_of(lambda: [gaitkin.rmse(a, b) for _ in range(n)], 3) / n
    t_numpy = best_of(lambda: [np.subtract(a, b) for _ in range(n)], 3) / n
    print(f"per call, rmse of two 3-element arrays: {t_small * 1e9:.0f} ns; numpy.subtract on them "
          f"{t_numpy * 1e9:.0f} ns")


if __name__ == "__main__":
    main()

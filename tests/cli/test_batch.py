# gaitkin batch (docs/batch.md): a manifest with a truncated trial, a missing subject file and a
# duplicate row; the database against the single-trial commands, number for number; a SIGKILL
# at a known commit and the resumed run; shards merged, by hand and with GNU parallel; the
# documented queries; the folder rule; the schema check. Run by ctest (cli_batch) with
# GAITKIN_CLI, GAITKIN_TEST_DATA_DIR and GAITKIN_DOCS set.
import csv
import json
import os
import pathlib
import re
import shutil
import signal
import sqlite3
import subprocess
import time

import pytest

CLI = os.environ.get("GAITKIN_CLI", "")
DATA = pathlib.Path(os.environ.get("GAITKIN_TEST_DATA_DIR", "tests/data"))
DOCS = pathlib.Path(os.environ.get("GAITKIN_DOCS", "docs"))
SOURCE = pathlib.Path(os.environ.get("GAITKIN_SOURCE_DIR", "."))
VICON = DATA / "vicon-pig"

pytestmark = pytest.mark.skipif(not CLI, reason="GAITKIN_CLI unset (run by ctest)")


def gaitkin(*args, check=True, env=None):
    return subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, check=check,
                          env=env)


def write_manifest(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["trial", "subject", "static", "visit", "condition", "speed"])
        w.writerows(rows)


def copies(folder, n):
    """n distinct trials: copies of the Vicon trial under their own names."""
    folder.mkdir(exist_ok=True)
    out = []
    for i in range(n):
        p = folder / f"walk{i:02d}.c3d"
        shutil.copyfile(VICON / "Movement_trial.c3d", p)
        out.append(p)
    return out


def content(db_path):
    """Every row of a batch database keyed by trial path, without ids and run times."""
    db = sqlite3.connect(db_path)
    out = {}
    for table, cols in (("trials", "path, content_hash, options_hash, options, subject, static, "
                                   "visit, condition, attributes, status, error, warnings, "
                                   "frames, rate, first_frame, events_source"),
                        ("events", "t.path, side, type, frame, source"),
                        ("cycles", "t.path, side, cycle, variable, percent, value"),
                        ("spatiotemporal", "t.path, side, cycle, parameter, value")):
        if table == "trials":
            q = f"SELECT {cols} FROM trials"
        else:
            q = f"SELECT {cols} FROM {table} x JOIN trials t USING (trial_id)"
        out[table] = sorted(db.execute(q).fetchall(), key=repr)
    db.close()
    return out


def cycles_equal(db, tid, cycles_csv):
    """Checks the trial's cycle rows against `gaitkin cycles`'s per-cycle rows (the side's own
    columns), every value and nothing more; returns how many were compared."""
    stored = {(s, c, v, p): x for s, c, v, p, x in db.execute(
        "SELECT side, cycle, variable, percent, value FROM cycles WHERE trial_id = ?", (tid,))}
    compared = 0
    with open(cycles_csv, newline="") as f:
        for row in csv.DictReader(f):
            if row["cycle"] in ("mean", "sd"):
                continue
            for name, cell in row.items():
                if name in ("side", "cycle", "percent") or name[0] != row["side"][0]:
                    continue
                key = (row["side"], int(row["cycle"]), name, float(row["percent"]))
                value = stored.pop(key)
                assert (value is None and cell == "") or value == float(cell), key
                compared += 1
    assert not stored
    return compared


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    """The acceptance manifest, run once."""
    d = tmp_path_factory.mktemp("batch")
    truncated = d / "truncated.c3d"
    truncated.write_bytes((VICON / "Movement_trial.c3d").read_bytes()[:100000])
    shutil.copyfile(VICON / "Movement_trial.c3d", d / "other.c3d")
    write_manifest(d / "manifest.csv", [
        [VICON / "Movement_trial.c3d", VICON / "Test.vsk", VICON / "Static_trial.c3d", "V1",
         "stairs", "slow"],
        ["truncated.c3d", VICON / "Test.vsk", "", "V1", "stairs", "fast"],
        ["other.c3d", "no_such_subject.vsk", "", "V2", "flat", "fast"],
        [VICON / "Movement_trial.c3d", VICON / "Test.vsk", VICON / "Static_trial.c3d", "V1",
         "stairs", "slow"],
    ])
    r = gaitkin("batch", d / "manifest.csv", "-o", d / "results.sqlite", check=False)
    return d, r


def test_failures_are_recorded_and_the_batch_goes_on(run):
    d, r = run
    assert r.returncode == 1, r.stderr
    assert "3 trials" in r.stderr and "1 processed" in r.stderr and "2 failed" in r.stderr
    assert "1 duplicate rows" in r.stderr and "repeats" in r.stderr
    db = sqlite3.connect(d / "results.sqlite")
    rows = {pathlib.Path(p).name: (s, e) for p, s, e in
            db.execute("SELECT path, status, error FROM trials")}
    assert rows["Movement_trial.c3d"] == ("ok", None)
    assert rows["truncated.c3d"][0] == "failed" and "truncated" in rows["truncated.c3d"][1]
    # A named subject file that does not exist: an error, never the PROCESSING group.
    assert rows["other.c3d"][0] == "failed" and "no_such_subject.vsk" in rows["other.c3d"][1]
    assert db.execute("SELECT COUNT(*) FROM cycles c JOIN trials t USING (trial_id) "
                      "WHERE t.status = 'failed'").fetchone() == (0,)
    attrs = db.execute("SELECT attributes, visit, condition FROM trials WHERE status = 'ok'")
    assert attrs.fetchone() == ('{"speed":"slow"}', "V1", "stairs")
    assert db.execute("SELECT value FROM meta WHERE key = 'schema_version'").fetchone() == ("1",)


def test_the_database_equals_the_single_trial_commands(run, tmp_path):
    d, _ = run
    trial = VICON / "Movement_trial.c3d"
    gaitkin("angles", trial, "--subject", VICON / "Test.vsk", "--static",
            VICON / "Static_trial.c3d", "-o", tmp_path / "angles.csv")
    gaitkin("cycles", tmp_path / "angles.csv", "--trial", trial, "-o", tmp_path / "cycles.csv",
            "--summary", tmp_path / "summary.json")
    gaitkin("events", trial, "--source", "markers", "-o", tmp_path / "events.csv")
    db = sqlite3.connect(d / "results.sqlite")
    (tid,) = db.execute("SELECT trial_id FROM trials WHERE status = 'ok'").fetchone()
    # 1 left and 2 right cycles, 18 angles a side.
    assert cycles_equal(db, tid, tmp_path / "cycles.csv") == 3 * 18 * 101
    # Spatiotemporal parameters: the summary's cycles and means.
    summary = json.loads((tmp_path / "summary.json").read_text())
    for side in ("Left", "Right"):
        want = summary[side.lower()]
        for n, c in enumerate(want["cycles"] + [want["mean"]], start=1):
            for name, value in c.items():
                if name in ("start_frame", "end_frame"):
                    continue
                cycle = n if n <= len(want["cycles"]) else None
                got = db.execute(
                    "SELECT value FROM spatiotemporal WHERE trial_id = ? AND side = ? AND "
                    "cycle IS ? AND parameter = ?", (tid, side, cycle, name)).fetchone()
                assert got == (value,), (side, cycle, name)
    # Events: the command's CSV has four decimals.
    with open(tmp_path / "events.csv", newline="") as f:
        want = [(r["side"], r["label"], float(r["frame"])) for r in csv.DictReader(f)]
    got = db.execute("SELECT side, type, frame FROM events WHERE trial_id = ? ORDER BY frame",
                     (tid,)).fetchall()
    assert len(got) == len(want) == 9
    for (s1, t1, f1), (s2, t2, f2) in zip(sorted(got, key=lambda e: e[2]),
                                          sorted(want, key=lambda e: e[2])):
        assert (s1, t1) == (s2, t2) and abs(f1 - f2) < 5e-5


def test_a_killed_batch_resumes_to_the_same_database(tmp_path):
    trials = copies(tmp_path / "trials", 6)
    write_manifest(tmp_path / "m.csv",
                   [[t, VICON / "Test.vsk", "", "V1", "c", "x"] for t in trials])
    gaitkin("batch", tmp_path / "m.csv", "-o", tmp_path / "whole.sqlite", "--jobs", "2")
    # Stopped right after its third commit, then SIGKILLed: the kill cannot land after the end.
    env = dict(os.environ, GAITKIN_BATCH_STOP_AFTER="3")
    p = subprocess.Popen([CLI, "batch", str(tmp_path / "m.csv"), "-o",
                          str(tmp_path / "killed.sqlite"), "--jobs", "2"], env=env,
                         stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 120
    while open(f"/proc/{p.pid}/stat").read().split(")")[-1].split()[0] != "T":
        assert p.poll() is None and time.time() < deadline, "the batch did not stop"
        time.sleep(0.01)
    p.send_signal(signal.SIGKILL)
    p.wait()
    db = sqlite3.connect(tmp_path / "killed.sqlite")
    assert db.execute("SELECT COUNT(*) FROM trials").fetchone() == (3,)
    db.close()
    r = gaitkin("batch", tmp_path / "m.csv", "-o", tmp_path / "killed.sqlite", "--jobs", "2")
    assert "3 processed, 3 skipped" in r.stderr
    assert content(tmp_path / "killed.sqlite") == content(tmp_path / "whole.sqlite")
    # Unchanged: everything skipped; one trial edited: that one redone.
    r = gaitkin("batch", tmp_path / "m.csv", "-o", tmp_path / "killed.sqlite")
    assert "0 processed, 6 skipped" in r.stderr
    with open(trials[2], "r+b") as f:
        f.seek(-4, os.SEEK_END)
        f.write(b"\0\0\0\0")
    r = gaitkin("batch", tmp_path / "m.csv", "-o", tmp_path / "killed.sqlite")
    assert "1 processed, 5 skipped" in r.stderr
    # Other options redo every trial, replacing its rows (none left over from the first run).
    r = gaitkin("batch", tmp_path / "m.csv", "-o", tmp_path / "killed.sqlite", "--points", "51")
    assert "6 processed" in r.stderr
    gaitkin("batch", tmp_path / "m.csv", "-o", tmp_path / "fresh51.sqlite", "--points", "51")
    assert content(tmp_path / "killed.sqlite") == content(tmp_path / "fresh51.sqlite")


def shard_of(path, n):
    """The shard index gaitkin batch gives a trial path (docs/batch.md): FNV-1a 64 over the
    path's bytes (8-byte little-endian words first, then the rest byte by byte), then over one
    closing zero byte, then MurmurHash3's 64-bit finaliser, modulo n. (Until 2026-12-24 this
    copy took the zero into the last word when the path's length was 7 mod 8, and disagreed
    with the command on such paths: the test failed for some pytest temporary folders.)"""
    b, h = str(path).encode(), 14695981039346656037
    for i in range(0, len(b) - len(b) % 8, 8):
        h = ((h ^ int.from_bytes(b[i:i + 8], "little")) * 1099511628211) % 2**64
    for c in b[len(b) - len(b) % 8:] + b"\0":
        h = ((h ^ c) * 1099511628211) % 2**64
    for m in (0xff51afd7ed558ccd, 0xc4ceb9fe1a85ec53):
        h = ((h ^ (h >> 33)) * m) % 2**64
    return (h ^ (h >> 33)) % n


def test_shards_merged_equal_one_run_and_gnu_parallel_runs_them(tmp_path):
    # Five trials whose paths fall in both shards: the names depend on pytest's folder, so
    # copies are added until each shard has one (by the rule above, checked against the
    # shards' contents below), instead of hoping five land on both sides.
    trials = copies(tmp_path / "trials", 5)
    k = 5
    while len({shard_of(t, 2) for t in trials}) < 2:
        extra = tmp_path / "trials" / f"walk{k:02d}.c3d"
        shutil.copyfile(VICON / "Movement_trial.c3d", extra)
        trials[0].unlink()
        trials = trials[1:] + [extra]
        k += 1
    write_manifest(tmp_path / "m.csv",
                   [[t, VICON / "Test.vsk", "", f"V{i % 2}", "c", i] for i, t in enumerate(trials)])
    gaitkin("batch", tmp_path / "m.csv", "-o", tmp_path / "one.sqlite")
    for i in (1, 2):
        gaitkin("batch", tmp_path / "m.csv", "--shard", f"{i}/2", "-o", tmp_path / f"s{i}.sqlite")
    sizes = [sqlite3.connect(tmp_path / f"s{i}.sqlite").execute(
        "SELECT COUNT(*) FROM trials").fetchone()[0] for i in (1, 2)]
    assert sizes == [sum(shard_of(t, 2) == i for t in trials) for i in (0, 1)]
    assert sum(sizes) == 5 and min(sizes) > 0
    gaitkin("batch", "merge", tmp_path / "s1.sqlite", tmp_path / "s2.sqlite", "-o",
            tmp_path / "merged.sqlite")
    assert content(tmp_path / "merged.sqlite") == content(tmp_path / "one.sqlite")
    # Merging again copies nothing twice.
    r = gaitkin("batch", "merge", tmp_path / "s1.sqlite", "-o", tmp_path / "merged.sqlite")
    assert "0 trials copied" in r.stderr
    assert content(tmp_path / "merged.sqlite") == content(tmp_path / "one.sqlite")
    # GNU parallel, as docs/batch.md shows it.
    parallel = shutil.which("parallel")
    assert parallel, "GNU parallel is missing (scripts/deps.sh installs it)"
    subprocess.run([parallel, CLI, "batch", str(tmp_path / "m.csv"), "--shard", "{}/3", "--jobs",
                    "1", "-o", str(tmp_path / "p{}.sqlite"), ":::", "1", "2", "3"], check=True,
                   capture_output=True)
    gaitkin("batch", "merge", *[tmp_path / f"p{i}.sqlite" for i in (1, 2, 3)], "-o",
            tmp_path / "parallel.sqlite")
    assert content(tmp_path / "parallel.sqlite") == content(tmp_path / "one.sqlite")


def test_the_documented_queries_run(run):
    d, _ = run
    queries = re.findall(r"```sql\n(.*?)```", (DOCS / "batch.md").read_text(), re.S)
    assert len(queries) == 5
    db = sqlite3.connect(d / "results.sqlite")
    for q in queries:
        assert db.execute(q).fetchall(), q


def test_the_folder_rule(tmp_path):
    visit = tmp_path / "S01" / "V1"
    visit.mkdir(parents=True)
    shutil.copyfile(VICON / "Test.vsk", visit / "S01.vsk")
    shutil.copyfile(VICON / "Static_trial.c3d", visit / "S01_Static.c3d")
    shutil.copyfile(VICON / "Movement_trial.c3d", visit / "walk1.c3d")
    gaitkin("batch", tmp_path, "-o", tmp_path / "r.sqlite")
    db = sqlite3.connect(tmp_path / "r.sqlite")
    rows = db.execute("SELECT path, subject, static, visit, status FROM trials").fetchall()
    assert rows == [(str(visit / "walk1.c3d"), str(visit / "S01.vsk"),
                     str(visit / "S01_Static.c3d"), "S01/V1", "ok")]
    shutil.copyfile(VICON / "Static_trial.c3d", visit / "second_static.c3d")
    r = gaitkin("batch", tmp_path, "-o", tmp_path / "r2.sqlite", check=False)
    assert r.returncode == 1 and "at most one of each" in r.stderr


def test_refusals(run, tmp_path):
    d, _ = run
    old = tmp_path / "old.sqlite"
    shutil.copyfile(d / "results.sqlite", old)
    db = sqlite3.connect(old)
    db.execute("UPDATE meta SET value = '99' WHERE key = 'schema_version'")
    db.commit()
    db.close()
    r = gaitkin("batch", d / "manifest.csv", "-o", old, check=False)
    assert r.returncode == 1 and "schema version 99" in r.stderr
    for shard in ("0/2", "3/2", "a/b", "2"):
        r = gaitkin("batch", d / "manifest.csv", "-o", tmp_path / "x.sqlite", "--shard", shard,
                    check=False)
        assert r.returncode == 2 and "--shard" in r.stderr, shard
    bad = tmp_path / "bad.csv"
    bad.write_text("subject,visit\nx.vsk,V1\n")
    r = gaitkin("batch", bad, "-o", tmp_path / "x.sqlite", check=False)
    assert r.returncode == 1 and "'trial' column" in r.stderr
    r = gaitkin("batch", d / "manifest.csv", "-o", d / "truncated.c3d", check=False)
    assert r.returncode != 0 and (d / "truncated.c3d").stat().st_size == 100000


@pytest.mark.skipif(not shutil.which("slurmctld") or os.geteuid() != 0,
                    reason="needs root and Debian's slurm-wlm (scripts/deps.sh installs it)")
def test_the_slurm_job_array_on_a_one_node_cluster(tmp_path):
    trials = copies(tmp_path / "trials", 4)
    write_manifest(tmp_path / "m.csv",
                   [[t, VICON / "Test.vsk", "", "V1", "c", i] for i, t in enumerate(trials)])
    gaitkin("batch", tmp_path / "m.csv", "-o", tmp_path / "one.sqlite")
    env = dict(os.environ, GAITKIN=CLI)
    r = subprocess.run(["bash", str(SOURCE / "scripts" / "slurm_local.sh"), str(tmp_path / "slurm"),
                        "2", "120", str(SOURCE / "examples" / "batch" / "slurm_batch.sh"),
                        str(tmp_path / "m.csv"), str(tmp_path / "shards")],
                       capture_output=True, text=True, env=env, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    shards = sorted((tmp_path / "shards").glob("shard_*.sqlite"))
    assert [s.name for s in shards] == ["shard_1.sqlite", "shard_2.sqlite"]
    gaitkin("batch", "merge", *shards, "-o", tmp_path / "merged.sqlite")
    assert content(tmp_path / "merged.sqlite") == content(tmp_path / "one.sqlite")


def test_scores_against_norms_equal_gaitkin_cycles(tmp_path):
    controls = [DATA / "c3d-formats" / "sample_03" / n for n in ("gait-pig-nz.c3d", "gait-pig.c3d")]
    gaitkin("norms", "build", *controls, "-o", tmp_path / "norms.json")
    trial = VICON / "Movement_trial.c3d"
    write_manifest(tmp_path / "m.csv", [[trial, VICON / "Test.vsk", "", "V1", "c", "x"]])
    gaitkin("batch", tmp_path / "m.csv", "-o", tmp_path / "r.sqlite", "--norms",
            tmp_path / "norms.json")
    gaitkin("angles", trial, "--subject", VICON / "Test.vsk", "-o", tmp_path / "a.csv")
    gaitkin("cycles", tmp_path / "a.csv", "--trial", trial, "-o", tmp_path / "c.csv", "--summary",
            tmp_path / "s.json", "--norms", tmp_path / "norms.json")
    want = json.loads((tmp_path / "s.json").read_text())["scores"]
    db = sqlite3.connect(tmp_path / "r.sqlite")
    got = {(side, score, var): v for side, score, var, v in
           db.execute("SELECT side, score, variable, value FROM scores")}
    assert len(got) == 2 * 10 + 1
    for side in ("Left", "Right"):
        for var, v in want["gvs"][side.lower()].items():
            assert got[(side, "GVS", var)] == v, (side, var)
        assert got[(side, "GPS", None)] == want["gps"][side.lower()]
    assert got[("Both", "GPS", None)] == want["gps"]["overall"]
    db.close()
    # Other norms are other options: the trial is redone.
    norms = json.loads((tmp_path / "norms.json").read_text())
    norms["source"] = "edited"
    (tmp_path / "norms.json").write_text(json.dumps(norms))
    r = gaitkin("batch", tmp_path / "m.csv", "-o", tmp_path / "r.sqlite", "--norms",
                tmp_path / "norms.json")
    assert "1 processed" in r.stderr


def test_global_optimisation_and_smoothing_equal_the_single_trial_commands(run, tmp_path):
    # --method gom --smooth 100: each row's static trial calibrates the chain; the cycles equal
    # those of `gaitkin angles --method gom --smooth 100` and `gaitkin cycles`; a row without a
    # static trial fails alone. A Plug-in-Gait database's options do not name a method (their
    # hash is the one databases had before --method existed).
    d, _ = run
    trial = VICON / "Movement_trial.c3d"
    write_manifest(tmp_path / "m.csv", [
        [trial, VICON / "Test.vsk", VICON / "Static_trial.c3d", "V1", "stairs", "slow"],
        [d / "other.c3d", VICON / "Test.vsk", "", "V1", "stairs", "slow"]])
    r = gaitkin("batch", tmp_path / "m.csv", "-o", tmp_path / "gom.sqlite", "--method", "gom",
                "--smooth", "100", check=False)
    assert r.returncode == 1 and "1 processed" in r.stderr and "1 failed" in r.stderr, r.stderr
    gaitkin("angles", trial, "--subject", VICON / "Test.vsk", "--static",
            VICON / "Static_trial.c3d", "--method", "gom", "--smooth", "100",
            "-o", tmp_path / "angles.csv")
    gaitkin("cycles", tmp_path / "angles.csv", "--trial", trial, "-o", tmp_path / "cycles.csv")
    db = sqlite3.connect(tmp_path / "gom.sqlite")
    rows = {pathlib.Path(p).name: (s, e, o) for p, s, e, o in
            db.execute("SELECT path, status, error, options FROM trials")}
    assert rows["other.c3d"][0] == "failed" and "static" in rows["other.c3d"][1]
    status, _, options = rows["Movement_trial.c3d"]
    assert status == "ok" and json.loads(options)["method"] == "gom"
    assert json.loads(options)["smooth"] == "100"
    (tid,) = db.execute("SELECT trial_id FROM trials WHERE status = 'ok'").fetchone()
    assert cycles_equal(db, tid, tmp_path / "cycles.csv") == 3 * 18 * 101
    pig = sqlite3.connect(d / "results.sqlite")
    assert all("method" not in json.loads(o) for (o,) in pig.execute("SELECT options FROM trials"))
    for args in (["--smooth"], ["--method", "gom", "--kinetics"], ["--method", "gom", "--body",
                                                                   "full"]):
        r = gaitkin("batch", tmp_path / "m.csv", "-o", tmp_path / "x.sqlite", *args, check=False)
        assert r.returncode == 2, args
    assert not (tmp_path / "x.sqlite").exists()

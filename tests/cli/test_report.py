# gaitkin report (docs/report.md): a two-trial visit against norms built from sample_03's
# walking trials, checked as a file (self-contained: no script, nothing fetched) and as Debian's
# headless Chromium renders it (the sections, panels, tables and scores in the DOM, no console
# error, a screenshot that is not blank). Run by ctest (cli_report) with GAITKIN_CLI and
# GAITKIN_TEST_DATA_DIR set. Chromium that cannot start fails the test; it never passes.
import json
import os
import pathlib
import re
import shutil
import struct
import subprocess
import zlib

import pytest

CLI = os.environ.get("GAITKIN_CLI", "")
DATA = pathlib.Path(os.environ.get("GAITKIN_TEST_DATA_DIR", "tests/data"))
VICON = DATA / "vicon-pig"
CONTROLS = [DATA / "c3d-formats" / "sample_03" / n for n in ("gait-pig-nz.c3d", "gait-pig.c3d")]

pytestmark = pytest.mark.skipif(not CLI, reason="GAITKIN_CLI unset (run by ctest)")


def gaitkin(*args, check=True):
    return subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, check=check)


def chromium(*args):
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    assert exe, "Debian's chromium is not installed (scripts/deps.sh installs it)"
    flags = ["--headless", "--disable-gpu", "--no-first-run", "--disable-dev-shm-usage",
             "--hide-scrollbars", "--enable-logging=stderr", "--v=0"]
    if os.geteuid() == 0:
        flags.append("--no-sandbox")  # Chromium refuses to run as root with its sandbox
    r = subprocess.run([exe, *flags, *args], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, "chromium could not render the page:\n" + r.stderr[-2000:]
    return r


def png_pixels(path):
    """(width, height, rows of RGB(A) bytes) of an 8-bit PNG, unfiltered."""
    data = pathlib.Path(path).read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and colour in (2, 6)
            bpp = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return w, h, bpp, rows


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    d = tmp_path_factory.mktemp("report")
    gaitkin("norms", "build", *CONTROLS, "-o", d / "norms.json")
    shutil.copyfile(VICON / "Movement_trial.c3d", d / "second.c3d")
    r = gaitkin("report", VICON / "Movement_trial.c3d", d / "second.c3d", "--subject",
                VICON / "Test.vsk", "--norms", d / "norms.json", "-o", d / "report.html")
    return d, r


def test_the_report_is_self_contained_and_has_every_part(report):
    d, r = report
    html = (d / "report.html").read_text()
    assert "<script" not in html.lower()
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:|//)""", html, re.I)
    assert "@import" not in html and "url(" not in html
    for section in ("kinematics", "spatiotemporal", "scores", "events", "quality"):
        assert f'<section id="{section}"' in html, section
    assert "@media print" in html and "page-break-before" in html
    # The visit's GPS equals the single trial's (the two trials are the same recording),
    # as `gaitkin cycles --norms` computes it.
    gaitkin("angles", VICON / "Movement_trial.c3d", "--subject", VICON / "Test.vsk", "-o",
            d / "a.csv")
    gaitkin("cycles", d / "a.csv", "--trial", VICON / "Movement_trial.c3d", "-o", d / "c.csv",
            "--summary", d / "s.json", "--norms", d / "norms.json")
    gps = json.loads((d / "s.json").read_text())["scores"]["gps"]["overall"]
    assert f"GPS {gps:.2f} deg" in html
    assert "report: GPS" in r.stderr


def test_chromium_renders_every_panel_table_and_score(report):
    d, _ = report
    url = (d / "report.html").as_uri()
    r = chromium("--dump-dom", url)
    dom = r.stdout
    for section in ("kinematics", "spatiotemporal", "scores", "events", "quality"):
        assert f'id="{section}"' in dom, section
    # Twelve kinematic panels and foot progression, each titled.
    for title in ("Pelvic tilt", "Pelvic obliquity", "Pelvic rotation", "Hip flexion",
                  "Hip adduction", "Hip rotation", "Knee flexion", "Knee varus", "Knee rotation",
                  "Ankle dorsiflexion", "Ankle inversion", "Ankle rotation", "Foot progression"):
        assert f">{title}</text>" in dom, title
    assert dom.count("<svg") >= 3  # the panels, foot progression, the MAP
    assert dom.count('class="bar"') == 2 * 10  # nine GVS and the GPS per side
    assert dom.count("<table") == 2 + 2 + 1  # parameters, scores, two trials' events, quality
    assert "walking_speed_mm_per_s" in dom and "Foot Strike" in dom
    console = [l for l in r.stderr.splitlines() if "CONSOLE" in l or "Uncaught" in l]
    assert not console, console


def test_the_rendered_page_is_not_blank(report):
    d, _ = report
    shot = d / "report.png"
    chromium("--screenshot=" + str(shot), "--window-size=1100,1400",
             (d / "report.html").as_uri())
    w, h, bpp, rows = png_pixels(shot)
    assert (w, h) == (1100, 1400)
    dark = coloured = 0
    for row in rows[::4]:
        for x in range(0, w * bpp, 4 * bpp):
            r, g, b = row[x], row[x + 1], row[x + 2]
            dark += r < 100 and g < 100 and b < 100
            coloured += (r > 150 and g < 90 and b < 90) or (g > 120 and r < 90 and b < 90)
    total = (h // 4) * (w // 4)
    assert dark > 0.002 * total, "no text or axes drawn"
    assert coloured > 0.0005 * total, "no red or green curves drawn"


def test_refusals(report, tmp_path):
    d, _ = report
    r = gaitkin("report", VICON / "Movement_trial.c3d", "--subject", VICON / "Test.vsk", "-o",
                tmp_path / "r.txt", check=False)
    assert r.returncode == 2
    r = gaitkin("report", VICON / "Movement_trial.c3d", "--subject", tmp_path / "none.vsk", "-o",
                tmp_path / "r.html", check=False)
    assert r.returncode == 2 and not (tmp_path / "r.html").exists()


def test_the_header_names_the_trials_and_the_command_line(report):
    d, _ = report
    html = (d / "report.html").read_text()
    assert "Movement_trial.c3d, second.c3d" in html
    command = re.search(r"<p>Command: <code>([^<]*)</code></p>", html)
    assert command, "the exact command line is missing"
    assert " report " in command.group(1) and "--norms" in command.group(1)


@pytest.fixture(scope="module")
def kinetics_report(tmp_path_factory):
    d = tmp_path_factory.mktemp("kinetics_report")
    r = gaitkin("report", VICON / "Movement_trial.c3d", "--subject", VICON / "Test.vsk",
                "--kinetics", "--curves", "mean-sd", "--anonymise", "-o", d / "report.html")
    return d, r


def test_kinetics_and_upper_body_panels_when_the_trial_has_them(kinetics_report):
    d, r = kinetics_report
    dom = chromium("--dump-dom", (d / "report.html").as_uri()).stdout
    for section in ("kinematics", "kinetics", "upper-body", "spatiotemporal", "quality"):
        assert f'id="{section}"' in dom, section
    # The cycles that struck a plate have kinetics: the sagittal moments and powers at least.
    for title in ("Hip moment, sagittal", "Knee moment, sagittal", "Ankle moment, sagittal",
                  "Hip power", "Knee power", "Ankle power"):
        assert f">{title}</text>" in dom, title
    # Movement_trial has every upper-body marker.
    for title in ("Thorax tilt", "Head tilt", "Shoulder flexion", "Elbow flexion"):
        assert f">{title}</text>" in dom, title
    # The kinematics of the lower-body-only report are the same panels: the upper body adds a
    # section, never a panel among the lower body's.
    kin = dom[dom.index('id="kinematics"'):dom.index('id="kinetics"')]
    assert ">Thorax tilt</text>" not in kin


def test_mean_sd_curves_draw_bands_not_cycles(kinetics_report, report):
    d, _ = kinetics_report
    html = (d / "report.html").read_text()
    assert "band of \u00b1 1 SD" in html
    # Every cycle thin (0.70 px) only in the default; mean-sd draws the side bands instead.
    assert 'stroke-width="0.70"' not in html
    assert html.count('<polygon fill="#d62728" fill-opacity="0.2"') >= 12
    default = (report[0] / "report.html").read_text()
    assert 'stroke-width="0.70"' in default
    assert '<polygon fill="#d62728" fill-opacity="0.2"' not in default


def test_anonymise_leaves_out_the_name_the_paths_and_the_command_line(kinetics_report):
    d, r = kinetics_report
    html = (d / "report.html").read_text()
    assert "Anonymised (--anonymise)" in html
    for secret in ("Movement_trial", "Test.vsk", str(VICON), str(d), "Command:"):
        assert secret not in html, secret
    assert "Trial 1" in html
    assert "(anonymised)" in html


def test_a_trial_without_gait_cycles_is_a_warning_not_a_silent_empty_page(tmp_path):
    r = gaitkin("report", VICON / "Static_trial.c3d", "--subject", VICON / "Test.vsk", "-o",
                tmp_path / "static.html")
    assert "warning:" in r.stderr and "no gait cycle" in r.stderr
    assert "no gait cycle: no curves" in (tmp_path / "static.html").read_text()


def test_global_optimisation_reports_its_angles_and_marker_residuals(tmp_path):
    # --method gom: the Plug-in-Gait lower body by global optimisation (the angles `gaitkin
    # angles --method gom` writes, so the GPS is theirs), each model marker's residual RMS in
    # the data quality (their values against the library's solve: python/tests/test_gom.py).
    d = tmp_path
    gaitkin("norms", "build", *CONTROLS, "-o", d / "norms.json")
    common = ["--subject", VICON / "Test.vsk", "--static", VICON / "Static_trial.c3d"]
    r = gaitkin("report", VICON / "Movement_trial.c3d", *common, "--method", "gom", "--norms",
                d / "norms.json", "-o", d / "gom.html")
    html = (d / "gom.html").read_text()
    assert "marker residuals, RMS (mm)" in html
    quality = html[html.index('id="quality"'):]
    for marker in ("LASI", "RASI", "LKNE", "RANK", "LTOE"):
        assert re.search(marker + r" \d+\.\d; ", quality), marker
    assert 'id="upper-body"' not in html  # the gom model is the lower body only
    gaitkin("angles", VICON / "Movement_trial.c3d", *common, "--method", "gom", "-o", d / "g.csv")
    gaitkin("cycles", d / "g.csv", "--trial", VICON / "Movement_trial.c3d", "-o", d / "c.csv",
            "--summary", d / "s.json", "--norms", d / "norms.json")
    gps = json.loads((d / "s.json").read_text())["scores"]["gps"]["overall"]
    assert f"GPS {gps:.2f} deg" in html
    # What --method gom refuses.
    bad = gaitkin("report", VICON / "Movement_trial.c3d", "--subject", VICON / "Test.vsk",
                  "--method", "gom", "-o", d / "x.html", check=False)
    assert bad.returncode == 2 and "--static" in bad.stderr
    bad = gaitkin("report", VICON / "Movement_trial.c3d", *common, "--method", "gom",
                  "--kinetics", "-o", d / "x.html", check=False)
    assert bad.returncode == 2 and "--kinetics" in bad.stderr
    assert not (d / "x.html").exists()
    # --smooth: the angles of `gaitkin angles --method gom --smooth 100` (so the GPS is theirs),
    # and the page says how they were made.
    gaitkin("report", VICON / "Movement_trial.c3d", *common, "--method", "gom", "--smooth", "100",
            "--norms", d / "norms.json", "-o", d / "smooth.html")
    html = (d / "smooth.html").read_text()
    assert "smoothed over time" in html and "weight 100" in html
    gaitkin("angles", VICON / "Movement_trial.c3d", *common, "--method", "gom", "--smooth", "100",
            "-o", d / "gs.csv")
    gaitkin("cycles", d / "gs.csv", "--trial", VICON / "Movement_trial.c3d", "-o", d / "cs.csv",
            "--summary", d / "ss.json", "--norms", d / "norms.json")
    smoothed = json.loads((d / "ss.json").read_text())["scores"]["gps"]["overall"]
    assert f"GPS {smoothed:.2f} deg" in html and f"{smoothed:.2f}" != f"{gps:.2f}"
    for args in (["--smooth"], ["--method", "gom", "--smooth", "-1"]):
        bad = gaitkin("report", VICON / "Movement_trial.c3d", *common, *args, "-o", d / "x.html",
                      check=False)
        assert bad.returncode == 2 and "--smooth" in bad.stderr, args
    assert not (d / "x.html").exists()
